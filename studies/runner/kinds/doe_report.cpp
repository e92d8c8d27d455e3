// The report of a `doe` study: its charts, report.md, summary.json and console lines. Every one
// leads with the best CONFIRMED value (a model run at a surface's minimum); a value read off a
// surface is always labelled "predicted"; invalid cases are counted and marked, never fitted.
#include <algorithm>
#include <cmath>
#include <map>

#include "doe/plots.hpp"
#include "studies/runner/kinds/doe_steps.hpp"
#include "studies/runner/results/summary.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies {

namespace {

bool is_hic(const std::string& response) { return response.rfind("hic", 0) == 0; }

// What kind of reason a reason is: its first two words ("bottomed out", "hourglass energy").
std::string reason_kind(const std::string& reason) {
    std::size_t end = reason.find(' ');
    if (end != std::string::npos) end = reason.find(' ', end + 1);
    std::string kind = reason.substr(0, end);
    while (!kind.empty() && (kind.back() == ':' || kind.back() == ',')) kind.pop_back();
    return kind;
}

// The case counts a doe study reports: of the design and of the confirming runs.
struct CaseCounts {
    int valid = 0, invalid = 0, failed = 0;
    std::map<std::string, int> reasons;  // first words of each invalid reason -> cases
};

CaseCounts count_cases(const std::vector<doe::CaseRecord>& cases) {
    CaseCounts c;
    for (const doe::CaseRecord& r : cases) {
        if (r.status != doe::CaseStatus::Ok) {
            ++c.failed;
        } else if (!r.responses.quality.valid) {
            ++c.invalid;
            for (const std::string& why : r.responses.quality.reasons) ++c.reasons[reason_kind(why)];
        } else {
            ++c.valid;
        }
    }
    return c;
}

std::string counts_text(const CaseCounts& c) {
    std::string s = std::to_string(c.valid) + " valid, " + std::to_string(c.invalid) + " invalid, " +
                    std::to_string(c.failed) + " failed";
    if (!c.reasons.empty()) {
        s += " (invalid:";
        bool first = true;
        for (const auto& [why, n] : c.reasons) {
            s += std::string(first ? " " : ", ") + why + " " + std::to_string(n);
            first = false;
        }
        s += ")";
    }
    return s;
}

// The lowest valid case of the design for a response (nullptr: none).
const doe::CaseRecord* lowest_valid_case(const std::vector<doe::CaseRecord>& cases, const std::string& response) {
    const doe::CaseRecord* best = nullptr;
    for (const doe::CaseRecord& c : cases) {
        if (c.status != doe::CaseStatus::Ok || !c.responses.quality.valid) continue;
        const auto v = c.responses.scalars.find(response);
        if (v == c.responses.scalars.end() || !std::isfinite(v->second)) continue;
        if (!best || v->second < best->responses.scalars.at(response)) best = &c;
    }
    return best;
}

Eigen::VectorXd case_point(const DoeInputs& in, const doe::Case& c) {
    Eigen::VectorXd x(static_cast<Eigen::Index>(in.factors.size()));
    for (std::size_t j = 0; j < in.factors.size(); ++j) x(static_cast<Eigen::Index>(j)) = c.value(in.factors[j].factor.name);
    return x;
}

// "confirming run 412 (valid, agrees within a factor 1.18)" and the like.
std::string confirm_text(const FittedSurface& f, const ResponseTerms& terms) {
    if (f.round == 0) return "not run (surfaces.confirm_budget spent)";
    if (!f.confirmed) return "failed: " + f.confirm_error;
    std::string s = fmt("%.4g", *f.confirmed);
    if (!f.confirmed_quality.valid) return s + " (INVALID: " + f.confirm_error + ")";
    return s + (f.agrees ? " (valid, agrees within " : " (valid, off by more than ") + terms.error_text(f.cv) + ")";
}

// The leading line of a response: its best confirmed value, else its predicted minimum, labelled;
// a confirmed value the mesh check moved beyond its tolerance says so first.
std::string lead_text(const DoeRun& run, const std::string& response, bool markdown) {
    const DoeInputs& in = *run.inputs;
    const ResponseTerms terms{in.log_response};
    const std::string b = markdown ? "**" : "";
    if (const FittedSurface* best = best_confirmed(run.fits, response)) {
        std::string mesh_note;
        if (run.mesh && run.mesh->response == response) {
            const MeshCheck& m = *run.mesh;
            if (!m.error.empty()) mesh_note = " (its mesh check failed: not known to be mesh-converged)";
            else if (!m.converged) mesh_note = " (NOT mesh-converged: " + m.verdict_text() + "; refine the model's mesh before designing to it)";
            else mesh_note = " (mesh-converged: " + fmt("%+.1f", 100.0 * m.change) + "% on the changed mesh)";
        }
        return b + response + ": best confirmed " + fmt("%.4g", *best->confirmed) + b + mesh_note + " at " +
               point_text(in.factors, best->optimum.x) + ", a valid run at the minimum of the " + best->surrogate->name() +
               " (confirm round " + std::to_string(best->round) + "); predicted there " + fmt("%.4g", best->predicted) +
               (best->agrees ? ", within" : ", NOT within") + " its cross-validated error (" + terms.error_text(best->cv) + ")";
    }
    for (const FittedSurface& f : run.fits)
        if (f.response == response)
            return b + response + ": no confirmed minimum" + b + " (no valid confirming run); predicted minimum " +
                   fmt("%.4g", f.predicted) + " (predicted, not confirmed) at " + point_text(in.factors, f.optimum.x) +
                   " on the " + f.surrogate->name();
    std::string why;
    for (const std::string& p : run.fit_problems)
        if (p.rfind(response + ":", 0) == 0 || p.rfind(response + ",", 0) == 0) why = p.substr(response.size() + 2);
    return b + response + ": no surface" + b + (why.empty() ? std::string() : " (" + why + ")");
}

}  // namespace

std::string MeshCheck::verdict_text() const {
    if (converged) return "";
    std::string keys;
    for (std::size_t i = 0; i < base.size(); ++i)
        keys += std::string(i ? ", " : "") + base[i].first + " " + fmt("%.4g", base[i].second) + " -> " + fmt("%.4g", changed[i].second);
    std::string why = response + " " + fmt("%.4g", on_base.at(response)) + " -> " + fmt("%.4g", on_changed.at(response)) + " (" +
                      fmt("%+.1f", 100.0 * change) + "%) with " + keys;
    if (!base_quality.valid || !changed_quality.valid) return why + ", and a run was invalid";
    return why + ": beyond mesh_check.tolerance " + fmt("%.0f", 100.0 * tolerance) + "%";
}

void write_doe_charts(const DoeRun& run, ResultDir& results) {
    const DoeInputs& in = *run.inputs;
    const ResponseTerms terms{in.log_response};
    for (const FittedSurface& f : run.fits) {
        const std::string stem = f.response + "_" + f.model;
        const std::string title = f.response + ": " + f.surrogate->name() + (in.log_response ? " (fitted in log10)" : "");
        if (in.factors.size() >= 2) {
            doe::ContourOptions co;
            co.title = title;
            co.fixed = f.optimum.x;
            co.log10_fitted = in.log_response;
            co.response_label = f.response;
            if (is_hic(f.response))
                co.lines.push_back({in.hic_limit, "HIC = " + fmt("%.0f", in.hic_limit) + " (limit)", 1});
            core::Series minimum;
            minimum.label = "minimum (predicted " + fmt("%.4g", f.predicted) + ")";
            minimum.x = {f.optimum.x(0)};
            minimum.y = {f.optimum.x(1)};
            minimum.style = core::LineStyle::Points;
            minimum.color = 2;
            co.extra_points.push_back(minimum);
            if (f.confirmed) {
                core::Series run_there = minimum;
                run_there.label = "confirming run " + fmt("%.4g", *f.confirmed) + (f.confirmed_quality.valid ? "" : " (INVALID)");
                run_there.color = f.confirmed_quality.valid ? 3 : 1;
                co.extra_points.push_back(run_there);
            }
            results.write_chart(stem + "_contour", doe::contour_chart(*f.surrogate, 0, 1, co));
            doe::SurfaceOptions so;
            so.title = title;
            so.fixed = f.optimum.x;
            core::Points3 p;
            p.label = "minimum (predicted)";
            p.x = {f.optimum.x(0)};
            p.y = {f.optimum.x(1)};
            p.z = {f.optimum.value};
            p.color = 3;
            so.extra_points.push_back(p);
            if (f.confirmed && std::isfinite(terms.fitted(*f.confirmed))) {
                core::Points3 c = p;
                c.label = "confirming run";
                c.z = {terms.fitted(*f.confirmed)};
                c.color = 2;
                so.extra_points.push_back(c);
            }
            results.write_chart(stem + "_surface", doe::surface_chart(*f.surrogate, 0, 1, so));
        }
        results.write_chart(stem + "_cv", doe::cross_validation_chart(*f.surrogate, f.cv, "", in.log_response));
    }
}

std::string doe_report(const DoeRun& run) {
    const StudyFile& study = *run.study;
    const ModelStudy& model = *run.model;
    const DoeInputs& in = *run.inputs;
    const ResponseTerms terms{in.log_response};
    const std::vector<FittedSurface>& fits = run.fits;
    const doe::SweepResult& sweep = run.sweep;
    const std::optional<MeshCheck>& mesh = run.mesh;
    const int n = static_cast<int>(run.sweep.cases.size());
    const std::vector<doe::CaseRecord>& cases = sweep.cases;
    const CaseCounts counts = count_cases(cases);
    std::string md = "# " + study.name + ": design of experiments\n\n";
    if (!study.description.empty()) md += study.description + "\n\n";
    md += "## Result\n\n";
    for (const std::string& r : in.fit_responses) md += "- " + lead_text(run, r, true) + ".\n";
    for (const std::string& r : in.fit_responses)
        if (const doe::CaseRecord* c = lowest_valid_case(cases, r))
            md += "- Lowest valid case of the design: " + r + " " + fmt("%.4g", c->responses.scalars.at(r)) + " (case " +
                  std::to_string(c->input.index + 1) + ", at " + point_text(in.factors, case_point(in, c->input)) + ").\n";
    md += "- Cases: " + std::to_string(n) + " in the design, " + counts_text(counts) +
          ". Invalid and failed cases are never fitted (excluded, not censored: an invalid run's value is set by a "
          "contact penalty or an hourglass mode and bounds nothing); they are marked in grey on every chart, and the "
          "minimum is searched only where cases are valid, at least " + fmt("%.3g", in.cliff_distance) +
          " of the box from every invalid case (surfaces.cliff_distance).\n";
    if (in.confirm)
        md += "- Confirming runs: " + std::to_string(run.confirm_cases.size()) + " of a budget of " +
              std::to_string(in.confirm_budget) + " in " + std::to_string(run.confirm_rounds) + " round(s), " +
              counts_text(count_cases(run.confirm_cases)) + "; each round's runs join the cases and the surfaces that "
              "did not agree are refitted.\n";
    md += "\n";
    md += "Study kind `doe`, from `" + study.file + "`, over the " + model.model->kind() + " model `" + in.model_file.string() +
          "`" + (model.study.description.empty() ? std::string(".") : ": " + model.study.description) + "\n\n";
    md += "## Design and run\n\n";
    md += "- Design: " + in.design.kind + ", " + std::to_string(n) + " cases over:\n";
    for (const auto& f : in.factors)
        md += "  - " + f.factor.name + " = `" + f.key.path + "` from " + fmt("%.4g", f.factor.lo) + " to " +
              fmt("%.4g", f.factor.hi) + " " + f.factor.unit + (f.factor.scale == doe::Scale::Log ? " (log scale)" : "") + "\n";
    md += "- This run computed " + std::to_string(sweep.computed) + " cases and reused " + std::to_string(sweep.reused) +
          " from cases.csv in " + fmt("%.1f", sweep.wall_time) + " s of wall time";
    if (sweep.computed > 0) md += ": **" + fmt("%.1f", sweep.cases_per_minute()) + " cases per minute**";
    double case_seconds = 0.0;
    for (const auto& c : cases) case_seconds += c.wall_time;
    md += ". " + counts_text(counts) + ". The cases took " + fmt("%.1f", case_seconds) + " s of one core each in all (" +
          fmt("%.1f", case_seconds > 0.0 ? 60.0 * n / case_seconds : 0.0) + " cases per core-minute).\n\n";
    if (counts.invalid > 0) {
        md += "Invalid cases (not fitted; their quality is in cases.csv):\n\n";
        int shown = 0;
        for (const auto& c : cases)
            if (c.status == doe::CaseStatus::Ok && !c.responses.quality.valid && shown++ < 10)
                md += "- case " + std::to_string(c.input.index + 1) + " (" + point_text(in.factors, case_point(in, c.input)) +
                      "): " + c.responses.quality.text() + "\n";
        if (counts.invalid > 10) md += "- ... and " + std::to_string(counts.invalid - 10) + " more\n";
        md += "\n";
    }
    if (sweep.failed > 0) {
        md += "Failed cases (their errors are in cases.csv):\n\n";
        int shown = 0;
        for (const auto& c : cases)
            if (c.status != doe::CaseStatus::Ok && shown++ < 10)
                md += "- case " + std::to_string(c.input.index + 1) + ": " + c.error + "\n";
        md += "\n";
    }
    md += "## Response surfaces\n\n";
    if (!run.fit_problems.empty()) {
        for (const auto& p : run.fit_problems) md += "- not fitted: " + p + "\n";
        md += "\n";
    }
    if (!fits.empty()) {
        md += "| response | surface | fitted on | cross-validated error (" + fits.front().cv.method + ") | minimum at | "
              "predicted | confirming run |\n|---|---|---|---|---|---|---|\n";
        for (const auto& f : fits) {
            const doe::TrainingData& data = f.surrogate->data();
            md += "| " + f.response + " | " + f.surrogate->name() + " | " + std::to_string(data.x.rows()) + " valid cases (" +
                  std::to_string(data.excluded.size()) + " excluded) | " + terms.error_text(f.cv) +
                  (in.log_response ? " (log10 RMSE " + fmt("%.3g", f.cv.rmse) + ")" : std::string()) + ", " +
                  fmt("%.1f", 100.0 * f.cv.relative_rmse) + "% of the range | " + point_text(in.factors, f.optimum.x) +
                  (f.optimum.on_bound ? " (on a bound)" : "") +
                  (f.optimum.region_limited ? " (on the edge of the valid region)" : "") + " | " +
                  fmt("%.4g", f.predicted) + " (predicted) | " + confirm_text(f, terms) + " |\n";
        }
        md += "\n";
        md += "Every cross-validation fold refits the surface, hyperparameters included (kriging's theta";
        if (in.kriging_nugget) md += " and nugget";
        md += "), so the error measures the whole fitting procedure";
        if (in.log_response) md += "; fitted on log10, an RMSE r is a factor 10^r on the response";
        md += ". A minimum read off a surface is biased low by that error: the confirming run, not the prediction, is "
              "the number to design to. A surface is confirmed when its run is valid and within its cross-validated "
              "error of the prediction.\n\n";
        for (const auto& f : fits) {
            md += "### " + f.response + ": " + f.surrogate->name() + "\n\n```\n" + f.surrogate->summary() + "\n```\n\n";
            const std::string stem = f.response + "_" + f.model;
            if (in.factors.size() >= 2) {
                md += "![" + stem + " contour](" + stem + "_contour.png)\n\n";
                if (in.log_response && is_hic(f.response))
                    md += "The contour is drawn in " + f.response + " (the surface is fitted in log10), with the " +
                          f.response + " = " + fmt("%.0f", in.hic_limit) + " limit line.\n\n";
                md += "![" + stem + " surface](" + stem + "_surface.png)\n\n";
            }
            md += "![" + stem + " cross-validation](" + stem + "_cv.png)\n\n";
        }
    }
    if (mesh) {
        md += "## Mesh check\n\n";
        md += "At " + mesh->where + " (" + point_text(in.factors, mesh->at) + "), run on the model's mesh and with";
        for (std::size_t i = 0; i < mesh->base.size(); ++i)
            md += std::string(i ? "," : "") + " `" + mesh->base[i].first + "` " + fmt("%.4g", mesh->base[i].second) +
                  " -> " + fmt("%.4g", mesh->changed[i].second);
        md += ":\n\n";
        if (!mesh->error.empty()) {
            md += "- failed: " + mesh->error + "\n\n";
        } else {
            md += "Quality: model mesh " + mesh->base_quality.text() + "; changed mesh " + mesh->changed_quality.text() + ".\n\n";
            md += "| response | model mesh | changed mesh | difference |\n|---|---|---|---|\n";
            for (const std::string& r : in.responses) {
                const double a = mesh->on_base.at(r), b = mesh->on_changed.at(r);
                md += "| " + r + " | " + fmt("%.4g", a) + " | " + fmt("%.4g", b) + " | " +
                      (a != 0.0 ? fmt("%+.1f", 100.0 * (b - a) / std::abs(a)) + "%" : std::string()) + " |\n";
            }
            md += "\n";
            if (!mesh->response.empty())
                md += mesh->converged ? "The mesh check passes: " + mesh->response + " changes by " + fmt("%+.1f", 100.0 * mesh->change) +
                                            "% (mesh_check.tolerance " + fmt("%.0f", 100.0 * mesh->tolerance) + "%).\n\n"
                                      : "**The minimum is not mesh-converged:** " + mesh->verdict_text() +
                                            ". The surface, fitted on the model's mesh, says where the designs lie relative to each "
                                            "other, not what HIC a design gives: refine the model's mesh (or check the result "
                                            "with a finer one) before designing to it.\n\n";
        }
    }
    md += "Data: [cases.csv](cases.csv) (inputs, responses, quality, status, wall time per case; a rerun resumes from "
          "it), histories/ (the model's histories per case), confirm/round_<k>/ and mesh_check/ (their own cases.csv); "
          "numbers: [summary.json](summary.json).\n";
    return md;
}

nlohmann::json doe_summary_body(const DoeRun& run) {
    const DoeInputs& in = *run.inputs;
    const ResponseTerms terms{in.log_response};
    const doe::SweepResult& sweep = run.sweep;
    const std::optional<MeshCheck>& mesh = run.mesh;
    const auto vec = [](const Eigen::VectorXd& x) { return std::vector<double>(x.data(), x.data() + x.size()); };
    nlohmann::json mesh_json;
    if (mesh) {
        nlohmann::json keys = nlohmann::json::array();
        for (std::size_t i = 0; i < mesh->base.size(); ++i)
            keys.push_back({{"key", mesh->base[i].first}, {"model_value", mesh->base[i].second},
                            {"changed_value", mesh->changed[i].second}});
        mesh_json = {{"where", mesh->where},
                     {"at", vec(mesh->at)},
                     {"keys", keys},
                     {"model_mesh", mesh->on_base},
                     {"changed_mesh", mesh->on_changed},
                     {"model_mesh_quality", mesh->base_quality.text()},
                     {"changed_mesh_quality", mesh->changed_quality.text()},
                     {"response", mesh->response},
                     {"change", mesh->change},
                     {"tolerance", mesh->tolerance},
                     {"converged", mesh->converged},
                     {"error", mesh->error}};
    }
    nlohmann::json surfaces = nlohmann::json::array();
    for (const auto& f : run.fits) {
        nlohmann::json s = {{"response", f.response},
                            {"surface", f.surrogate->name()},
                            {"log_response", in.log_response},
                            {"fitted_cases", f.surrogate->data().x.rows()},
                            {"excluded_cases", f.surrogate->data().excluded.size()},
                            {"cv_method", f.cv.method},
                            {"cv_rmse", f.cv.rmse},
                            {"cv_relative_rmse", f.cv.relative_rmse},
                            {"cv_max_error", f.cv.max_error},
                            {"cv_error", terms.error_text(f.cv)},
                            {"minimum_at", vec(f.optimum.x)},
                            {"minimum_on_bound", f.optimum.on_bound},
                            {"minimum_on_valid_region_edge", f.optimum.region_limited},
                            {"predicted", f.predicted},
                            {"confirmed", f.confirmed ? nlohmann::json(*f.confirmed) : nlohmann::json()},
                            {"confirmed_quality", f.round > 0 && f.confirmed ? f.confirmed_quality.text() : ""},
                            {"confirmed_agrees", f.agrees},
                            {"confirm_round", f.round},
                            {"confirm_error", f.confirm_error}};
        if (in.log_response) s["cv_error_factor"] = std::pow(10.0, f.cv.rmse);
        if (const auto* k = dynamic_cast<const doe::KrigingSurface*>(f.surrogate.get())) s["nugget"] = k->nugget();
        surfaces.push_back(s);
    }
    nlohmann::json best = nlohmann::json::object();
    for (const std::string& r : in.fit_responses) {
        if (const FittedSurface* b = best_confirmed(run.fits, r))
            best[r] = {{"confirmed", *b->confirmed}, {"at", vec(b->optimum.x)}, {"surface", b->surrogate->name()},
                       {"agrees", b->agrees}, {"predicted", b->predicted}, {"confirm_round", b->round}};
        else
            best[r] = nullptr;
    }
    const CaseCounts counts = count_cases(sweep.cases);
    nlohmann::json invalid = nlohmann::json::array();
    for (const auto& c : sweep.cases)
        if (c.status == doe::CaseStatus::Ok && !c.responses.quality.valid)
            invalid.push_back({{"case", c.input.index + 1}, {"reasons", c.responses.quality.reasons}});
    const CaseCounts confirm_counts = count_cases(run.confirm_cases);
    return {{"inputs", run.study->values.to_json()},
            {"best_confirmed", best},
            {"cases", static_cast<int>(sweep.cases.size())},
            {"computed", sweep.computed},
            {"reused", sweep.reused},
            {"failed", sweep.failed},
            {"valid", counts.valid},
            {"invalid", counts.invalid},
            {"invalid_reasons", counts.reasons},
            {"invalid_cases", invalid},
            {"wall_time_s", sweep.wall_time},
            {"cases_per_minute", sweep.cases_per_minute()},
            {"confirm", {{"rounds", run.confirm_rounds},
                         {"runs", run.confirm_cases.size()},
                         {"budget", in.confirm_budget},
                         {"valid", confirm_counts.valid},
                         {"invalid", confirm_counts.invalid},
                         {"failed", confirm_counts.failed}}},
            {"surfaces", surfaces},
            {"mesh_check", mesh_json}};
}

std::vector<std::string> doe_console_lines(const DoeRun& run) {
    const DoeInputs& in = *run.inputs;
    const ResponseTerms terms{in.log_response};
    const doe::SweepResult& sweep = run.sweep;
    const int n = static_cast<int>(run.sweep.cases.size());
    std::vector<std::string> lines;
    for (const std::string& r : in.fit_responses) lines.push_back(lead_text(run, r, false));
    lines.push_back(std::to_string(n) + " cases (" + std::to_string(sweep.computed) + " computed, " +
                    std::to_string(sweep.reused) + " reused): " + counts_text(count_cases(sweep.cases)) + "; " +
                    fmt("%.1f", sweep.cases_per_minute()) + " cases/min");
    for (const auto& f : run.fits)
        lines.push_back("  " + f.response + " " + f.surrogate->name() + ": predicted minimum " + fmt("%.4g", f.predicted) +
                        " at " + point_text(in.factors, f.optimum.x) + ", confirming run " + confirm_text(f, terms));
    return lines;
}

}  // namespace crushpad::studies
