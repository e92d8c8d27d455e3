// Study kind `mesh_convergence`: a refinement series of one mesh key (padding.element_size) for
// each of a few variants of a model (element formulations, hourglass settings), run resumably into
// cases.csv (doe::run_sweep), each series judged converged or not (the change between its two
// finest valid runs against convergence.tolerance; with three meshes at a constant ratio, the
// observed order, Richardson's extrapolation and Roache's grid convergence index), and the
// variants' converged answers set side by side. A number set by the mesh is not a result: this
// kind shows which numbers are not.
#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "doe/progress.hpp"
#include "doe/runner.hpp"
#include "studies/runner/kinds/doe_inputs.hpp"
#include "studies/runner/kinds/doe_steps.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/kinds/mesh_convergence_inputs.hpp"
#include "studies/runner/kinds/mesh_convergence_series.hpp"
#include "studies/runner/results/summary.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies {
namespace {

doe::Design convergence_design(const ConvergenceInputs& in) {
    std::vector<std::string> names;
    for (const auto& v : in.variants) names.push_back(v.name);
    doe::Design d;
    // The level is an integer factor, so each run's key value is the study's own, bit for bit.
    d.factors = {doe::Factor::categorical("variant", names),
                 doe::Factor::integer("level", 0, static_cast<int>(in.sizes.size()) - 1)};
    const auto nv = static_cast<Eigen::Index>(in.variants.size()), nl = static_cast<Eigen::Index>(in.sizes.size());
    d.unit.resize(nv * nl, 2);
    for (Eigen::Index i = 0; i < nv; ++i)
        for (Eigen::Index l = 0; l < nl; ++l) {
            d.unit(i * nl + l, 0) = d.factors[0].unit_of(static_cast<double>(i));
            d.unit(i * nl + l, 1) = d.factors[1].unit_of(static_cast<double>(l));
        }
    return d;
}

std::string unit_of(const ModelStudy& model, const std::string& response) {
    for (const core::ResponseInfo& r : model.model->responses())
        if (r.name == response) return r.unit;
    return "";
}

core::LineChart convergence_chart(const StudyFile& study, const ConvergenceInputs& in,
                                  const std::vector<ConvergenceSeries>& series, std::size_t r, const std::string& unit) {
    const bool mm = in.key.dimension == core::Dimension::Length;
    const double scale = mm ? 1e3 : 1.0;
    core::LineChart c;
    c.title = study.name + ": " + in.responses[r] + " against " + in.key.path;
    c.x_label = in.key.path + (mm ? " (mm)" : " (" + std::string(core::si_unit(in.key.dimension)) + ")");
    // A length response (crush, set) is read in mm.
    const double y_scale = unit == "m" ? 1e3 : 1.0;
    c.y_label = in.responses[r] + (unit.empty() ? "" : " (" + std::string(unit == "m" ? "mm" : unit) + ")");
    // Linear in the element size from 0: where a converging series heads as h -> 0, and its
    // Richardson extrapolation drawn there.
    c.x_range = std::make_pair(0.0, 1.08 * in.sizes.front() * scale);
    for (std::size_t v = 0; v < series.size(); ++v) {
        core::Series valid{series[v].label, {}, {}, core::LineStyle::LinePoints, static_cast<int>(v)};
        core::Series invalid{series[v].label + ": invalid runs (not results)", {}, {}, core::LineStyle::Points, static_cast<int>(v)};
        for (const ConvergenceRun& run : series[v].runs) {
            if (!run.ok) continue;
            auto& s = run.quality.valid ? valid : invalid;
            s.x.push_back(run.size * scale);
            s.y.push_back(run.values[r] * y_scale);
        }
        if (!valid.x.empty()) c.series.push_back(valid);
        if (!invalid.x.empty()) c.series.push_back(invalid);
        if (r == 0 && series[v].extrapolated)
            c.series.push_back({series[v].label + ": Richardson extrapolation", {0.0}, {*series[v].extrapolated * y_scale},
                                core::LineStyle::Points, static_cast<int>(v)});
    }
    if (r == 0 && !in.reference_label.empty()) {
        c.series.push_back({in.reference_label, {0.0, in.sizes.front() * scale},
                            {in.reference_value, in.reference_value}, core::LineStyle::Dashed, 7});
    }
    // Room above the data for the legend (top right), about 8.5% of the height an entry.
    double lo = INFINITY, hi = -INFINITY;
    for (const core::Series& s : c.series)
        for (double y : s.y) lo = std::min(lo, y), hi = std::max(hi, y);
    if (std::isfinite(lo) && std::isfinite(hi)) {
        const double share = std::min(0.6, 0.085 * static_cast<double>(c.series.size()) + 0.04);
        // A response spanning decades (an invalid run's HIC of 30,000 beside valid ones of 500)
        // is drawn on a log scale so that every run stays readable.
        c.log_y = lo > 0.0 && hi / lo > 30.0;
        if (c.log_y) {
            const double l = std::log10(lo), h = std::log10(hi), span = h - l;
            c.y_range = std::make_pair(std::pow(10.0, l - 0.05 * span), std::pow(10.0, h + span * share / (1.0 - share)));
        } else {
            const double span = hi > lo ? hi - lo : std::max(std::abs(hi), 1.0);
            c.y_range = std::make_pair(std::min(0.0, lo - 0.05 * span), hi + span * share / (1.0 - share));
        }
    }
    return c;
}

nlohmann::json series_json(const ConvergenceInputs& in, const ConvergenceSeries& s) {
    nlohmann::json runs = nlohmann::json::array();
    for (const ConvergenceRun& run : s.runs) {
        nlohmann::json values;
        for (std::size_t r = 0; r < in.responses.size(); ++r)
            values[in.responses[r]] = run.ok && std::isfinite(run.values[r]) ? nlohmann::json(run.values[r]) : nlohmann::json();
        runs.push_back({{"value", run.size}, {"ok", run.ok}, {"error", run.error}, {"quality", quality_json(run.quality)},
                        {"responses", values}});
    }
    nlohmann::json j = {{"name", s.name}, {"label", s.label}, {"set", s.set_text}, {"runs", runs},
                        {"converged", s.converged}, {"verdict", s.verdict}};
    j["change"] = s.change ? nlohmann::json(*s.change) : nlohmann::json();
    j["observed_order"] = s.order ? nlohmann::json(*s.order) : nlohmann::json();
    j["extrapolated"] = s.extrapolated ? nlohmann::json(*s.extrapolated) : nlohmann::json();
    j["gci_fine"] = s.gci ? nlohmann::json(*s.gci) : nlohmann::json();
    return j;
}

StudyOutcome run_mesh_convergence(const StudyFile& study, ResultDir& results, const Progress& progress) {
    const ModelStudy model = load_model(study);
    const ConvergenceInputs in = mesh_convergence_inputs(study, model);
    check_model_fingerprints(results.directory() / "model.fingerprint", {{in.model_file.string(), model.fingerprint}});
    progress(0.0, "running the refinement series");
    const doe::SweepOptions opt = sweep_options(results.directory(), in.responses, in.threads, in.retry_failed);
    const doe::Model run = [&](const doe::Case& c) {
        const auto& names = in.variants;
        const auto it = std::find_if(names.begin(), names.end(), [&](const auto& v) { return v.name == c.choice("variant"); });
        const auto v = static_cast<std::size_t>(it - names.begin());
        const auto level = static_cast<std::size_t>(std::lround(c.value("level")));
        try {
            return model.model->evaluate(in.point(model, v, level));
        } catch (const core::ParameterError& e) {
            throw case_error(model.file.string() + " (variant " + c.choice("variant") + ", " + in.value_text(in.sizes[level]) + ")", e);
        }
    };
    const doe::SweepResult sweep = doe::run_sweep(convergence_design(in), run, opt);
    const std::vector<ConvergenceSeries> series = analyse_series(in, sweep.cases);

    std::vector<std::string> units;
    for (const std::string& r : in.responses) units.push_back(unit_of(model, r));
    progress(0.9, "writing charts, report.md and summary.json");
    for (std::size_t r = 0; r < in.responses.size(); ++r)
        results.write_chart("convergence_" + in.responses[r], convergence_chart(study, in, series, r, units[r]));
    results.write_text("report.md", mesh_convergence_report(study, in, series, units));
    nlohmann::json js = nlohmann::json::array();
    for (const ConvergenceSeries& s : series) js.push_back(series_json(in, s));
    const bool all_converged = std::all_of(series.begin(), series.end(), [](const auto& s) { return s.converged; });
    write_summary(study, results, {{"inputs", study.values.to_json()},
                                   {"refinement", {{"key", in.key.path}, {"values", in.sizes}}},
                                   {"lead_response", in.responses.front()},
                                   {"tolerance", in.tolerance},
                                   {"series", js},
                                   {"all_converged", all_converged},
                                   {"cases", {{"computed", sweep.computed}, {"reused", sweep.reused}, {"failed", sweep.failed}}},
                                   {"wall_time_s", sweep.wall_time}});
    progress(1.0, "done");

    StudyOutcome out;
    for (const ConvergenceSeries& s : series) out.lines.push_back(s.label + ": " + s.verdict);
    out.lines.push_back(fmt("%.0f", static_cast<double>(sweep.computed)) + " runs computed, " +
                        fmt("%.0f", static_cast<double>(sweep.reused)) + " reused, " + fmt("%.0f", static_cast<double>(sweep.failed)) +
                        " failed; " + fmt("%.1f", sweep.wall_time) + " s");
    return out;
}

}  // namespace

StudyKind mesh_convergence_kind() {
    StudyKind k;
    k.name = "mesh_convergence";
    k.summary =
        "A refinement series of one mesh key (padding.element_size) for each variant of a model study (element "
        "formulations, hourglass settings), run resumably into cases.csv: each series converged or not (the lead "
        "response's change between its two finest valid runs against convergence.tolerance; with three meshes at a "
        "constant ratio the observed order, Richardson's extrapolation and the grid convergence index), invalid and "
        "failed runs marked, the variants' answers side by side. Writes cases.csv, histories/, "
        "convergence_<response>.svg/.png, report.md and summary.json.";
    k.schema = mesh_convergence_schema();
    k.check = [](const StudyFile& study) { mesh_convergence_inputs(study, load_model(study)); };
    k.run = run_mesh_convergence;
    return k;
}

}  // namespace crushpad::studies
