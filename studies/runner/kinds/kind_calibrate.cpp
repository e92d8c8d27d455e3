// Study kind `calibrate`: each [[fits]] entry calibrated with calibrate::calibrate (Ceres, the
// covariance, the metrics of the fit and the prediction of the tests not fitted to), then its
// overlay charts, its calibrated parameter file, its section of report.md and of summary.json.
// The schema and the inputs are in calibrate_inputs.cpp.
#include "studies/runner/kinds/kind_calibrate.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "calibrate/parameter_file.hpp"
#include "core/parameters.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/results/summary.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies {
namespace {

std::string num(double v) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (std::isnan(v)) return "-";
    return core::message_number(v);
}

std::string pct(double v) { return std::isfinite(v) ? fmt("%+.1f", 100.0 * v) + "%" : "-"; }

std::string file_safe(std::string s) {
    for (char& c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
    return s;
}

std::string now_text() {
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

struct FitRun {
    const CalibrateFit* fit = nullptr;
    calibrate::CalibrationResult result;
    std::vector<std::string> charts;  ///< PNG files, in report order (fitted, then predicted)
    std::vector<std::string> target_charts;  ///< the fitted tests' targets chart, the predictions' ("" for none)
    std::string parameter_file;
};

std::string parameter_file_name(const CalibrateFit& f) { return "calibrated_" + f.name + ".toml"; }

// The overlay charts of every channel, fitted then predicted, as report_markdown orders them.
std::vector<std::string> write_charts(const FitRun& run, ResultDir& results) {
    std::vector<std::string> pngs;
    for (const auto* list : {&run.result.fitted, &run.result.predicted})
        for (const calibrate::ExperimentReport& x : *list)
            for (const calibrate::ChannelReport& c : x.channels) {
                const std::string stem = run.fit->name + (x.fitted ? "_fit_" : "_prediction_") + file_safe(x.name) + "_" + file_safe(c.name);
                results.write_chart(stem, calibrate::overlay_chart(c, !x.fitted));
                pngs.push_back(stem + ".png");
            }
    return pngs;
}

// The targets of the fitted tests and of the predicted ones, one chart each.
std::vector<std::string> write_target_charts(const FitRun& run, ResultDir& results) {
    std::vector<std::string> pngs;
    for (const auto* list : {&run.result.fitted, &run.result.predicted}) {
        const bool fitted = list == &run.result.fitted;
        const std::string stem = run.fit->name + (fitted ? "_fit_targets" : "_prediction_targets");
        const auto chart = calibrate::targets_chart(*list, "Fit " + run.fit->name + ": targets of the tests " +
                                                               (fitted ? "fitted" : "predicted (not fitted)"));
        if (chart) results.write_chart(stem, *chart);
        pngs.push_back(chart ? stem + ".png" : "");
    }
    return pngs;
}

// The library writes the file itself: write it aside, then put it in atomically and recorded.
void write_parameter_file(const StudyFile& study, FitRun& run, ResultDir& results) {
    calibrate::Provenance p;
    p.study = study.name;
    p.study_file = study.file;
    p.created = now_text();
    p.description = run.fit->description.empty() ? study.description : run.fit->description;
    p.extra.emplace_back("fit", run.fit->name);
    run.parameter_file = parameter_file_name(*run.fit);
    const std::filesystem::path aside = results.directory() / ("." + run.parameter_file + ".part");
    calibrate::write_parameter_file(aside, run.result, p);
    std::ifstream file(aside, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    file.close();
    std::filesystem::remove(aside);
    results.write_text(run.parameter_file, text.str());
}

const CalibrateParameter* parameter_input(const CalibrateInputs& in, const std::string& name) {
    for (const CalibrateParameter& p : in.parameters)
        if (p.fit.key == name) return &p;
    return nullptr;
}

bool inside(const calibrate::ParameterEstimate& e, double truth) { return truth >= e.lower && truth <= e.upper; }

// Headings of the library's report one level down, under the fit's own.
std::string demoted(const std::string& md) {
    std::istringstream in(md);
    std::string line, out;
    bool code = false;
    while (std::getline(in, line)) {
        if (line.rfind("```", 0) == 0) code = !code;
        if (!code && line.rfind("#", 0) == 0) line = "#" + line;
        out += line + "\n";
    }
    return out;
}

std::string experiments_table(const CalibrateInputs& in, const std::filesystem::path& here) {
    std::string md = "| experiment | model study | test file | channels | targets | time offset |\n|---|---|---|---|---|---|\n";
    for (const CalibrateExperiment& x : in.experiments) {
        const calibrate::Experiment& e = x.experiment;
        std::string channels, targets;
        for (const auto& c : e.channels) channels += (channels.empty() ? "" : ", ") + c.test_channel + " -> " + c.history;
        for (const auto& t : e.targets)
            targets += (targets.empty() ? "" : ", ") + (t.name.empty() ? t.response : t.name) + " " + num(t.value) +
                       (t.unit.empty() ? "" : " " + t.unit);
        md += "| " + e.name + " | `" + std::filesystem::relative(x.model_file, here).generic_string() + "` | " +
              (e.test_file.empty() ? "-" : std::string("`") + std::filesystem::relative(e.test_file, here).generic_string() + "`") + " | " +
              (channels.empty() ? "-" : channels) + " | " + (targets.empty() ? "-" : targets) + " | " +
              (e.offset.fit ? "fitted in [" + num(1e3 * e.offset.lower) + ", " + num(1e3 * e.offset.upper) + "] ms"
                            : num(1e3 * e.offset.value) + " ms") +
              " |\n";
    }
    return md;
}

std::string summary_tables(const CalibrateInputs& in, const std::vector<FitRun>& runs) {
    std::string md = "| fit | fitted to | predicts | termination | iterations | cost start -> calibrated | model runs | wall |\n"
                     "|---|---|---|---|---|---|---|---|\n";
    auto names = [](const std::vector<std::string>& v) {
        std::string s;
        for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
        return s.empty() ? std::string("-") : s;
    };
    for (const FitRun& r : runs) {
        const calibrate::SolverReport& s = r.result.solver;
        md += "| " + r.fit->name + " | " + names(r.fit->fit) + " | " + names(r.fit->predict) + " | " + s.termination + " | " +
              std::to_string(s.iterations) + " | " + num(s.initial_cost) + " -> " + num(s.final_cost) + " | " +
              std::to_string(s.model_runs) + " | " + fmt("%.1f", s.seconds) + " s |\n";
    }
    const double confidence = runs.empty() ? 0.95 : runs.front().result.covariance.confidence;
    md += "\nCalibrated values with standard errors and " + num(100.0 * confidence) + "% intervals (SI):\n\n| parameter | unit | start |";
    for (const FitRun& r : runs) md += " " + r.fit->name + " |";
    md += "\n|---|---|---|";
    for (std::size_t i = 0; i < runs.size(); ++i) md += "---|";
    md += "\n";
    if (runs.empty()) return md;
    // By key: a fit fits only its own parameters ([[fits]].parameters); the others are "not fitted".
    for (const CalibrateParameter& in_p : in.parameters) {
        const calibrate::ParameterEstimate* p0 = nullptr;
        for (const FitRun& r : runs)
            for (const calibrate::ParameterEstimate& e : r.result.parameters)
                if (!p0 && e.name == in_p.fit.key) p0 = &e;
        if (!p0) continue;
        md += "| " + p0->name + " | " + p0->unit + " | " + num(p0->start) + " |";
        for (const FitRun& r : runs) {
            const calibrate::ParameterEstimate* p = nullptr;
            for (const calibrate::ParameterEstimate& e : r.result.parameters)
                if (e.name == in_p.fit.key) p = &e;
            if (!p) {
                md += " not fitted |";
                continue;
            }
            md += std::string(" ") + num(p->value) + (p->at_bound ? " (at bound)" : "") + " +- " + num(p->standard_error) + " [" +
                  num(p->lower) + ", " + num(p->upper) + "] |";
        }
        md += "\n";
    }
    // Time offsets differ by fit (each fit has its own experiments): listed in each fit's section.

    bool any_truth = false;
    for (const CalibrateParameter& p : in.parameters) any_truth = any_truth || p.truth.has_value();
    if (any_truth) {
        md += "\n### Known values against the reported intervals\n\n| fit | parameter | truth | calibrated | relative error | "
              "interval | truth inside |\n|---|---|---|---|---|---|---|\n";
        for (const FitRun& r : runs)
            for (const calibrate::ParameterEstimate& e : r.result.parameters) {
                const CalibrateParameter* p = parameter_input(in, e.name);
                if (!p || !p->truth) continue;
                md += "| " + r.fit->name + " | " + e.name + " | " + num(*p->truth) + " | " + num(e.value) + " | " +
                      pct((e.value - *p->truth) / *p->truth) + " | [" + num(e.lower) + ", " + num(e.upper) + "] | " +
                      (inside(e, *p->truth) ? "yes" : "**no**") + " |\n";
            }
    }

    // Targets beside other codes' values: the calibrated model's errors in the fit and in the
    // prediction next to theirs.
    bool any_codes = false;
    for (const CalibrateExperiment& x : in.experiments)
        for (const auto& c : x.codes) any_codes = any_codes || !c.empty();
    if (any_codes) {
        md += "\n### Targets: the calibrated model beside other codes\n\nErrors relative to the test value; \"fit\" rows are "
              "fitted to that value, \"prediction\" rows were not.\n\n| fit | role | experiment | target | test | start model | "
              "calibrated model | other codes |\n|---|---|---|---|---|---|---|---|\n";
        for (const FitRun& r : runs)
            for (const auto* list : {&r.result.fitted, &r.result.predicted})
                for (const calibrate::ExperimentReport& x : *list) {
                    const CalibrateExperiment& input = in.experiment(x.name);
                    for (std::size_t i = 0; i < x.targets.size(); ++i) {
                        const calibrate::TargetReport& t = x.targets[i];
                        std::string codes;
                        if (i < input.codes.size())
                            for (const CodeValue& c : input.codes[i])
                                codes += (codes.empty() ? "" : ", ") + c.code + " " + num(c.value) + " (" +
                                         pct((c.value - t.target) / std::abs(t.target)) + ")";
                        md += "| " + r.fit->name + " | " + (x.fitted ? "fit" : "prediction") + " | " + x.name + " | " + t.name +
                              " | " + num(t.target) + (t.unit.empty() ? "" : " " + t.unit) + " | " + num(t.start) + " (" +
                              pct(t.start_error) + ") | " + num(t.calibrated) + " (" + pct(t.calibrated_error) + ") | " +
                              (codes.empty() ? "-" : codes) + " |\n";
                    }
                }
    }
    return md;
}

std::string report(const StudyFile& study, const CalibrateInputs& in, const std::vector<FitRun>& runs) {
    const std::filesystem::path here = std::filesystem::path(study.file).parent_path();
    std::string md = "# " + study.name + "\n\n";
    if (!study.description.empty()) md += study.description + "\n\n";
    md += "Calibration with Ceres (`calibrate`, calibrate/README.md): the parameters below fitted by least squares to the "
          "tests of each fit, their covariance, the comparison of every channel and target before and after, and the "
          "calibrated model run on the tests it was **not** fitted to (prediction).\n\n## Experiments\n\n";
    md += experiments_table(in, here);
    md += "\n## Summary\n\n" + summary_tables(in, runs);
    for (const FitRun& r : runs) {
        md += "\n## Fit `" + r.fit->name + "`\n\n";
        if (!r.fit->description.empty()) md += r.fit->description + "\n\n";
        md += "Calibrated parameter file: [" + r.parameter_file + "](" + r.parameter_file +
              ") (a sled study loads it with `model.parameter_file`).\n\n";
        std::vector<std::filesystem::path> charts(r.charts.begin(), r.charts.end());
        std::vector<std::filesystem::path> target_charts(r.target_charts.begin(), r.target_charts.end());
        md += demoted(calibrate::report_markdown(r.result, charts, target_charts));
    }
    md += "\nVector versions of the charts: the same names with .svg. Every number: [summary.json](summary.json).\n";
    return md;
}

nlohmann::json finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json errors_json(const calibrate::CurveErrors& e) {
    return {{"nrmse", finite(e.nrmse)},
            {"peak_error", finite(e.peak_error)},
            {"timing_error_s", finite(e.timing_error)},
            {"sprague_geers", {{"magnitude", finite(e.sprague_geers.magnitude)}, {"phase", finite(e.sprague_geers.phase)},
                               {"comprehensive", finite(e.sprague_geers.comprehensive)}}},
            {"iso18571", {{"corridor", finite(e.iso18571.corridor)}, {"phase", finite(e.iso18571.phase)},
                          {"magnitude", finite(e.iso18571.magnitude)}, {"slope", finite(e.iso18571.slope)},
                          {"rating", finite(e.iso18571.rating)}, {"grade", e.iso18571.grade}}}};
}

nlohmann::json experiments_json(const std::vector<calibrate::ExperimentReport>& list) {
    nlohmann::json out = nlohmann::json::array();
    for (const calibrate::ExperimentReport& x : list) {
        nlohmann::json channels = nlohmann::json::array(), targets = nlohmann::json::array();
        for (const calibrate::ChannelReport& c : x.channels)
            channels.push_back({{"name", c.name}, {"history", c.history}, {"unit", c.unit}, {"test_channel", c.test_channel},
                                {"cfc", c.cfc}, {"time_offset_s", c.time_offset}, {"metrics_problem", c.metrics_problem},
                                {"start", errors_json(c.start)}, {"calibrated", errors_json(c.calibrated)}});
        for (const calibrate::TargetReport& t : x.targets)
            targets.push_back({{"name", t.name}, {"response", t.response}, {"unit", t.unit}, {"target", t.target},
                               {"start", t.start}, {"calibrated", t.calibrated}, {"start_error", finite(t.start_error)},
                               {"calibrated_error", finite(t.calibrated_error)}});
        out.push_back({{"name", x.name}, {"fitted", x.fitted}, {"start_cost", x.start_cost}, {"calibrated_cost", x.calibrated_cost},
                       {"channels", channels}, {"targets", targets}, {"warnings", x.warnings}});
    }
    return out;
}

nlohmann::json fit_json(const CalibrateInputs& in, const FitRun& r) {
    nlohmann::json parameters = nlohmann::json::array();
    for (const calibrate::ParameterEstimate& e : r.result.parameters) {
        nlohmann::json p = {{"name", e.name},
                            {"unit", e.unit},
                            {"start", e.start},
                            {"value", e.value},
                            {"standard_error", finite(e.standard_error)},
                            {"lower", finite(e.lower)},
                            {"upper", finite(e.upper)},
                            {"bounds", {finite(e.bound_lower), finite(e.bound_upper)}},
                            {"log_scale", e.log_scale},
                            {"time_offset", e.time_offset},
                            {"at_bound", e.at_bound},
                            {"derivative", e.derivative}};
        if (const CalibrateParameter* input = parameter_input(in, e.name); input && input->truth) {
            p["truth"] = *input->truth;
            p["truth_inside_interval"] = inside(e, *input->truth);
        }
        parameters.push_back(p);
    }
    const calibrate::SolverReport& s = r.result.solver;
    const calibrate::CovarianceResult& c = r.result.covariance;
    return {{"name", r.fit->name},
            {"fit", r.fit->fit},
            {"predict", r.fit->predict},
            {"parameters", parameters},
            {"parameter_file", r.parameter_file},
            {"solver", {{"termination", s.termination}, {"message", s.message}, {"converged", s.converged},
                        {"iterations", s.iterations}, {"initial_cost", s.initial_cost}, {"final_cost", s.final_cost},
                        {"seconds", s.seconds}, {"residuals", s.residuals}, {"model_runs", s.model_runs},
                        {"derivative_runs", s.derivative_runs}, {"derivatives", s.derivatives}}},
            {"covariance", {{"computed", c.computed}, {"confidence", c.confidence}, {"degrees_of_freedom", c.degrees_of_freedom},
                            {"noise_from_residuals", c.noise_from_residuals}, {"rank", c.rank},
                            {"undetermined", c.undetermined}}},
            {"warnings", r.result.warnings},
            {"fitted", experiments_json(r.result.fitted)},
            {"predicted", experiments_json(r.result.predicted)},
            {"charts", r.charts}};
}

std::vector<std::string> console_lines(const CalibrateInputs& in, const std::vector<FitRun>& runs) {
    std::vector<std::string> lines;
    for (const FitRun& r : runs) {
        std::string line = r.fit->name + ": " + r.result.solver.termination + " after " + std::to_string(r.result.solver.iterations) +
                           " iterations;";
        for (const calibrate::ParameterEstimate& e : r.result.parameters) {
            line += " " + e.name + " " + num(e.value) + (e.unit.empty() ? "" : " " + e.unit);
            if (const CalibrateParameter* p = parameter_input(in, e.name); p && p->truth)
                line += std::string(" (truth ") + num(*p->truth) + (inside(e, *p->truth) ? ", inside" : ", OUTSIDE") + " the interval)";
        }
        lines.push_back(line);
        for (const calibrate::ExperimentReport& x : r.result.predicted) {
            std::string p = "  prediction of " + x.name + ":";
            for (const calibrate::TargetReport& t : x.targets) p += " " + t.name + " " + pct(t.calibrated_error);
            for (const calibrate::ChannelReport& c : x.channels) p += " " + c.name + " NRMSE " + num(c.calibrated.nrmse);
            lines.push_back(p);
        }
        if (!r.result.warnings.empty())
            lines.push_back("  " + std::to_string(r.result.warnings.size()) + " warning(s) in report.md");
    }
    return lines;
}

StudyOutcome run_calibrate(const StudyFile& study, ResultDir& results, const Progress& progress) {
    CalibrateInputs in = calibrate_inputs(study);
    write_synthetic_tests(in, results.directory() / "test_data");
    std::vector<FitRun> runs;
    for (std::size_t i = 0; i < in.fits.size(); ++i) {
        const CalibrateFit& f = in.fits[i];
        progress(0.9 * static_cast<double>(i) / static_cast<double>(in.fits.size()), "fitting " + f.name);
        FitRun run;
        run.fit = &f;
        try {
            run.result = calibrate::calibrate(in.spec(f));
        } catch (const core::ParameterError& e) {
            throw Error(study.file + ": fit '" + f.name + "': parameter '" + e.key() + "': " + e.problem());
        } catch (const Error& e) {
            throw Error(study.file + ": fit '" + f.name + "': " + e.what());
        }
        run.charts = write_charts(run, results);
        run.target_charts = write_target_charts(run, results);
        write_parameter_file(study, run, results);
        runs.push_back(std::move(run));
    }
    progress(0.95, "writing report.md and summary.json");
    results.write_text("report.md", report(study, in, runs));
    nlohmann::json fits = nlohmann::json::array();
    for (const FitRun& r : runs) fits.push_back(fit_json(in, r));
    write_summary(study, results, {{"inputs", study.values.to_json()}, {"fits", fits}});
    progress(1.0, "done");
    StudyOutcome outcome;
    outcome.lines = console_lines(in, runs);
    return outcome;
}

}  // namespace

StudyKind calibrate_kind() {
    return {"calibrate",
            "Fits named parameters of model studies (sled studies of one run: joint stiffness and damping, contact, belt "
            "and lumbar parameters) to tests with Ceres: time-history channels from CSV or ISO-MME, CFC filtered alike, "
            "and scalar targets (peaks, HIC with its window); standard errors, intervals, correlations and rank-deficiency "
            "warnings; NRMSE, Sprague-Geers and ISO/TS 18571 per channel; the calibrated model run on the tests not fitted "
            "to. Writes <fit>_fit_*/<fit>_prediction_* .svg/.png overlays and <fit>_fit_targets/<fit>_prediction_targets charts of the scalar targets, calibrated_<fit>.toml (for a sled study's "
            "model.parameter_file), summary.json and report.md.",
            calibrate_schema(), check_calibrate_study, run_calibrate, nullptr};
}

}  // namespace crushpad::studies
