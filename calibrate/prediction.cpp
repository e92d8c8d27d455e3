#include "calibrate/prediction.hpp"

#include <cmath>

#include "core/error.hpp"

namespace crushpad::calibrate {

namespace {

double cost(const std::vector<double>& r) {
    double s = 0.0;
    for (double v : r) s += v * v;
    return 0.5 * s;
}

double offset_at(const PreparedExperiment& p, const std::vector<double>& x) {
    return p.offset_parameter ? x[*p.offset_parameter] : p.offset;
}

}  // namespace

ExperimentReport compare_experiment(const CalibrationProblem& problem, std::size_t e, const std::vector<double>& x_start,
                                    const std::vector<double>& x_calibrated, bool fitted) {
    const PreparedExperiment& p = problem.experiments()[e];
    const ExperimentEvaluation a = problem.evaluate(e, x_start, false);
    const ExperimentEvaluation b = problem.evaluate(e, x_calibrated, false);
    ExperimentReport r;
    r.name = p.name;
    r.fitted = fitted;
    r.start_cost = cost(a.residuals);
    r.calibrated_cost = cost(b.residuals);
    for (std::size_t i = 0; i < p.channels.size(); ++i) {
        const PreparedChannel& c = p.channels[i];
        ChannelReport ch;
        static_cast<ChannelDescription&>(ch) = c;
        ch.experiment = p.name;
        ch.time_offset = offset_at(p, x_calibrated);
        ch.times = c.times;
        ch.test = c.test;
        ch.start_model = a.channel_model[i];
        ch.calibrated_model = b.channel_model[i];
        try {
            ch.start = curve_errors(ch.times, ch.test, ch.start_model);
            ch.calibrated = curve_errors(ch.times, ch.test, ch.calibrated_model);
        } catch (const Error& err) {
            ch.metrics_problem = err.what();
        }
        r.channels.push_back(std::move(ch));
    }
    for (std::size_t i = 0; i < p.targets.size(); ++i) {
        const PreparedTarget& g = p.targets[i];
        TargetReport t;
        static_cast<TargetDescription&>(t) = g;
        t.experiment = p.name;
        t.target = g.value;
        t.start = a.target_model[i];
        t.calibrated = b.target_model[i];
        const double d = g.value != 0.0 ? std::abs(g.value) : g.scale;
        t.start_error = (t.start - g.value) / d;
        t.calibrated_error = (t.calibrated - g.value) / d;
        r.targets.push_back(t);
    }
    if (!b.quality.valid) {
        std::string why;
        for (const std::string& s : b.quality.reasons) why += (why.empty() ? "" : "; ") + s;
        r.warnings.push_back("experiment '" + p.name + "': the model run at the calibrated values is not valid: " + why);
    }
    for (const std::string& w : b.warnings) r.warnings.push_back("experiment '" + p.name + "': " + w);
    return r;
}

std::vector<ExperimentReport> predict(std::vector<Experiment> validation, const std::vector<FitParameter>& parameters,
                                      const std::vector<double>& calibrated, const ProblemOptions& options) {
    if (validation.empty()) return {};
    if (calibrated.size() != parameters.size())
        throw Error("predict: " + std::to_string(calibrated.size()) + " calibrated values for " + std::to_string(parameters.size()) +
                    " parameters");
    for (Experiment& e : validation) load_test_data(e);
    const CalibrationProblem problem(std::move(validation), parameters, options, false);
    const std::vector<double> start = problem.start();
    std::vector<ExperimentReport> out;
    for (std::size_t e = 0; e < problem.experiments().size(); ++e) out.push_back(compare_experiment(problem, e, start, calibrated, false));
    return out;
}

}  // namespace crushpad::calibrate
