#include "calibrate/report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/chart.hpp"
#include "core/chart_series.hpp"
#include "core/enum_names.hpp"
#include "core/error.hpp"
#include "core/parameters.hpp"

namespace crushpad::calibrate {

namespace {

std::string num(double v) { return core::table_number(v); }

std::string pct(double v) { return std::isfinite(v) ? core::message_number(100.0 * v) + "%" : "-"; }

std::string ms(double s) { return core::message_number(1e3 * s) + " ms"; }

std::string file_safe(std::string s) {
    for (char& c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
    return s;
}

constexpr core::EnumName<TargetKind> target_kind_texts[] = {
    {TargetKind::Response, "response"}, {TargetKind::Peak, "peak"}, {TargetKind::Hic, "HIC"}};

std::string_view kind_text(TargetKind k) { return core::enum_name(target_kind_texts, k, ""); }

void channel_table(std::ostringstream& md, const std::vector<ExperimentReport>& list,
                   const std::vector<std::filesystem::path>& charts, std::size_t& chart, const std::filesystem::path& target_chart) {
    bool channels = false;
    for (const ExperimentReport& x : list) channels = channels || !x.channels.empty();
    if (channels) {
    md << "| experiment | channel | CFC | NRMSE start -> cal. | peak error | timing error | S&G M / P / C | ISO 18571 Z / EP / EM / ES | rating |\n";
    md << "|---|---|---|---|---|---|---|---|---|\n";
    for (const ExperimentReport& x : list)
        for (const ChannelReport& c : x.channels) {
            md << "| " << c.experiment << " | " << c.name << " (" << c.unit << ") | " << num(c.cfc) << " | ";
            if (!c.metrics_problem.empty()) {
                md << c.metrics_problem << " | | | | | |\n";
                continue;
            }
            const CurveErrors& s = c.start;
            const CurveErrors& e = c.calibrated;
            const Iso18571Result& i = e.iso18571;
            md << num(s.nrmse) << " -> " << num(e.nrmse) << " | " << pct(e.peak_error) << " | " << ms(e.timing_error) << " | "
               << num(e.sprague_geers.magnitude) << " / " << num(e.sprague_geers.phase) << " / "
               << num(e.sprague_geers.comprehensive) << " | " << num(i.corridor) << " / " << num(i.phase) << " / " << num(i.magnitude)
               << " / " << num(i.slope) << " | " << num(i.rating) << " " << i.grade << " (start " << num(s.iso18571.rating) << ") |\n";
        }
    md << "\n";
    for (const ExperimentReport& x : list)
        for (const ChannelReport& c : x.channels) {
            if (chart < charts.size()) md << "![" << c.experiment << " " << c.name << "](" << charts[chart].generic_string() << ")\n";
            ++chart;
        }
    md << "\n";
    }
    bool any = false;
    for (const ExperimentReport& x : list) any = any || !x.targets.empty();
    if (!any) return;
    md << "| experiment | target | kind | value | start | calibrated | error start -> cal. |\n|---|---|---|---|---|---|---|\n";
    for (const ExperimentReport& x : list)
        for (const TargetReport& t : x.targets)
            md << "| " << t.experiment << " | " << t.name << " | " << kind_text(t.kind) << " | " << num(t.target) << " " << t.unit << " | "
               << num(t.start) << " | " << num(t.calibrated) << " | " << pct(t.start_error) << " -> " << pct(t.calibrated_error) << " |\n";
    md << "\n";
    if (!target_chart.empty()) md << "![targets](" << target_chart.generic_string() << ")\n\n";
}

}  // namespace

std::string report_markdown(const CalibrationResult& r, const std::vector<std::filesystem::path>& charts,
                            const std::vector<std::filesystem::path>& target_charts) {
    const auto target_chart = [&](std::size_t i) { return i < target_charts.size() ? target_charts[i] : std::filesystem::path(); };
    std::ostringstream md;
    const CovarianceResult& c = r.covariance;
    md << "## Calibrated parameters\n\n";
    md << "| parameter | unit | start | calibrated | standard error | " << num(100.0 * c.confidence) << "% interval | bounds |\n";
    md << "|---|---|---|---|---|---|---|\n";
    for (const ParameterEstimate& p : r.parameters)
        md << "| " << p.name << (p.log_scale ? " (log)" : "") << " | " << p.unit << " | " << num(p.start) << " | " << num(p.value)
           << (p.at_bound ? " (at bound)" : "") << " | " << num(p.standard_error) << " | [" << num(p.lower) << ", " << num(p.upper)
           << "] | [" << num(p.bound_lower) << ", " << num(p.bound_upper) << "] |\n";
    md << "\nNoise " << (c.noise_from_residuals ? "estimated from the residuals" : "from the scales (no spare residuals)")
       << ", " << num(c.degrees_of_freedom) << " effective degrees of freedom, t = " << num(c.quantile) << "; derivatives: "
       << r.solver.derivatives << ".\n\n";
    if (!r.warnings.empty()) {
        md << "### Warnings\n\n";
        for (const std::string& w : r.warnings) md << "- " << w << "\n";
        md << "\n";
    }
    if (r.parameters.size() > 1 && c.computed) {
        md << "### Correlation\n\n|   |";
        for (const ParameterEstimate& p : r.parameters) md << " " << p.name << " |";
        md << "\n|---|";
        for (std::size_t j = 0; j < r.parameters.size(); ++j) md << "---|";
        md << "\n";
        for (std::size_t i = 0; i < r.parameters.size(); ++i) {
            md << "| " << r.parameters[i].name << " |";
            for (std::size_t j = 0; j < r.parameters.size(); ++j) md << " " << num(c.correlation[i][j]) << " |";
            md << "\n";
        }
        md << "\n";
    }
    if (!c.channels.empty()) {
        md << "### Residuals\n\n| experiment | channel | samples | RMS residual | lag-1 autocorrelation | effective samples |\n";
        md << "|---|---|---|---|---|---|\n";
        for (const ChannelNoise& n : c.channels)
            md << "| " << n.experiment << " | " << n.channel << " | " << n.samples << " | " << num(n.rms) << " | " << num(n.autocorrelation)
               << " | " << num(n.effective_samples) << " |\n";
        md << "\n";
    }
    std::size_t chart = 0;
    md << "## Fit (tests fitted to)\n\n";
    channel_table(md, r.fitted, charts, chart, target_chart(0));
    if (!r.predicted.empty()) {
        md << "## Prediction (tests not fitted to)\n\n";
        channel_table(md, r.predicted, charts, chart, target_chart(1));
    }
    md << "## Solver\n\n" << r.solver.brief << "\n\n```\n" << r.solver.full << "```\n";
    return md.str();
}

std::optional<core::LineChart> targets_chart(const std::vector<ExperimentReport>& list, const std::string& title) {
    core::LineChart chart = core::line_chart(title, "target (numbered in the order of the report's table)",
                                             "model error against the target (%)");
    core::Series start, calibrated;
    start.label = "start values";
    start.style = core::LineStyle::Points;
    start.color = 7;
    calibrated.label = "calibrated values";
    calibrated.style = core::LineStyle::Points;
    calibrated.color = 1;
    double top = 0.0, bottom = 0.0;
    int n = 0;
    for (const ExperimentReport& x : list) {
        if (x.targets.empty()) continue;
        chart.annotations.push_back({n + 0.6, 0.0, x.name});  // y set below, once the range is known
        for (const TargetReport& t : x.targets) {
            ++n;
            start.x.push_back(n);
            start.y.push_back(100.0 * t.start_error);
            calibrated.x.push_back(n);
            calibrated.y.push_back(100.0 * t.calibrated_error);
            top = std::max({top, 100.0 * t.start_error, 100.0 * t.calibrated_error});
            bottom = std::min({bottom, 100.0 * t.start_error, 100.0 * t.calibrated_error});
        }
    }
    if (n == 0) return std::nullopt;
    // The experiments' names along the bottom, below the data (the legend takes the top).
    const double span = std::max(top - bottom, 1.0);
    chart.y_range = std::make_pair(bottom - 0.18 * span, top + 0.08 * span);
    for (auto& a : chart.annotations) a.y = bottom - 0.11 * span;
    chart.series = {start, calibrated, core::level_line("the target (0%)", 0.5, n + 0.5, 0.0, core::LineStyle::Dashed, 0)};
    return chart;
}

core::LineChart overlay_chart(const ChannelReport& c, bool predicted) {
    core::LineChart chart;
    chart.title = c.experiment + ": " + c.name + (predicted ? " (prediction)" : " (fit)");
    chart.x_label = "time (ms)";
    chart.y_label = c.history + " (" + c.unit + ")";
    std::vector<double> t(c.times.size());
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = 1e3 * c.times[i];
    chart.series.push_back({"test", t, c.test, core::LineStyle::Solid, 7});
    chart.series.push_back({"start model", t, c.start_model, core::LineStyle::Dashed, 0});
    chart.series.push_back({"calibrated model", t, c.calibrated_model, core::LineStyle::Solid, 1});
    return chart;
}

void write_overlay_chart(const ChannelReport& c, bool predicted, const std::filesystem::path& file) {
    core::write_chart(overlay_chart(c, predicted), file);
}

std::vector<std::filesystem::path> write_overlay_charts(const CalibrationResult& r, const std::filesystem::path& directory,
                                                        const std::string& extension) {
    std::filesystem::create_directories(directory);
    std::vector<std::filesystem::path> files;
    for (const auto* list : {&r.fitted, &r.predicted})
        for (const ExperimentReport& x : *list)
            for (const ChannelReport& c : x.channels) {
                const std::filesystem::path f =
                    directory / (std::string(x.fitted ? "fit_" : "prediction_") + file_safe(x.name) + "_" + file_safe(c.name) + "." + extension);
                write_overlay_chart(c, !x.fitted, f);
                files.push_back(f);
            }
    return files;
}

}  // namespace crushpad::calibrate
