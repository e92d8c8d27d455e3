#include "studies/runner/kinds/mesh_convergence_inputs.hpp"

#include <algorithm>
#include <set>

#include "core/text.hpp"
#include "core/units.hpp"
#include "studies/runner/results/summary.hpp"

namespace crushpad::studies {

Schema mesh_convergence_schema() {
    Schema s;
    s.string("model.study", "the model: a study file of a model kind (head_impact, sled), relative to this one, that "
                            "every run starts from");
    s.string("refinement.key", "the model key refined, e.g. padding.element_size (a length: every count of the model "
                               "that is 0 follows it)")
        .default_text("padding.element_size");
    s.strings("refinement.values", "the key's values, with units, one run each per variant, e.g. [\"50 mm\", \"25 mm\", "
                                   "\"12.5 mm\"]; a constant ratio gives the observed order and a Richardson extrapolation")
        .items(2, 8);
    s.strings("refinement.scaled_keys", "model keys scaled in proportion to the refined value (from their value at the "
                                        "model's own), e.g. [\"solver.mass_scaling_time_step\"]: a finer mesh needs a "
                                        "smaller step")
        .default_texts({})
        .items(0, 8);
    Schema variant;
    variant.string("name", "the variant's name: a value of cases.csv's variant column").file_safe_name();
    variant.string("label", "its name in the report and the charts").default_text("");
    variant.strings("set", "model keys it sets, \"key = value\" each (a choice or a number with its unit), e.g. "
                           "[\"solver.element = fully_integrated\"]")
        .default_texts({})
        .items(0, 16);
    s.tables("variants", std::move(variant), "what is compared on every mesh, one [[variants]] section each").items(1, 8);
    s.strings("convergence.responses", "the model's responses followed; the first leads the verdict and the chart")
        .default_texts({"hic", "max_crush_m", "rebound_velocity_m_s"})
        .items(1, 16);
    s.number("convergence.tolerance", "largest relative change of the lead response between the two finest meshes "
                                      "for a series to count as converged (both runs valid)")
        .default_value(0.05)
        .above(0.0)
        .at_most(1.0);
    s.string("reference.label", "a reference value of the lead response drawn on its chart, e.g. \"seed (COSMOS/M)\"")
        .default_text("");
    s.number("reference.value", "that value, in the lead response's unit").default_value(0.0);
    s.integer("run.threads", "runs at once (OpenMP, each run single-threaded); 0: every core").default_value(0).at_least(0).at_most(1024);
    s.boolean("run.retry_failed", "rerun the runs stored as failed in cases.csv").default_value(false);
    return s;
}

namespace {

// One "key = value" of a variant's set: a number (with the key's unit) or a choice.
void add_setting(const ModelStudy& model, const std::string& text, core::ParameterPoint& point) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) throw Error("\"" + text + "\" is not \"key = value\"");
    const std::string key(core::trim_blanks(std::string_view(text).substr(0, eq)));
    const std::string value(core::trim_blanks(std::string_view(text).substr(eq + 1)));
    const core::ParameterInfo info = model.model->parameter(key);  // ParameterError for an unknown key
    if (info.numeric())
        point.numbers.emplace_back(key, core::parse_quantity(value, model.key(key).dimension));
    else
        point.choices.emplace_back(key, value);
}

}  // namespace

core::ParameterPoint ConvergenceInputs::point(const ModelStudy& model, std::size_t variant, std::size_t level) const {
    core::ParameterPoint p = variants[variant].set;
    p.numbers.emplace_back(key.path, sizes[level]);
    const double base = model.model->base_value(key.path);
    for (const ModelKey& k : scaled_keys) p.numbers.emplace_back(k.path, model.model->base_value(k.path) * sizes[level] / base);
    return p;
}

std::string ConvergenceInputs::value_text(double x) const {
    if (key.dimension == core::Dimension::Length) return fmt("%.4g", x * 1e3) + " mm";
    return fmt("%.4g", x) + " " + std::string(core::si_unit(key.dimension));
}

ConvergenceInputs mesh_convergence_inputs(const StudyFile& study, const ModelStudy& model) {
    const Values& v = study.values;
    ConvergenceInputs in;
    in.model_file = model.file;
    try {
        in.key = model.key(v.string("refinement.key"));
        if (!(model.model->base_value(in.key.path) > 0.0))
            throw Error("'" + in.key.path + "' is 0 in the model; the refinement needs its value there");
    } catch (const Error& e) {
        throw v.error("refinement.key", e.what());
    }
    for (const std::string& t : v.strings("refinement.values")) {
        double x = 0.0;
        try {
            x = core::parse_quantity(t, in.key.dimension);
        } catch (const Error& e) {
            throw v.error("refinement.values", e.what());
        }
        if (!(x > 0.0)) throw v.error("refinement.values", "\"" + t + "\" must be above 0");
        in.sizes.push_back(x);
    }
    std::sort(in.sizes.begin(), in.sizes.end(), std::greater<>());
    if (std::adjacent_find(in.sizes.begin(), in.sizes.end()) != in.sizes.end())
        throw v.error("refinement.values", "a value is given twice; give each mesh once");
    for (const std::string& k : v.strings("refinement.scaled_keys")) {
        try {
            in.scaled_keys.push_back(model.key(k));
        } catch (const Error& e) {
            throw v.error("refinement.scaled_keys", e.what());
        }
    }
    std::set<std::string> names;
    for (const Values& t : v.tables("variants")) {
        ConvergenceVariant var;
        var.name = t.string("name");
        if (!names.insert(var.name).second) throw t.error("name", "\"" + var.name + "\" names two variants");
        var.label = t.string("label").empty() ? var.name : t.string("label");
        for (const std::string& s : t.strings("set")) {
            try {
                add_setting(model, s, var.set);
            } catch (const core::ParameterError& e) {
                throw t.error("set", "\"" + s + "\": key '" + e.key() + "': " + e.problem());
            } catch (const Error& e) {
                throw t.error("set", "\"" + s + "\": " + e.what());
            }
            var.set_text.push_back(s);
        }
        in.variants.push_back(std::move(var));
    }
    std::vector<std::string> known;
    for (const core::ResponseInfo& r : model.model->responses()) known.push_back(r.name);
    in.responses = v.strings("convergence.responses");
    for (const std::string& r : in.responses)
        if (std::find(known.begin(), known.end(), r) == known.end()) {
            const std::string near = core::nearest(r, known);
            throw v.error("convergence.responses", "\"" + r + "\" is not a response of the " + model.model->kind() + " model" +
                                           (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
        }
    in.tolerance = v.number("convergence.tolerance");
    in.reference_label = v.string("reference.label");
    in.reference_value = v.number("reference.value");
    in.threads = static_cast<int>(v.integer("run.threads"));
    in.retry_failed = v.boolean("run.retry_failed");
    // Every run's point, checked now so that a bad one writes nothing.
    for (std::size_t i = 0; i < in.variants.size(); ++i)
        for (std::size_t l = 0; l < in.sizes.size(); ++l) {
            try {
                model.model->check(in.point(model, i, l));
            } catch (const core::ParameterError& e) {
                const Values& t = v.tables("variants")[i];
                throw t.error("set", "variant " + in.variants[i].name + " at " + in.key.path + " " + in.value_text(in.sizes[l]) +
                                         ": key '" + e.key() + "': " + e.problem());
            }
        }
    return in;
}

}  // namespace crushpad::studies
