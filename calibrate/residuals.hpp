#pragma once
// The calibration problem as residuals: the fitted parameters (model parameters by key, shared by
// every experiment, plus each fitted experiment's time offset), and for every experiment one
// residual per comparison sample of each channel and one per scalar target:
//
//   channel c, sample k:  r = sqrt(w_c / N_c) (m_c(t_k - offset) - d_c(t_k)) / s_c
//   target i:             r = sqrt(w_i) (v_i - V_i) / s_i
//
// so the cost 1/2 sum r^2 is half the weighted sum of each channel's mean squared error relative
// to its scale and of each target's squared relative error: a channel of 2000 samples weighs as
// much as one target. The Jacobian is exact where the model differentiates (the occupant's Jet
// run), by differences elsewhere, and passes through the same filter, interpolation and unit
// factors as the values.
//
// Construction validates everything once, with errors that name what is wrong: an unknown
// parameter (did-you-mean), a bound outside the parameter's valid range, a channel that maps to no
// model history, units that do not convert, a test record too short for the comparison window.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/channel.hpp"
#include "calibrate/experiment.hpp"
#include "calibrate/model_derivatives.hpp"
#include "core/model.hpp"

namespace crushpad::calibrate {

/// A model parameter to fit, in SI.
struct FitParameter {
    std::string key;                       ///< model parameter key ("lumbar.axial_stiffness")
    std::optional<double> start;           ///< nullopt: the (first) model's base value
    std::optional<double> lower, upper;    ///< nullopt: the parameter's declared valid range
    std::optional<bool> log_scale;         ///< fit ln(value); nullopt: the declaration's hint
    /// The experiments (by name) whose models have it and whose runs it sets: a restraint's own
    /// parameter (the 5-point harness's shoulder straps) in a joint fit with another restraint.
    /// Empty: every experiment. A fit needs it in at least one fitted experiment.
    std::vector<std::string> experiments;
};

/// Whether the parameter belongs to the experiment (FitParameter::experiments names it, or is empty).
bool applies_to(const FitParameter& parameter, const Experiment& experiment);

struct ProblemOptions {
    Derivatives derivatives = Derivatives::Auto;  ///< exact where the model offers them
    double relative_step = 1e-6;                  ///< difference step, relative to the value
};

/// A parameter of the fit as resolved: its bounds, scaling and how it is differentiated.
struct ResolvedParameter : ParameterDescription {
    double lower = 0.0, upper = 0.0;  ///< SI, +-inf when unbounded
    double scale = 1.0;      ///< linear: fitted as value / scale (start's magnitude)
    std::size_t experiment = 0;  ///< for a time offset: its experiment
};

/// A channel ready for comparison: the test on the grid and how the model history is treated.
struct PreparedChannel : ChannelDescription {
    double t_begin = 0.0, t_end = 0.0;
    std::vector<double> times;        ///< comparison grid, s (test time)
    std::vector<double> test;         ///< test samples on the grid, converted and filtered
    std::size_t first_row = 0;        ///< its first residual within the experiment
};

struct PreparedTarget : TargetDescription {
    double value = 0.0;               ///< in unit
    double factor = 1.0;              ///< model unit -> unit
    PeakSense sense = PeakSense::Max;
    double hic_window = 0.0, cfc = 0.0;
    double scale = 1.0, weight = 1.0;
    std::size_t row = 0;
};

struct PreparedExperiment {
    std::string name;
    std::shared_ptr<const core::Model> model;
    core::ParameterPoint fixed;
    std::vector<PreparedChannel> channels;
    std::vector<PreparedTarget> targets;
    std::optional<double> t_begin, t_end;    ///< the window asked for (model time for targets)
    double offset = 0.0;                      ///< the time offset when not fitted, s
    std::optional<std::size_t> offset_parameter;  ///< index among the problem's parameters
    std::size_t row_count = 0;
    std::size_t first_row = 0;                ///< within the whole problem
};

/// One experiment at one parameter point.
struct ExperimentEvaluation {
    std::vector<double> residuals;
    /// d residual / d parameter (SI), [row][parameter] over every problem parameter (empty
    /// without a Jacobian).
    std::vector<std::vector<double>> jacobian;
    std::vector<std::vector<double>> channel_model;  ///< per channel: the model on the grid
    std::vector<double> target_model;                ///< per target, in the target's unit
    core::Quality quality;                           ///< the model run's
    std::vector<std::string> warnings;               ///< the model run's
};

/// Every experiment stacked.
struct Evaluation {
    std::vector<double> residuals;
    std::vector<std::vector<double>> jacobian;  ///< [row][parameter]
};

class CalibrationProblem {
public:
    /// Validates and prepares; runs each experiment's model once at the start point. `fit_offsets`
    /// false holds every time offset at its value (a prediction never fits one).
    CalibrationProblem(std::vector<Experiment> experiments, std::vector<FitParameter> parameters,
                       ProblemOptions options = {}, bool fit_offsets = true);

    const std::vector<ResolvedParameter>& parameters() const { return parameters_; }
    std::size_t model_parameter_count() const { return model_keys_.size(); }
    /// The start point (SI), in the order of parameters().
    std::vector<double> start() const;
    const std::vector<PreparedExperiment>& experiments() const { return experiments_; }
    std::size_t residual_count() const { return rows_; }
    const ProblemOptions& options() const { return options_; }
    /// The model parameters that apply to experiment e (indices into parameters()).
    const std::vector<std::size_t>& model_parameters_of(std::size_t e) const { return applies_[e]; }
    /// The parameters experiment e depends on (indices into parameters()).
    const std::vector<std::size_t>& parameters_of(std::size_t e) const { return depends_[e]; }

    /// One experiment at x (SI, every problem parameter). Throws Error (naming the experiment)
    /// when the model fails.
    ExperimentEvaluation evaluate(std::size_t experiment, const std::vector<double>& x, bool jacobian) const;
    /// All experiments, stacked in order.
    Evaluation evaluate(const std::vector<double>& x, bool jacobian) const;
    /// The model point of experiment e at x.
    core::ParameterPoint point(std::size_t experiment, const std::vector<double>& x) const;

private:
    std::vector<PreparedExperiment> experiments_;
    std::vector<ResolvedParameter> parameters_;
    std::vector<std::string> model_keys_;
    std::vector<double> typical_;
    std::vector<std::vector<std::size_t>> applies_;  ///< per experiment: its model parameters
    std::vector<std::vector<std::size_t>> depends_;
    ProblemOptions options_;
    std::size_t rows_ = 0;
};

}  // namespace crushpad::calibrate
