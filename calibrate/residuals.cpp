#include "calibrate/residuals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "calibrate/input_error.hpp"
#include "calibrate/signal.hpp"
#include "core/error.hpp"
#include "core/hic.hpp"
#include "core/parameters.hpp"
#include "core/units.hpp"

namespace crushpad::calibrate {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double time_tolerance = 1e-9;  // s: window ends that meet a record's end within this are inside it

std::string num(double v) { return core::message_number(v); }

std::string list(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s.empty() ? "none" : s;
}

std::vector<std::string> history_names(const core::ModelOutput& out) {
    std::vector<std::string> names;
    for (const core::TimeSeries& h : out.histories) names.push_back(h.name);
    return names;
}

const core::TimeSeries& find_history(const core::ModelOutput& out, const std::string& name, const std::string& where,
                                     const InputPlace& place) {
    for (const core::TimeSeries& h : out.histories)
        if (h.name == name) return h;
    const std::vector<std::string> names = history_names(out);
    throw InputError(place, where + ": the model gives no history '" + name + "'" + core::did_you_mean(name, names) + "; its histories: " + list(names));
}

// The sample interval of a (nominally uniform) record.
double mean_step(const core::TimeSeries& s) { return (s.t.back() - s.t.front()) / static_cast<double>(s.size() - 1); }

// A declared bound as a closed bound for the solver: an exclusive end moved just inside.
double closed(const core::Bound& b, double toward, double reference) {
    if (b.inclusive) return b.value;
    const double nudge = 1e-9 * std::max({std::abs(b.value), std::abs(reference), 1e-30});
    return toward > b.value ? b.value + nudge : b.value - nudge;
}


// A parameter resolved against the experiments it applies to. One that applies to none of them
// (a prediction of tests without it) keeps only its name: nothing of it is used.
ResolvedParameter resolve(const FitParameter& p, const std::vector<Experiment>& experiments, bool fitting) {
    ResolvedParameter r;
    r.name = p.key;
    if (p.key.empty()) throw Error("a fitted parameter has no key");
    core::ParameterInfo info;
    const Experiment* first = nullptr;
    for (std::size_t e = 0; e < experiments.size(); ++e) {
        if (!applies_to(p, experiments[e])) continue;
        const core::ParameterInfo i = experiments[e].model->parameter(p.key);  // ParameterError with did-you-mean
        if (!first) {
            info = i;
            first = &experiments[e];
        }
        for (const auto& [k, v] : experiments[e].fixed.numbers)
            if (k == p.key)
                throw core::ParameterError(p.key, "is both fitted and fixed (in experiment '" + experiments[e].name + "')");
    }
    if (!first) {
        if (fitting) throw ParameterFieldError(p.key, "experiments", "applies to none of the fitted experiments, so no data can fit it");
        r.lower = -inf;
        r.upper = inf;
        r.start = p.start.value_or(0.0);
        return r;
    }
    if (!info.numeric()) throw core::ParameterError(p.key, "is not a number and cannot be fitted");
    if (info.type == core::ValueType::Integer) throw core::ParameterError(p.key, "is a whole number and cannot be fitted");
    r.unit = info.type == core::ValueType::Quantity ? std::string(core::si_unit(info.dimension)) : std::string();
    r.start = p.start ? *p.start : first->model->base_value(p.key);
    if (const std::string problem = info.value_problem(r.start); !problem.empty())
        throw ParameterFieldError(p.key, "start", "start value: " + problem);
    r.log_scale = p.log_scale ? *p.log_scale : info.log_scale;

    auto check_bound = [&](const std::optional<double>& given, const char* which) {
        if (!given) return;
        if (!std::isfinite(*given)) throw ParameterFieldError(p.key, which, std::string(which) + " bound is not a finite number");
        if (const std::string problem = info.value_problem(*given); !problem.empty())
            throw ParameterFieldError(p.key, which, std::string(which) + " bound " + num(*given) + " " + r.unit +
                                                  " is outside the parameter's valid range: " + problem);
    };
    check_bound(p.lower, "lower");
    check_bound(p.upper, "upper");
    r.lower = p.lower ? *p.lower : info.lower ? closed(*info.lower, r.start, r.start) : -inf;
    r.upper = p.upper ? *p.upper : info.upper ? closed(*info.upper, r.start, r.start) : inf;
    if (!(r.lower < r.upper))
        throw ParameterFieldError(p.key, p.lower ? "lower" : "upper", "lower bound " + num(r.lower) + " is not below upper bound " + num(r.upper));
    if (r.start < r.lower || r.start > r.upper)
        throw ParameterFieldError(p.key, p.start ? "start" : p.lower ? "lower" : "upper", "start value " + num(r.start) + " lies outside its bounds [" + num(r.lower) + ", " +
                                              num(r.upper) + "]");
    if (r.log_scale && !(r.start > 0.0))
        throw ParameterFieldError(p.key, p.log_scale ? "log_scale" : "start", "is fitted on a log scale, so its start value must be > 0 (it is " + num(r.start) + ")");
    r.scale = r.start != 0.0                                   ? std::abs(r.start)
              : std::isfinite(r.lower) && std::isfinite(r.upper) ? 0.5 * (r.upper - r.lower)
                                                                 : 1.0;
    return r;
}

// Peak sample of y within [lo, hi] of t.
std::size_t peak_index(const std::vector<double>& t, const std::vector<double>& y, PeakSense sense, double lo, double hi) {
    std::size_t at = t.size();
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] < lo - time_tolerance || t[i] > hi + time_tolerance) continue;
        if (at == t.size()) {
            at = i;
            continue;
        }
        const bool better = sense == PeakSense::Max ? y[i] > y[at] : sense == PeakSense::Min ? y[i] < y[at] : std::abs(y[i]) > std::abs(y[at]);
        if (better) at = i;
    }
    if (at == t.size()) throw Error("no model sample lies in the window [" + num(lo) + ", " + num(hi) + "] s");
    return at;
}

// What `prepare` returns; an InputError it raises gets the experiment's and the item's positions.
template <class Prepare>
auto located(std::size_t experiment, std::size_t index, const Prepare& prepare) {
    try {
        return prepare();
    } catch (InputError& err) {
        err.place().experiment = experiment;
        err.place().index = index;
        throw;
    }
}

// A channel ready for comparison: test samples found, converted, filtered and put on the grid;
// `out` is the model's start run, [omin, omax] the time offsets the fit may try.
PreparedChannel prepare_channel(const ChannelSpec& spec, const Experiment& src, const core::ModelOutput& out, double omin,
                                double omax, const std::string& where) {
    PreparedChannel c;
    const auto here = [](const char* field) { return InputPlace{InputPlace::Part::Channel, 0, 0, field}; };
    c.name = spec.name.empty() ? spec.history : spec.name;
    const std::string at = where + ", channel '" + c.name + "'";
    const auto test = std::find_if(src.test_data.begin(), src.test_data.end(),
                                   [&](const TestChannel& t) { return t.selector == spec.test_channel; });
    if (test == src.test_data.end())
        throw InputError(here("test_channel"), at + ": no test data for test channel '" + spec.test_channel + "' (load_test_data reads it from the test file)");
    const core::TimeSeries& h = find_history(out, spec.history, at, here("history"));
    c.history = h.name;
    c.unit = h.unit;
    c.test_channel = spec.test_channel;
    c.source = test->source.empty() ? "test data" : test->source;
    const core::TimeSeries& s = test->series;
    if (s.size() < 2) throw InputError(here("test_channel"), at + ": the test channel '" + spec.test_channel + "' in " + c.source + " has fewer than 2 samples");

    // Units: the file's, or the one given; the two must agree when both are there.
    std::string unit = s.unit;
    if (unit.empty()) {
        if (spec.test_unit.empty())
            throw InputError(here("test_unit"), at + ": the test channel '" + spec.test_channel + "' in " + c.source +
                        " gives no unit; give the channel's unit");
        unit = spec.test_unit;
    } else if (!spec.test_unit.empty()) {
        double agree = 0.0;
        try {
            agree = unit_factor(spec.test_unit, unit);
        } catch (const Error&) {
        }
        if (std::abs(agree - 1.0) > 1e-12)
            throw InputError(here("test_unit"), at + ": the unit given, '" + spec.test_unit + "', contradicts the file's unit '" + unit +
                        "' for test channel '" + spec.test_channel + "' in " + c.source);
    }
    c.test_unit = unit;
    double factor = 1.0;
    try {
        factor = unit_factor(unit, h.unit);
    } catch (const Error& err) {
        throw InputError(here("test_unit"), at + ": test channel '" + spec.test_channel + "' in '" + unit + "' cannot be compared with model history '" +
                    h.name + "' in '" + h.unit + "': " + err.what());
    }

    // Filter class, applied to both.
    c.cfc = spec.cfc ? *spec.cfc : j211_cfc(h.name);
    if (!(c.cfc >= 0.0) || !std::isfinite(c.cfc)) throw InputError(here("cfc"), at + ": the CFC class must be >= 0 (0: no filter)");
    c.filter_test = c.cfc > 0.0 && (spec.filter_test ? *spec.filter_test : !(test->prefiltered_cfc && *test->prefiltered_cfc == c.cfc));
    c.filter_model = c.cfc > 0.0 && spec.filter_model;

    std::vector<double> y = s.y;
    for (double& v : y) v *= factor;
    if (c.filter_test) {
        if (!s.is_uniform())
            throw InputError(here("test_channel"), at + ": the test channel '" + spec.test_channel + "' is not uniformly sampled, so it cannot be CFC filtered");
        filter_in_place(y, s.dt(), c.cfc, (at + ", test channel '" + spec.test_channel + "' in " + c.source).c_str());
    }
    if (c.filter_model && !h.is_uniform())
        throw InputError(here("history"), at + ": the model history '" + h.name + "' is not uniformly sampled, so it cannot be CFC filtered");

    // The window: where test and (shifted) model overlap unless given.
    const double d0 = s.t.front(), d1 = s.t.back(), h0 = h.t.front(), h1 = h.t.back();
    c.t_begin = spec.t_begin ? *spec.t_begin : src.t_begin ? *src.t_begin : std::max(d0, h0 + omax);
    c.t_end = spec.t_end ? *spec.t_end : src.t_end ? *src.t_end : std::min(d1, h1 + omin);
    if (c.t_begin < d0 - time_tolerance || c.t_end > d1 + time_tolerance)
        throw InputError(here("t_end"), c.source + ": test channel '" + spec.test_channel + "' covers " + num(d0) + " to " + num(d1) +
                    " s, but " + at + " is compared over " + num(c.t_begin) + " to " + num(c.t_end) +
                    " s: the file looks truncated (or shorten the window)");
    if (c.t_begin - omax < h0 - time_tolerance || c.t_end - omin > h1 + time_tolerance)
        throw InputError(here("t_end"), at + ": the model history '" + h.name + "' covers " + num(h0) + " to " + num(h1) + " s, but the window " +
                    num(c.t_begin) + " to " + num(c.t_end) + " s with time offsets in [" + num(omin) + ", " + num(omax) +
                    "] s needs " + num(c.t_begin - omax) + " to " + num(c.t_end - omin) +
                    " s of it: lengthen the simulation or shorten the window");
    const double dt = src.dt ? *src.dt : mean_step(h);
    if (!(dt > 0.0)) throw InputError(here("dt"), at + ": the comparison step must be > 0");
    if (!(c.t_end > c.t_begin)) throw InputError(here("t_end"), at + ": the comparison window is empty (" + num(c.t_begin) + " to " + num(c.t_end) + " s)");
    const auto n = static_cast<std::size_t>(std::floor((c.t_end - c.t_begin) / dt + 1e-9)) + 1;
    if (n < 10) throw InputError(here("t_end"), at + ": the window holds " + std::to_string(n) + " comparison samples; at least 10 are needed");
    c.times.resize(n);
    for (std::size_t k = 0; k < n; ++k) c.times[k] = c.t_begin + static_cast<double>(k) * dt;
    c.test = Interpolation(s.t, c.times).apply(y);
    for (std::size_t k = 0; k < n; ++k)
        if (!std::isfinite(c.test[k])) {
            // Name the file's sample: the first missing one next to this grid time.
            std::size_t bad = 0;
            while (bad + 1 < s.size() && s.t[bad + 1] <= c.times[k]) ++bad;
            if (std::isfinite(y[bad]) && bad + 1 < s.size()) ++bad;
            throw InputError(here("test_channel"), at + ": test channel '" + spec.test_channel + "' in " + c.source + " has a missing sample (NOVALUE or nan): sample " +
                        std::to_string(bad + 1) + ", at " + num(s.t[bad]) + " s, within the window");
        }
    double peak = 0.0;
    for (double v : c.test) peak = std::max(peak, std::abs(v));
    c.scale = spec.scale ? *spec.scale : peak;
    if (!(c.scale > 0.0) || !std::isfinite(c.scale))
        throw InputError(here("scale"), at + ": the residual scale must be > 0 (the test is zero over the window: give the channel a scale)");
    if (!(spec.weight > 0.0) || !std::isfinite(spec.weight)) throw InputError(here("weight"), at + ": the weight must be > 0");
    c.weight = spec.weight;
    return c;
}

// A scalar target ready for comparison: its response or history found, its units converted.
PreparedTarget prepare_target(const ScalarTarget& t, const core::ModelOutput& out, const std::vector<core::ResponseInfo>& responses,
                              const std::string& where) {
    PreparedTarget g;
    const auto here = [](const char* field) { return InputPlace{InputPlace::Part::Target, 0, 0, field}; };
    g.name = t.name.empty() ? t.response : t.name;
    g.kind = t.kind;
    g.response = t.response;
    g.sense = t.sense;
    g.hic_window = t.hic_window;
    g.cfc = t.cfc;
    const std::string at = where + ", target '" + g.name + "'";
    std::string model_unit;
    if (t.kind == TargetKind::Response) {
        const auto it = std::find_if(responses.begin(), responses.end(), [&](const core::ResponseInfo& r) { return r.name == t.response; });
        if (it == responses.end()) {
            std::vector<std::string> names;
            for (const core::ResponseInfo& r : responses) names.push_back(r.name);
            throw InputError(here("response"), at + ": the model has no response '" + t.response + "'" + core::did_you_mean(t.response, names) +
                        "; its responses: " + list(names));
        }
        if (!out.scalars.count(t.response)) throw InputError(here("response"), at + ": the model run gave no value of response '" + t.response + "'");
        model_unit = it->unit;
    } else {
        const core::TimeSeries& h = find_history(out, t.response, at, here("response"));
        if (t.kind == TargetKind::Hic) {
            try {
                unit_factor(h.unit, "g");
            } catch (const Error&) {
                throw InputError(here("response"), at + ": HIC needs an acceleration history; '" + h.name + "' is in '" + h.unit + "'");
            }
            if (!(t.hic_window > 0.0)) throw InputError(here("hic_window"), at + ": the HIC window must be > 0 s");
        } else {
            model_unit = h.unit;
        }
        if (!(t.cfc >= 0.0)) throw InputError(here("cfc"), at + ": the CFC class must be >= 0 (0: no filter)");
        if (t.cfc > 0.0 && !h.is_uniform()) throw InputError(here("cfc"), at + ": the history '" + h.name + "' is not uniform, so it cannot be filtered");
    }
    g.unit = t.unit.empty() ? model_unit : t.unit;
    try {
        g.factor = unit_factor(model_unit, g.unit);
    } catch (const Error& err) {
        throw InputError(here("unit"), at + ": the target's unit '" + g.unit + "' does not convert from the model's '" + model_unit + "': " + err.what());
    }
    if (!std::isfinite(t.value)) throw InputError(here("value"), at + ": the target value is not a number");
    g.value = t.value;
    g.scale = t.scale ? *t.scale : std::abs(t.value);
    if (!(g.scale > 0.0) || !std::isfinite(g.scale)) throw InputError(here("scale"), at + ": the residual scale must be > 0 (a target of 0 needs a scale)");
    if (!(t.weight > 0.0) || !std::isfinite(t.weight)) throw InputError(here("weight"), at + ": the weight must be > 0");
    g.weight = t.weight;
    return g;
}

}  // namespace

bool applies_to(const FitParameter& p, const Experiment& e) {
    return p.experiments.empty() || std::find(p.experiments.begin(), p.experiments.end(), e.name) != p.experiments.end();
}

CalibrationProblem::CalibrationProblem(std::vector<Experiment> experiments, std::vector<FitParameter> parameters,
                                       ProblemOptions options, bool fit_offsets)
    : options_(options) {
    if (experiments.empty()) throw Error("a calibration needs at least one experiment");
    if (!(options_.relative_step > 0.0 && options_.relative_step < 0.1))
        throw Error("the difference step must be in (0, 0.1) (it is " + num(options_.relative_step) + ")");
    std::set<std::string> names;
    for (std::size_t i = 0; i < experiments.size(); ++i) {
        const Experiment& e = experiments[i];
        const auto here = [&](const char* field) { return InputPlace{InputPlace::Part::Experiment, i, 0, field}; };
        if (e.name.empty()) throw InputError(here("name"), "an experiment has no name");
        if (!names.insert(e.name).second) throw InputError(here("name"), "two experiments are named '" + e.name + "'");
        if (!e.model) throw InputError(here("model"), "experiment '" + e.name + "' has no model");
        if (e.channels.empty() && e.targets.empty())
            throw InputError(here("channels"), "experiment '" + e.name + "' compares nothing: give it channels or targets");
    }

    // The model parameters, shared by every experiment.
    std::set<std::string> keys;
    for (const FitParameter& p : parameters) {
        if (!keys.insert(p.key).second) throw core::ParameterError(p.key, "is listed twice among the fitted parameters");
        parameters_.push_back(resolve(p, experiments, fit_offsets));
        model_keys_.push_back(p.key);
        typical_.push_back(parameters_.back().scale);
    }
    const std::size_t model_count = parameters_.size();

    // Time offsets, one parameter per experiment that fits one.
    for (std::size_t e = 0; e < experiments.size(); ++e) {
        const TimeOffset& o = experiments[e].offset;
        if (!std::isfinite(o.value)) throw InputError({InputPlace::Part::Experiment, e, 0, "offset"}, "experiment '" + experiments[e].name + "': the time offset is not a number");
        if (!(fit_offsets && o.fit)) continue;
        if (!(o.lower < o.upper) || o.value < o.lower || o.value > o.upper)
            throw InputError({InputPlace::Part::Experiment, e, 0, "offset"}, "experiment '" + experiments[e].name + "': the time offset " + num(o.value) + " s must lie within bounds [" +
                        num(o.lower) + ", " + num(o.upper) + "] s with lower < upper");
        ResolvedParameter r;
        r.name = experiments[e].name + ".time_offset";
        r.unit = "s";
        r.start = o.value;
        r.lower = o.lower;
        r.upper = o.upper;
        r.scale = 1e-3;
        r.time_offset = true;
        r.experiment = e;
        r.derivative = "exact (minus the slope of the interpolated model history)";
        parameters_.push_back(r);
    }

    const std::vector<double> x0 = start();
    std::size_t row = 0;
    for (std::size_t e = 0; e < experiments.size(); ++e) {
        const Experiment& src = experiments[e];
        PreparedExperiment p;
        p.name = src.name;
        p.model = src.model;
        p.fixed = src.fixed;
        p.t_begin = src.t_begin;
        p.t_end = src.t_end;
        p.offset = src.offset.value;
        for (std::size_t j = model_count; j < parameters_.size(); ++j)
            if (parameters_[j].experiment == e) p.offset_parameter = j;
        std::vector<std::size_t> applies;
        for (std::size_t j = 0; j < model_count; ++j)
            if (applies_to(parameters[j], src)) applies.push_back(j);
        std::vector<std::size_t> depends = applies;
        if (p.offset_parameter) depends.push_back(*p.offset_parameter);
        applies_.push_back(applies);
        depends_.push_back(depends);
        experiments_.push_back(p);

        // The start run: what histories and responses the model gives, and their units.
        const core::ParameterPoint point0 = point(e, x0);
        const std::string where = "experiment '" + src.name + "'";
        src.model->check(point0);
        core::ModelOutput out;
        try {
            out = src.model->evaluate(point0);
        } catch (const core::ParameterError&) {
            throw;
        } catch (const Error& err) {
            throw InputError({InputPlace::Part::Experiment, e, 0, "model"}, where + ": the model failed at the start point: " + err.what());
        }

        const double omin = p.offset_parameter ? parameters_[*p.offset_parameter].lower : p.offset;
        const double omax = p.offset_parameter ? parameters_[*p.offset_parameter].upper : p.offset;
        PreparedExperiment& pe = experiments_.back();
        std::size_t local = 0;
        for (std::size_t i = 0; i < src.channels.size(); ++i) {
            PreparedChannel c = located(e, i, [&] { return prepare_channel(src.channels[i], src, out, omin, omax, where); });
            c.first_row = local;
            local += c.times.size();
            pe.channels.push_back(std::move(c));
        }

        const std::vector<core::ResponseInfo> responses = src.model->responses();
        for (std::size_t i = 0; i < src.targets.size(); ++i) {
            PreparedTarget g = located(e, i, [&] { return prepare_target(src.targets[i], out, responses, where); });
            g.row = local++;
            pe.targets.push_back(g);
        }
        pe.row_count = local;
        pe.first_row = row;
        row += local;

        // Derivative methods for the summary, from the first experiment each parameter applies to.
        for (std::size_t j : applies_.back())
            if (parameters_[j].derivative.empty()) {
                const auto d = src.model->differentiable_parameters();
                const bool exact = options_.derivatives == Derivatives::Auto && std::find(d.begin(), d.end(), model_keys_[j]) != d.end();
                parameters_[j].derivative = exact ? "exact (" + src.model->kind() + " model's own derivatives)" : "central differences";
            }
    }
    rows_ = row;
}

std::vector<double> CalibrationProblem::start() const {
    std::vector<double> x;
    for (const ResolvedParameter& p : parameters_) x.push_back(p.start);
    return x;
}

core::ParameterPoint CalibrationProblem::point(std::size_t e, const std::vector<double>& x) const {
    core::ParameterPoint p = experiments_[e].fixed;
    for (std::size_t j : applies_[e]) p.numbers.emplace_back(model_keys_[j], x[j]);
    return p;
}

ExperimentEvaluation CalibrationProblem::evaluate(std::size_t e, const std::vector<double>& x, bool jacobian) const {
    const PreparedExperiment& p = experiments_[e];
    const std::string where = "experiment '" + p.name + "'";
    const std::size_t np = parameters_.size();
    // The model parameters of this experiment: derivative q of the run is column js[q].
    const std::vector<std::size_t>& js = applies_[e];
    const std::size_t nm = js.size();
    std::vector<std::string> wrt;
    std::vector<double> typical;
    for (std::size_t j : js) {
        wrt.push_back(model_keys_[j]);
        typical.push_back(typical_[j]);
    }
    if (x.size() != np) throw Error("internal: " + std::to_string(x.size()) + " parameter values for " + std::to_string(np) + " parameters");
    core::ModelOutput out;
    std::vector<DerivativeMethod> methods;
    try {
        const core::ParameterPoint pt = point(e, x);
        out = jacobian ? run_with_derivatives(*p.model, pt, wrt, typical, options_.derivatives, options_.relative_step, methods)
                       : p.model->evaluate(pt);
    } catch (const Error& err) {
        throw Error(where + ": " + err.what());
    }
    const double offset = p.offset_parameter ? x[*p.offset_parameter] : p.offset;

    ExperimentEvaluation ev;
    ev.residuals.assign(p.row_count, 0.0);
    if (jacobian) ev.jacobian.assign(p.row_count, std::vector<double>(np, 0.0));
    ev.quality = out.quality;
    ev.warnings = out.warnings;

    for (const PreparedChannel& c : p.channels) {
        const std::string at = where + ", channel '" + c.name + "'";
        const core::TimeSeries& h = find_history(out, c.history, at, {InputPlace::Part::Channel, 0, 0, "history"});
        const double dt = mean_step(h);
        std::vector<double> y = h.y;
        if (c.filter_model) filter_in_place(y, dt, c.cfc, at.c_str());
        std::vector<double> query(c.times.size());
        for (std::size_t k = 0; k < query.size(); ++k) query[k] = c.times[k] - offset;
        const Interpolation grid(h.t, query);
        std::vector<double> m = grid.apply(y);
        const double a = std::sqrt(c.weight / static_cast<double>(c.times.size())) / c.scale;
        for (std::size_t k = 0; k < m.size(); ++k) ev.residuals[c.first_row + k] = a * (m[k] - c.test[k]);
        if (jacobian) {
            const auto& dh = out.history_derivatives.at(c.history);
            for (std::size_t q = 0; q < nm; ++q) {
                std::vector<double> dy = dh[q];
                if (c.filter_model) filter_in_place(dy, dt, c.cfc, at.c_str());
                const std::vector<double> dm = grid.apply(dy);
                for (std::size_t k = 0; k < dm.size(); ++k) ev.jacobian[c.first_row + k][js[q]] = a * dm[k];
            }
            if (p.offset_parameter) {
                const std::vector<double> slope = grid.slope(y);
                for (std::size_t k = 0; k < slope.size(); ++k) ev.jacobian[c.first_row + k][*p.offset_parameter] = -a * slope[k];
            }
        }
        ev.channel_model.push_back(std::move(m));
    }

    for (const PreparedTarget& g : p.targets) {
        const std::string at = where + ", target '" + g.name + "'";
        double v = 0.0;
        std::vector<double> dv(nm, 0.0);
        if (g.kind == TargetKind::Response) {
            v = out.scalars.at(g.response);
            if (jacobian) {
                const auto it = out.scalar_derivatives.find(g.response);
                if (it == out.scalar_derivatives.end())
                    throw Error(at + ": the model gives no derivative of response '" + g.response +
                                "'; fit with finite differences (derivatives = FiniteDifferences)");
                dv = it->second;
            }
        } else {
            const core::TimeSeries& h = find_history(out, g.response, at, {InputPlace::Part::Target, 0, 0, "response"});
            const double dt = mean_step(h);
            const double to_g = g.kind == TargetKind::Hic ? unit_factor(h.unit, "g") : 1.0;
            auto prepare = [&](std::vector<double> s) {
                for (double& u : s) u *= to_g;
                filter_in_place(s, dt, g.cfc, at.c_str());
                return s;
            };
            const std::vector<double> y = prepare(h.y);
            const double lo = p.t_begin ? *p.t_begin : h.t.front(), hi = p.t_end ? *p.t_end : h.t.back();
            if (g.kind == TargetKind::Peak) {
                std::size_t i = 0;
                try {
                    i = peak_index(h.t, y, g.sense, lo, hi);
                } catch (const Error& err) {
                    throw Error(at + ": " + err.what());
                }
                const double sign = g.sense == PeakSense::Abs && y[i] < 0.0 ? -1.0 : 1.0;
                v = sign * y[i];
                if (jacobian)
                    for (std::size_t j = 0; j < nm; ++j) dv[j] = sign * prepare(out.history_derivatives.at(g.response)[j])[i];
            } else {
                std::size_t i0 = 0, i1 = h.size();
                while (i0 < h.size() && h.t[i0] < lo - time_tolerance) ++i0;
                while (i1 > i0 && h.t[i1 - 1] > hi + time_tolerance) --i1;
                if (i1 - i0 < 2) throw Error(at + ": fewer than 2 model samples in the HIC window");
                auto crop = [&](const std::vector<double>& s) { return std::vector<double>(s.begin() + static_cast<std::ptrdiff_t>(i0), s.begin() + static_cast<std::ptrdiff_t>(i1)); };
                const core::TimeSeries a(h.name, "g", crop(h.t), crop(y));
                const core::HicResult r = core::hic(a, g.hic_window);
                v = r.hic;
                if (jacobian)
                    for (std::size_t j = 0; j < nm; ++j) dv[j] = core::hic_derivative(a, crop(prepare(out.history_derivatives.at(g.response)[j])), r);
            }
        }
        const double value = g.factor * v;
        const double a = std::sqrt(g.weight) / g.scale;
        ev.residuals[g.row] = a * (value - g.value);
        if (jacobian)
            for (std::size_t q = 0; q < nm; ++q) ev.jacobian[g.row][js[q]] = a * g.factor * dv[q];
        ev.target_model.push_back(value);
    }
    return ev;
}

Evaluation CalibrationProblem::evaluate(const std::vector<double>& x, bool jacobian) const {
    Evaluation all;
    for (std::size_t e = 0; e < experiments_.size(); ++e) {
        ExperimentEvaluation ev = evaluate(e, x, jacobian);
        all.residuals.insert(all.residuals.end(), ev.residuals.begin(), ev.residuals.end());
        if (jacobian)
            for (auto& row : ev.jacobian) all.jacobian.push_back(std::move(row));
    }
    return all;
}

}  // namespace crushpad::calibrate
