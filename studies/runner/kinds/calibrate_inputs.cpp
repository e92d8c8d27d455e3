// Study kind `calibrate`: its schema and its inputs, each checked where the study gives it. The
// calibrate library validates a comparison against a model run (histories, units, windows); the
// load-time check runs that validation for each experiment once and points its message at the
// study line that caused it.
#include <algorithm>
#include <cmath>
#include <set>

#include "calibrate/input_error.hpp"
#include "calibrate/residuals.hpp"
#include "calibrate/synthetic_test.hpp"
#include "studies/runner/kinds/kind_calibrate.hpp"
#include "studies/runner/results/summary.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies {
namespace {

using core::Dimension;

Schema parameter_schema() {
    Schema p;
    p.string("key", "the model key fitted, as in the model study (a sled study's named parameter such as "
                    "lumbar.axial_stiffness, neck.flexion_stiffness, lap_belt.stiffness_scale; list in occupant/README.md)");
    p.string("start", "start value with a unit of the key's dimension (\"2e6 N/m\"), a plain number for a "
                      "dimensionless key; absent: the first experiment's model value")
        .make_optional();
    p.string("min", "lower bound, likewise; absent: the key's declared valid range").make_optional();
    p.string("max", "upper bound, likewise; absent: the key's declared valid range").make_optional();
    p.string("scale", "auto (the key's declared hint), linear, or log (fit ln(value): stiffnesses spanning decades)")
        .default_text("auto")
        .one_of({"auto", "linear", "log"});
    p.strings("experiments", "the experiments whose models have this parameter and whose runs it sets (a restraint's own "
                             "parameter in a joint fit of two restraints); absent: every experiment")
        .make_optional()
        .items(1, 16);
    p.string("truth", "the value the test data were made with, when known (synthetic data): the report says whether "
                      "the interval holds it")
        .make_optional();
    return p;
}

Schema channel_schema() {
    Schema c;
    c.string("name", "label in the report and chart file names; empty: the history's name").default_text("");
    c.string("test_channel", "the test's channel: CSV column name, ISO-MME 16-character code or channel number");
    c.string("history", "the model history it is compared with (sled: head_ar_g, head_ax_g, chest_ar_g, pelvis_ar_g, "
                        "lumbar_compression_lbf, lumbar_shear_lbf, lap_belt_lbf, shoulder_belt_lbf, head_x_in, "
                        "head_neck_angle_deg, ...)");
    c.string("test_unit", "the test channel's unit when the file gives none; contradicting the file is an error").default_text("");
    c.number("cfc", "SAE J211 class applied to test and model alike (1000, 600, 180, 60; 0: none); absent: the J211 "
                    "default of the history (calibrate/README.md)")
        .make_optional()
        .at_least(0.0)
        .at_most(10000.0);
    c.string("filter_test", "filter the test samples: auto (yes, unless the ISO-MME code says they are filtered at this "
                            "class already), yes, no")
        .default_text("auto")
        .one_of({"auto", "yes", "no"});
    c.string("filter_model", "filter the model history: auto (a sled model reports its channels at the J211 classes "
                             "already, so only when the class differs from that; other models yes), yes, no")
        .default_text("auto")
        .one_of({"auto", "yes", "no"});
    c.number("scale", "residual scale in the history's unit; absent: the test's largest |value| in the window")
        .make_optional()
        .above(0.0);
    c.number("weight", "multiplies the channel's share of the cost").default_value(1.0).above(0.0).at_most(1e6);
    c.quantity("window.begin", Dimension::Time, "comparison window start (test time); absent: the experiment's")
        .make_optional()
        .at_least(-10.0)
        .at_most(10.0);
    c.quantity("window.end", Dimension::Time, "comparison window end (test time); absent: the experiment's")
        .make_optional()
        .at_least(-10.0)
        .at_most(10.0);
    return c;
}

Schema target_schema() {
    Schema t;
    t.string("name", "label in the report; empty: the response's name").default_text("");
    t.string("kind", "response (a scalar response of the model: hic, lumbar_lb, head_excursion_in...), peak (of a "
                     "model history in the window), or hic (of an acceleration history, with hic_window)")
        .default_text("response")
        .one_of({"response", "peak", "hic"});
    t.string("response", "the response (kind response) or history (peak, hic) compared");
    t.number("value", "the target, in unit");
    t.string("unit", "unit of value (\"lbf\", \"g\", \"in\"); empty: the model's unit of it").default_text("");
    t.string("sense", "peak only: max, min or abs (largest magnitude)").default_text("max").one_of({"max", "min", "abs"});
    t.quantity("hic_window", Dimension::Time, "hic only: the window cap (36 ms, 15 ms); absent: unlimited")
        .make_optional()
        .above(0.0)
        .at_most(1.0);
    t.number("cfc", "peak, hic: CFC class applied to the history first (0: none)").default_value(0.0).at_least(0.0).at_most(10000.0);
    t.number("scale", "residual scale in unit; absent: |value|").make_optional().above(0.0);
    t.number("weight", "multiplies the target's share of the cost").default_value(1.0).above(0.0).at_most(1e6);
    Schema code;
    code.string("code", "who computed it (\"SOM-LA/TA\", \"MADYMO\")");
    code.number("value", "its value, in the target's unit");
    t.tables("codes", std::move(code), "other codes' values of this target, shown beside the calibrated model's in the report")
        .make_optional()
        .items(1, 8);
    return t;
}

Schema experiment_schema() {
    Schema e;
    e.string("name", "experiment name (file-safe): tables, legends, chart files").file_safe_name();
    e.string("model", "the model of this test: a study file of a model kind (a sled study of one run), relative to this "
                      "one; its pulse, restraint and cushion are the test's");
    e.string("test_file", "the test data: CSV (first column time) or ISO-MME (.mme file or directory), relative to this "
                          "study; empty for scalar targets only")
        .default_text("");
    e.quantity("window.begin", Dimension::Time, "comparison window start (test time); absent: where test and model overlap")
        .make_optional()
        .at_least(-10.0)
        .at_most(10.0);
    e.quantity("window.end", Dimension::Time, "comparison window end (test time); absent: where test and model overlap")
        .make_optional()
        .at_least(-10.0)
        .at_most(10.0);
    e.quantity("window.step", Dimension::Time, "comparison grid step; absent: the model history's sample interval")
        .make_optional()
        .above(0.0)
        .at_most(0.01);
    e.boolean("offset.fit", "fit an unknown time offset (model time + offset = test time) for this test").default_value(false);
    e.quantity("offset.start", Dimension::Time, "the offset's start value, or its value when not fitted").default_text("0 s");
    e.quantity("offset.min", Dimension::Time, "lower bound of a fitted offset").default_text("-5 ms");
    e.quantity("offset.max", Dimension::Time, "upper bound of a fitted offset").default_text("5 ms");
    e.number("synthetic.noise", "make this test from the model itself (a SYNTHETIC test, never a sled test): the "
                                "experiment's model run at the [[parameters]] truth values, each channel given white "
                                "Gaussian noise of this fraction of its peak, written as an ISO-MME test in the results "
                                "(test_data/<name>/) and read back from there; test_channel must then be a 16-character "
                                "ISO 13499 code")
        .make_optional()
        .at_least(0.0)
        .below(1.0);
    e.integer("synthetic.seed", "the synthetic noise's seed (same seed, same data bit for bit)").default_value(1).at_least(0);
    e.quantity("synthetic.offset", Dimension::Time, "the synthetic test's time shift (model time + offset = test time)")
        .default_text("0 s")
        .at_least(-0.1)
        .at_most(0.1);
    e.tables("channels", channel_schema(), "test channels compared sample by sample with model histories, one "
                                           "[[experiments.channels]] each")
        .make_optional()
        .items(1, 32);
    e.tables("targets", target_schema(), "scalar targets known only as numbers (a table's peak, HIC), one "
                                         "[[experiments.targets]] each")
        .make_optional()
        .items(1, 32);
    return e;
}

Schema fit_schema() {
    Schema f;
    f.string("name", "fit name (file-safe): report section, chart and parameter file names").file_safe_name();
    f.strings("fit", "the experiments fitted jointly").items(1, 16);
    f.strings("predict", "the experiments predicted with the calibrated values (never fitted); absent: every experiment "
                         "not fitted")
        .make_optional()
        .items(0, 16);
    f.strings("parameters", "the [[parameters]] keys this fit fits; absent: every one that applies to a fitted "
                            "experiment. The others are not part of this fit: its runs take the model's values")
        .make_optional()
        .items(1, 32);
    f.string("description", "one line for the report").default_text("");
    return f;
}

std::string list(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

std::optional<double> quantity_if(const Values& v, const char* key, Dimension d) {
    return v.has(key) ? std::optional<double>(v.quantity_of(key, d)) : std::nullopt;
}

std::optional<bool> tri_state(const std::string& s) {
    if (s == "yes") return true;
    if (s == "no") return false;
    return std::nullopt;
}

calibrate::ChannelSpec channel_of(const Values& c, const core::Model& model) {
    calibrate::ChannelSpec s;
    s.name = c.string("name");
    s.test_channel = c.string("test_channel");
    s.history = c.string("history");
    s.test_unit = c.string("test_unit");
    if (c.has("cfc")) s.cfc = c.number("cfc");
    s.filter_test = tri_state(c.string("filter_test"));
    const std::optional<bool> model_filter = tri_state(c.string("filter_model"));
    if (model_filter) {
        s.filter_model = *model_filter;
    } else {
        // A sled model reports every channel filtered at its J211 class already.
        const double j211 = calibrate::j211_cfc(s.history);
        s.filter_model = model.kind() != "sled" || (s.cfc && *s.cfc != j211);
    }
    if (c.has("scale")) s.scale = c.number("scale");
    s.weight = c.number("weight");
    if (c.has("window.begin")) s.t_begin = c.number("window.begin");
    if (c.has("window.end")) s.t_end = c.number("window.end");
    return s;
}

calibrate::ScalarTarget target_of(const Values& t) {
    calibrate::ScalarTarget s;
    s.name = t.string("name");
    const std::string& kind = t.string("kind");
    s.kind = kind == "peak" ? calibrate::TargetKind::Peak : kind == "hic" ? calibrate::TargetKind::Hic : calibrate::TargetKind::Response;
    s.response = t.string("response");
    s.value = t.number("value");
    s.unit = t.string("unit");
    const std::string& sense = t.string("sense");
    s.sense = sense == "min" ? calibrate::PeakSense::Min : sense == "abs" ? calibrate::PeakSense::Abs : calibrate::PeakSense::Max;
    if (t.has("hic_window")) s.hic_window = t.number("hic_window");
    s.cfc = t.number("cfc");
    if (t.has("scale")) s.scale = t.number("scale");
    s.weight = t.number("weight");
    if (s.kind != calibrate::TargetKind::Hic && t.given("hic_window"))
        throw t.error("hic_window", "applies to kind = \"hic\" only");
    return s;
}

// The study key that holds the value the calibrate library refused, from the place it names
// (no reading of its message): the channel's or target's own key, else the experiment's. A field
// the study did not write (a window left to default) points at the item as a whole.
Error locate_in_experiment(const CalibrateExperiment& x, const calibrate::InputError& e) {
    using Part = calibrate::InputPlace::Part;
    const calibrate::InputPlace& at = e.place();
    const Values& v = *x.item;
    const auto in_item = [&](const Values& item, const std::string& key, const char* fallback) {
        return item.error(item.has(key) ? key : fallback, e.what());
    };
    if (at.part == Part::Channel && v.has("channels") && at.index < v.tables("channels").size()) {
        const Values& c = v.tables("channels")[at.index];
        if (at.field == "t_end" || at.field == "t_begin") {
            const std::string key = at.field == "t_end" ? "window.end" : "window.begin";
            if (c.has(key)) return c.error(key, e.what());
            if (v.has(key)) return v.error(key, e.what());
            return c.error("test_channel", e.what());
        }
        if (at.field == "dt") return in_item(v, "window.step", "name");
        return in_item(c, at.field, "test_channel");
    }
    if (at.part == Part::Target && v.has("targets") && at.index < v.tables("targets").size())
        return in_item(v.tables("targets")[at.index], at.field, "response");
    if (at.field == "offset") return in_item(v, "offset.start", "name");
    return in_item(v, at.field, "model");
}

// The [[parameters]] item of a refused fitted parameter, at the key of the field it names.
Error locate_parameter(const CalibrateInputs& in, const Values& top, const core::ParameterError& e) {
    const auto* located = dynamic_cast<const calibrate::ParameterFieldError*>(&e);
    const std::string field = located ? located->field() : "";
    const std::string key = field == "start" ? "start" : field == "lower" ? "min" : field == "upper" ? "max" : field == "log_scale" ? "scale" : "key";
    for (const CalibrateParameter& p : in.parameters)
        if (p.fit.key == e.key()) return p.item->error(p.item->has(key) ? key : "key", "'" + e.key() + "' " + e.problem());
    return top.error("parameters", "'" + e.key() + "' " + e.problem());
}

}  // namespace

Schema calibrate_schema() {
    Schema s;
    s.tables("parameters", parameter_schema(), "the model parameters fitted, one [[parameters]] each, shared by every "
                                               "experiment")
        .items(1, 32);
    s.tables("experiments", experiment_schema(), "the tests, one [[experiments]] each: fitted or predicted as [[fits]] say")
        .items(1, 16);
    s.tables("fits", fit_schema(), "the calibrations run, one [[fits]] each (fitted experiments, predicted ones); absent: "
                                   "one fit named \"fit\" of every experiment")
        .make_optional()
        .items(1, 8);
    s.string("fit.loss", "none (least squares), huber or cauchy (robust against outlying samples)")
        .default_text("none")
        .one_of({"none", "huber", "cauchy"});
    s.number("fit.loss_scale", "where a robust loss turns robust: an error in units of the residual's scale (0.1: a "
                               "tenth of the test's peak)")
        .default_value(0.1)
        .above(0.0)
        .at_most(100.0);
    s.integer("fit.max_iterations", "Levenberg-Marquardt iterations").default_value(100).at_least(1).at_most(10000);
    s.integer("fit.threads", "experiments run at once (each model run is serial)").default_value(2).at_least(1).at_most(64);
    s.string("fit.derivatives", "auto (exact where the model differentiates a parameter: the sled model's ceres::Jet "
                                "run; central differences elsewhere, said in the report) or finite_differences")
        .default_text("auto")
        .one_of({"auto", "finite_differences"});
    s.number("fit.relative_step", "central-difference step, relative to the value").default_value(1e-6).above(0.0).below(0.1);
    s.number("covariance.confidence", "confidence of the reported intervals").default_value(0.95).above(0.0).below(1.0);
    s.boolean("covariance.autocorrelation", "correct each channel's sample count for the lag-1 autocorrelation of its "
                                            "residuals (filtered samples are not independent)")
        .default_value(true);
    return s;
}

const CalibrateExperiment& CalibrateInputs::experiment(const std::string& name) const {
    for (const CalibrateExperiment& x : experiments)
        if (x.experiment.name == name) return x;
    throw Error("internal: no experiment '" + name + "'");
}

calibrate::CalibrationSpec CalibrateInputs::spec(const CalibrateFit& f) const {
    calibrate::CalibrationSpec s;
    for (const std::string& n : f.fit) s.experiments.push_back(experiment(n).experiment);
    for (const std::string& n : f.predict) s.validation.push_back(experiment(n).experiment);
    // The fit's parameters: those it lists (all when it lists none) that apply to a fitted test.
    for (const CalibrateParameter& p : parameters) {
        const bool listed = f.parameters.empty() ||
                            std::find(f.parameters.begin(), f.parameters.end(), p.fit.key) != f.parameters.end();
        bool applies = false;
        for (const calibrate::Experiment& e : s.experiments) applies = applies || calibrate::applies_to(p.fit, e);
        if (listed && applies) s.parameters.push_back(p.fit);
    }
    s.problem = problem;
    s.fit = fit;
    s.covariance = covariance;
    return s;
}

void write_synthetic_tests(CalibrateInputs& in, const std::filesystem::path& directory) {
    for (CalibrateExperiment& x : in.experiments) {
        if (!x.synthetic) continue;
        calibrate::Experiment& e = x.experiment;
        e.test_file = calibrate::write_synthetic_test(e, *x.synthetic, directory / e.name);
        e.test_data.clear();
        calibrate::load_test_data(e);
    }
}

CalibrateInputs calibrate_inputs(const StudyFile& study) {
    const Values& v = study.values;
    const std::filesystem::path here = std::filesystem::path(study.file).parent_path();
    CalibrateInputs in;

    std::set<std::string> names;
    for (const Values& item : v.tables("experiments")) {
        CalibrateExperiment x;
        x.item = &item;
        calibrate::Experiment& e = x.experiment;
        e.name = item.string("name");
        if (!names.insert(e.name).second) throw item.error("name", "experiment '" + e.name + "' is named twice");
        x.model_file = here / item.string("model");
        ModelStudy model;
        try {
            model = load_model_study(x.model_file);
        } catch (const Error& err) {
            throw item.error("model", err.what());
        }
        x.fingerprint = model.fingerprint;
        e.model = std::shared_ptr<const core::Model>(std::move(model.model));
        if (!item.string("test_file").empty()) e.test_file = here / item.string("test_file");
        if (item.has("window.begin")) e.t_begin = item.number("window.begin");
        if (item.has("window.end")) e.t_end = item.number("window.end");
        if (e.t_begin && e.t_end && !(*e.t_end > *e.t_begin)) throw item.error("window.end", "must be after window.begin");
        if (item.has("window.step")) e.dt = item.number("window.step");
        e.offset.fit = item.boolean("offset.fit");
        e.offset.value = item.number("offset.start");
        e.offset.lower = item.number("offset.min");
        e.offset.upper = item.number("offset.max");
        if (!(e.offset.upper > e.offset.lower)) throw item.error("offset.max", "must be above offset.min");
        if (e.offset.value < e.offset.lower || e.offset.value > e.offset.upper)
            throw item.error("offset.start", "must lie within [offset.min, offset.max]");
        if (item.has("channels"))
            for (const Values& c : item.tables("channels")) e.channels.push_back(channel_of(c, *e.model));
        if (item.has("targets"))
            for (const Values& t : item.tables("targets")) {
                e.targets.push_back(target_of(t));
                std::vector<CodeValue> codes;
                if (t.has("codes"))
                    for (const Values& c : t.tables("codes")) codes.push_back({c.string("code"), c.number("value")});
                x.codes.push_back(std::move(codes));
            }
        if (e.channels.empty() && e.targets.empty())
            throw item.error("name", "experiment '" + e.name + "' compares nothing: give it [[experiments.channels]] or "
                                     "[[experiments.targets]]");
        if (item.has("synthetic.noise")) {
            if (!e.test_file.empty())
                throw item.error("test_file", "a synthetic test (synthetic.noise) is made by the study: give no test_file");
            if (e.channels.empty()) throw item.error("synthetic.noise", "a synthetic test needs [[experiments.channels]] to write");
            calibrate::SyntheticTest synthetic;
            synthetic.noise = item.number("synthetic.noise");
            synthetic.seed = static_cast<std::uint64_t>(item.integer("synthetic.seed"));
            synthetic.time_offset = item.number("synthetic.offset");
            x.synthetic = synthetic;
        } else if (!e.channels.empty() && e.test_file.empty()) {
            throw item.error("test_file", "experiment '" + e.name + "' has channels but no test file (or synthetic.noise)");
        }
        if (e.channels.empty() && !e.test_file.empty())
            throw item.error("test_file", "a test file without [[experiments.channels]] is never read");
        if (!e.test_file.empty()) {
            try {
                calibrate::load_test_data(e);
            } catch (const calibrate::InputError& err) {
                // A channel the file lacks is the channel's fault; anything else the file's.
                if (err.place().part == calibrate::InputPlace::Part::Channel)
                    throw item.tables("channels")[err.place().index].error("test_channel", err.what());
                throw item.error("test_file", err.what());
            }
        }
        in.experiments.push_back(std::move(x));
    }

    std::set<std::string> keys;
    for (const Values& item : v.tables("parameters")) {
        CalibrateParameter p;
        p.item = &item;
        p.fit.key = item.string("key");
        if (!keys.insert(p.fit.key).second) throw item.error("key", "'" + p.fit.key + "' is fitted twice");
        if (item.has("experiments")) {
            p.fit.experiments = item.strings("experiments");
            for (const std::string& n : p.fit.experiments)
                if (!names.count(n)) {
                    const std::string near = core::nearest(n, {names.begin(), names.end()});
                    std::string all;
                    for (const std::string& e : names) all += (all.empty() ? "" : ", ") + e;
                    throw item.error("experiments", "no experiment is named '" + n + "'" +
                                                        (near.empty() ? "" : "; did you mean '" + near + "'?") + " (experiments: " + all + ")");
                }
        }
        for (const CalibrateExperiment& x : in.experiments) {
            if (!calibrate::applies_to(p.fit, x.experiment)) continue;
            try {
                const core::ParameterInfo info = x.experiment.model->parameter(p.fit.key);
                if (!info.numeric() || info.type == core::ValueType::Integer)
                    throw Error("'" + p.fit.key + "' is " + core::type_name(info.type) +
                                "; only a number or a quantity can be fitted (a stiffness, a damping, a scale...)");
                p.key = {p.fit.key, info.dimension, false, info.doc};
            } catch (const core::ParameterError& err) {
                throw item.error("key", "'" + p.fit.key + "' " + err.problem() + " (model of experiment '" + x.experiment.name + "')");
            } catch (const Error& err) {
                throw item.error("key", err.what());
            }
        }
        const Dimension d = p.key.dimension;
        p.fit.start = quantity_if(item, "start", d);
        p.fit.lower = quantity_if(item, "min", d);
        p.fit.upper = quantity_if(item, "max", d);
        if (p.fit.lower && p.fit.upper && !(*p.fit.upper > *p.fit.lower)) throw item.error("max", "must be above min");
        const std::string& scale = item.string("scale");
        if (scale != "auto") p.fit.log_scale = scale == "log";
        p.truth = quantity_if(item, "truth", d);
        in.parameters.push_back(std::move(p));
    }

    // A synthetic test is made at the parameters' truth: every fitted parameter needs one. Its
    // channels are made here, in memory, so the study is checked as a whole before it runs; the
    // run writes them as ISO-MME and reads them back (write_synthetic_tests).
    for (CalibrateExperiment& x : in.experiments) {
        if (!x.synthetic) continue;
        for (const CalibrateParameter& p : in.parameters) {
            if (!calibrate::applies_to(p.fit, x.experiment)) continue;
            if (!p.truth)
                throw p.item->error("truth", "experiment '" + x.experiment.name + "' is a synthetic test, made at the "
                                             "parameters' truth values: give '" + p.fit.key + "' its truth");
            x.synthetic->truth.numbers.emplace_back(p.fit.key, *p.truth);
        }
        try {
            for (core::MmeChannel& c : calibrate::synthetic_channels(x.experiment, *x.synthetic))
                x.experiment.test_data.push_back({c.code.code, std::move(c.data), c.code.cfc(), "synthetic test"});
        } catch (const calibrate::InputError& err) {
            throw locate_in_experiment(x, err);
        }
    }

    if (v.has("fits")) {
        std::set<std::string> fit_names;
        for (const Values& item : v.tables("fits")) {
            CalibrateFit f;
            f.name = item.string("name");
            if (!fit_names.insert(f.name).second) throw item.error("name", "fit '" + f.name + "' is named twice");
            f.description = item.string("description");
            std::vector<std::string> all(names.begin(), names.end());
            auto take = [&](const char* key, std::vector<std::string>& into) {
                std::set<std::string> seen;
                for (const std::string& n : item.strings(key)) {
                    if (!names.count(n)) {
                        const std::string near = nearest(n, all);
                        throw item.error(key, "no experiment named '" + n + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?") +
                                                  " (experiments: " + list(all) + ")");
                    }
                    if (!seen.insert(n).second) throw item.error(key, "'" + n + "' is listed twice");
                    into.push_back(n);
                }
            };
            take("fit", f.fit);
            if (item.has("predict")) {
                take("predict", f.predict);
                for (const std::string& n : f.predict)
                    if (std::find(f.fit.begin(), f.fit.end(), n) != f.fit.end())
                        throw item.error("predict", "'" + n + "' is fitted by this fit; a prediction is of a test not fitted to");
            } else {
                for (const CalibrateExperiment& x : in.experiments)
                    if (std::find(f.fit.begin(), f.fit.end(), x.experiment.name) == f.fit.end()) f.predict.push_back(x.experiment.name);
            }
            if (item.has("parameters")) {
                std::vector<std::string> keys;
                for (const CalibrateParameter& p : in.parameters) keys.push_back(p.fit.key);
                std::set<std::string> seen;
                for (const std::string& k : item.strings("parameters")) {
                    const auto p = std::find_if(in.parameters.begin(), in.parameters.end(),
                                                [&](const CalibrateParameter& q) { return q.fit.key == k; });
                    if (p == in.parameters.end()) {
                        const std::string near = nearest(k, keys);
                        throw item.error("parameters", "no [[parameters]] entry has key '" + k + "'" +
                                                           (near.empty() ? "" : "; did you mean '" + near + "'?") +
                                                           " (fitted parameters: " + list(keys) + ")");
                    }
                    if (!seen.insert(k).second) throw item.error("parameters", "'" + k + "' is listed twice");
                    bool applies = false;
                    for (const std::string& n : f.fit) applies = applies || calibrate::applies_to(p->fit, in.experiment(n).experiment);
                    if (!applies)
                        throw item.error("parameters", "'" + k + "' applies to none of this fit's experiments (" + list(f.fit) +
                                                           "), so no data of the fit can set it");
                    f.parameters.push_back(k);
                }
            }
            in.fits.push_back(std::move(f));
        }
    } else {
        CalibrateFit f;
        f.name = "fit";
        for (const CalibrateExperiment& x : in.experiments) f.fit.push_back(x.experiment.name);
        in.fits.push_back(std::move(f));
    }

    const std::string& loss = v.string("fit.loss");
    in.fit.loss = loss == "huber" ? calibrate::Loss::Huber : loss == "cauchy" ? calibrate::Loss::Cauchy : calibrate::Loss::None;
    in.fit.loss_scale = v.number("fit.loss_scale");
    in.fit.max_iterations = static_cast<int>(v.integer("fit.max_iterations"));
    in.fit.threads = static_cast<int>(v.integer("fit.threads"));
    in.problem.derivatives =
        v.string("fit.derivatives") == "finite_differences" ? calibrate::Derivatives::FiniteDifferences : calibrate::Derivatives::Auto;
    in.problem.relative_step = v.number("fit.relative_step");
    in.covariance.confidence = v.number("covariance.confidence");
    in.covariance.correct_for_autocorrelation = v.boolean("covariance.autocorrelation");
    return in;
}

void check_calibrate_study(const StudyFile& study) {
    const CalibrateInputs in = calibrate_inputs(study);
    for (const CalibrateExperiment& x : in.experiments) {
        // Each experiment on its own, with the parameters it has.
        std::vector<calibrate::FitParameter> parameters;
        for (const CalibrateParameter& p : in.parameters)
            if (calibrate::applies_to(p.fit, x.experiment)) parameters.push_back(p.fit);
        try {
            const calibrate::CalibrationProblem problem({x.experiment}, parameters, in.problem);
            (void)problem;
        } catch (const core::ParameterError& e) {
            throw locate_parameter(in, study.values, e);
        } catch (const calibrate::InputError& e) {
            throw locate_in_experiment(x, e);
        } catch (const Error& e) {
            throw x.item->error("model", e.what());
        }
    }
}

}  // namespace crushpad::studies
