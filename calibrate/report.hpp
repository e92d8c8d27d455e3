#pragma once
// What a calibration returns, with everything a report needs: the fitted parameters with
// standard errors and intervals, the covariance and correlation with warnings, the Ceres summary,
// and per experiment and channel the test, start-model and calibrated-model curves on the
// comparison grid with their error metrics, for the fitted tests and, separately, for the tests
// the model was not fitted to (prediction). report_markdown() and write_overlay_charts() turn it
// into the report's text and charts.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "calibrate/channel.hpp"
#include "calibrate/covariance.hpp"
#include "calibrate/metrics.hpp"
#include "core/chart.hpp"

namespace crushpad::calibrate {

struct ParameterEstimate : ParameterDescription {  ///< start and value in SI
    double value = 0.0;
    double standard_error = 0.0;      ///< SI; +inf when the data do not determine it
    double lower = 0.0, upper = 0.0;  ///< confidence interval (covariance.confidence)
    double bound_lower = 0.0, bound_upper = 0.0;  ///< the fit's bounds (+-inf: none)
    bool at_bound = false;
};

/// One test channel against the model, at the start and at the calibrated parameters.
struct ChannelReport : ChannelDescription {  ///< unit: of the curves (the model history's)
    std::string experiment;
    double time_offset = 0.0;    ///< s, applied to the calibrated model curve (start: its start value)
    std::vector<double> times;   ///< s, test time
    std::vector<double> test, start_model, calibrated_model;
    CurveErrors start, calibrated;
    std::string metrics_problem;  ///< "" unless the metrics could not be computed (why)
};

/// One scalar target against the model, at the start and at the calibrated parameters.
struct TargetReport : TargetDescription {
    std::string experiment;
    double target = 0.0, start = 0.0, calibrated = 0.0;  ///< in unit
    double start_error = 0.0, calibrated_error = 0.0;    ///< (model - target) / |target|
};

struct ExperimentReport {
    std::string name;
    bool fitted = true;          ///< false: a prediction (not fitted to)
    std::vector<ChannelReport> channels;
    std::vector<TargetReport> targets;
    double start_cost = 0.0, calibrated_cost = 0.0;  ///< 1/2 sum r^2 of this experiment
    std::vector<std::string> warnings;  ///< model warnings and invalid runs at the calibrated point
};

struct SolverReport {
    std::string brief;           ///< ceres::Solver::Summary::BriefReport()
    std::string full;            ///< FullReport()
    std::string termination;     ///< CONVERGENCE, NO_CONVERGENCE, ...
    std::string message;         ///< Ceres' reason
    bool converged = false;
    int iterations = 0;          ///< successful + unsuccessful steps
    double initial_cost = 0.0, final_cost = 0.0;
    double seconds = 0.0;        ///< wall time of the solve
    std::size_t residuals = 0, parameters = 0;
    std::size_t failed_evaluations = 0;  ///< model runs that failed at trial points
    std::size_t model_runs = 0;          ///< runs of an experiment's model during the solve
    std::size_t derivative_runs = 0;     ///< of which with derivatives
    std::string derivatives;     ///< "exact (...) for a, b; central differences for c; ..."
};

struct CalibrationResult {
    std::vector<ParameterEstimate> parameters;
    CovarianceResult covariance;
    SolverReport solver;
    std::vector<ExperimentReport> fitted;     ///< the tests fitted to
    std::vector<ExperimentReport> predicted;  ///< the tests not fitted to, run with the calibrated values
    std::vector<std::string> warnings;        ///< everything a reader must see (covariance's included)

    /// The calibrated model parameters by key, SI (time offsets left out): what a sled study loads.
    std::vector<std::pair<std::string, double>> values() const;
};

/// The report as Markdown: parameters, warnings, correlation, per-channel metrics of the fit and
/// of the prediction, targets, and the Ceres summary. `chart_files` (optional, from
/// write_overlay_charts, relative to the report) are linked under their channels;
/// `target_charts` (optional: the fitted tests' targets chart, then the predictions') under the
/// target tables.
std::string report_markdown(const CalibrationResult& result, const std::vector<std::filesystem::path>& chart_files = {},
                            const std::vector<std::filesystem::path>& target_charts = {});

/// The scalar targets of some experiments (the fitted ones, or the predicted ones) as a chart: each
/// target's error (model - target) / |target| in percent at the start and calibrated values, the
/// targets numbered in the report's order and grouped by experiment (named on the chart).
/// nullopt when the experiments have no targets.
std::optional<core::LineChart> targets_chart(const std::vector<ExperimentReport>& experiments, const std::string& title);

/// Overlay of test, start model and calibrated model for one channel.
core::LineChart overlay_chart(const ChannelReport& channel, bool predicted);
/// The overlay written as SVG or PNG (by the extension).
void write_overlay_chart(const ChannelReport& channel, bool predicted, const std::filesystem::path& file);

/// Every channel's overlay into `directory` as "<fit|prediction>_<experiment>_<channel>.<ext>";
/// returns the files written, in report order (fitted, then predicted).
std::vector<std::filesystem::path> write_overlay_charts(const CalibrationResult& result, const std::filesystem::path& directory,
                                                        const std::string& extension = "svg");

}  // namespace crushpad::calibrate
