// Study kind `sled`: its schema (the occupant model's keys, declared once in occupant's
// sled_parameters(), plus the kind's own: reference values, named parameter overrides, tests,
// variants and orderings) and its inputs. A variant overrides the study's restraint, cushion,
// pulse and spine keys; a variant that names a test ([[tests]]) takes the test's keys between the
// study's and its own.
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "calibrate/parameter_file.hpp"
#include "core/units.hpp"
#include "occupant/sled.hpp"
#include "occupant/sled_setup.hpp"
#include "studies/runner/kinds/kind_sled.hpp"
#include "studies/runner/kinds/us_units.hpp"
#include "studies/runner/schema/model_inputs.hpp"
#include "studies/runner/results/summary.hpp"

namespace crushpad::studies {
namespace {

using core::Dimension;
using namespace us_units;
constexpr double deg = core::pi / 180.0;

// The setup keys a variant may override: restraint, cushion, pulse, bulkhead, and the spine model
// (so that one study puts the bushing and the flexible column side by side).
bool variant_key(const std::string& path) {
    if (path == "lumbar.model") return true;
    for (const char* prefix : {"restraint.", "seat.", "pulse.", "bulkhead."})
        if (path.rfind(prefix, 0) == 0) return true;
    return false;
}

const std::vector<std::string>& pulse_source_keys() {
    static const std::vector<std::string> keys = {"pulse.far",  "pulse.peak",    "pulse.time_to_peak", "pulse.delta_v",
                                                  "pulse.file", "pulse.channel", "pulse.unit"};
    return keys;
}

void padding_study_key(Schema& s) {
    s.string("bulkhead.padding_study",
             "a head_impact study file (relative to this study) run first: its force-crush curve (loading branch) "
             "is the bulkhead's head padding, and its verdict is the padding's (an invalid padding run makes the "
             "sled run invalid); \"none\" in a variant: the bare bulkhead. Not with bulkhead.padding")
        .make_optional();
}

void reference_keys(Schema& s) {
    s.string("reference.source", "where the reference values come from (a test, the seed's table...)").make_optional();
    s.number("reference.hic", "reference HIC (unlimited window), compared with the model's hic").make_optional().at_least(0.0);
    s.number("reference.hic36",
             "reference HIC with a 36 ms window (e.g. MADYMO results), compared with the model's hic36")
        .make_optional()
        .at_least(0.0);
    s.number("reference.head_g", "reference peak head resultant acceleration, in g").make_optional().at_least(0.0);
    s.number("reference.chest_g", "reference peak chest resultant acceleration, in g").make_optional().at_least(0.0);
    s.number("reference.pelvis_g", "reference peak pelvis resultant acceleration, in g").make_optional().at_least(0.0);
    s.quantity("reference.lumbar_load", Dimension::Force, "reference peak lumbar compression, e.g. \"1500 lbf\"")
        .make_optional()
        .at_least(0.0);
    s.quantity("reference.head_excursion", Dimension::Length, "reference forward head excursion").make_optional().at_least(0.0);
    s.quantity("reference.head_neck_angle", Dimension::Angle, "reference peak head-neck angle").make_optional().at_least(0.0);
    s.quantity("reference.belt_load", Dimension::Force,
               "reference peak restraint load (lap belt, or shoulder harness with shoulder straps)")
        .make_optional()
        .at_least(0.0);
}

// The code's results the comparison shows (the seed's tables give HIC and lumbar load; its
// Figure 2.5 a lumbar shear peak).
void code_keys(Schema& s) {
    s.string("code", "the code's name, e.g. \"SOM-LA/TA\"; the same name in two tests is one row of the growth table");
    s.string("source", "where its numbers are read, e.g. \"seed Table 1.1\"");
    s.number("hic", "its HIC").make_optional().at_least(0.0);
    s.quantity("lumbar_load", Dimension::Force, "its peak lumbar axial (compressive) load, e.g. \"2356 lbf\"")
        .make_optional()
        .at_least(0.0);
    s.quantity("lumbar_shear", Dimension::Force, "its peak lumbar shear, e.g. \"1500 lbf\"").make_optional().at_least(0.0);
}

SledReference reference_of(const Values& v) {
    auto num = [&](const char* key, double factor) {
        return v.has(key) ? std::optional<double>(v.number(key) / factor) : std::nullopt;
    };
    SledReference r;
    if (v.has("reference.source")) r.source = v.string("reference.source");
    r.hic = num("reference.hic", 1.0);
    r.hic36 = num("reference.hic36", 1.0);
    r.head_g = num("reference.head_g", 1.0);
    r.chest_g = num("reference.chest_g", 1.0);
    r.pelvis_g = num("reference.pelvis_g", 1.0);
    r.lumbar_lb = num("reference.lumbar_load", lbf);
    r.head_excursion_in = num("reference.head_excursion", in);
    r.head_neck_angle_deg = num("reference.head_neck_angle", deg);
    r.belt_lb = num("reference.belt_load", lbf);
    return r;
}

// Field by field: a reference value `over` gives replaces the one in `r`.
void overlay(SledReference& r, const SledReference& over) {
    if (!over.source.empty()) r.source = over.source;
    for (auto field : {&SledReference::hic, &SledReference::hic36, &SledReference::head_g, &SledReference::chest_g,
                       &SledReference::pelvis_g, &SledReference::lumbar_lb, &SledReference::head_excursion_in,
                       &SledReference::head_neck_angle_deg, &SledReference::belt_lb})
        if (over.*field) r.*field = over.*field;
}

// The layers of a variant's keys over the study's, the most specific first: the variant, then the
// test it runs (either may be absent).
std::vector<const Values*> layers_of(const Values* var, const Values* test) {
    std::vector<const Values*> out;
    for (const Values* v : {var, test})
        if (v) out.push_back(v);
    return out;
}

// A model's error at the study line that set the key: the variant's when it gives it, else its
// test's, else the study's; a key none gives points at the key that decided it (a FAR pulse sets
// pitch and yaw).
[[noreturn]] void locate(const core::ParameterError& e, const Values& top, const std::vector<const Values*>& layers,
                         const std::string& variant, const std::set<std::string>& from_parameter_file) {
    const Values* var = layers.empty() ? nullptr : layers.front();
    const std::string in_variant = var ? " (in variant '" + variant + "')" : "";
    if (top.has("parameters"))
        for (const Values& item : top.tables("parameters"))
            if (item.string("name") == e.key()) {
                const bool unknown = e.problem().rfind("unknown", 0) == 0;
                throw item.error(unknown ? "name" : "value", "'" + e.key() + "': " + e.problem() + in_variant);
            }
    if (from_parameter_file.count(e.key()))
        throw top.error("model.parameter_file", "its parameter '" + e.key() + "': " + e.problem() + in_variant);
    static const std::vector<std::pair<std::string, std::vector<std::string>>> decided_by = {
        {"pulse.yaw", {"pulse.far"}},
        {"pulse.pitch", {"pulse.far"}},
        {"pulse.peak", {"pulse.time_to_peak", "pulse.delta_v"}},
    };
    std::vector<std::string> keys = {e.key()};
    for (const auto& [key, others] : decided_by)
        if (key == e.key()) keys.insert(keys.end(), others.begin(), others.end());
    for (const std::string& key : keys) {
        for (const Values* layer : layers)
            if (layer->given(key)) throw layer->error(key, e.problem());
        if (top.given(key)) throw top.error(key, e.problem());
    }
    throw (var ? *var : top).error(var ? "name" : e.key(), e.problem() + in_variant);
}

// The variant's setup: the study's keys, then its test's, then its own (var and test may be null).
SledVariant make_variant(const Values& top, const Values* var, const Values* test) {
    SledVariant out;
    out.name = var ? var->string("name") : top.string("study.name");
    if (test) out.test = test->string("name");
    const std::vector<const Values*> layers = layers_of(var, test);
    occupant::SledSetup& s = out.setup;
    s.base_directory = std::filesystem::path(top.file()).parent_path();
    const auto& table = occupant::sled_parameters();
    apply_values(table, top, s);
    // A calibrated parameter file first; the study's own [[parameters]] override it.
    std::set<std::string> from_file;
    if (top.has("model.parameter_file")) {
        const std::filesystem::path file = s.base_directory / top.string("model.parameter_file");
        try {
            for (const calibrate::ParameterFileEntry& e : calibrate::read_parameter_file(file)) {
                s.parameters[e.name] = e.value;
                from_file.insert(e.name);
            }
        } catch (const Error& e) {
            throw top.error("model.parameter_file", e.what());
        }
    }
    if (top.has("parameters")) {
        std::set<std::string> seen;
        for (const Values& item : top.tables("parameters")) {
            const std::string& name = item.string("name");
            if (!seen.insert(name).second) throw item.error("name", "parameter '" + name + "' is set twice");
            s.parameters[name] = item.number("value");
        }
    }
    // The test's keys over the study's, the variant's over both.
    for (auto layer = layers.rbegin(); layer != layers.rend(); ++layer) {
        const Values& l = **layer;
        // A layer's own pulse replaces the one beneath, whichever way each gives it.
        const auto& pulse = pulse_source_keys();
        if (std::any_of(pulse.begin(), pulse.end(), [&](const std::string& k) { return l.given(k); })) {
            s.far_pulse.reset();
            s.pulse_peak.reset();
            s.pulse_time_to_peak.reset();
            s.pulse_delta_v.reset();
            s.pulse_file.reset();
            s.pulse_channel.reset();
            s.pulse_unit.reset();
        }
        try {
            for (const core::ParameterInfo& k : table.list().keys())
                if (l.given(k.path)) table.set_value(s, k.path, l.parameter_value(k.path), false);
        } catch (const core::ParameterError& e) {
            throw_located(l, e);
        }
    }
    try {
        out.spec = occupant::sled_spec(s);
    } catch (const core::ParameterError& e) {
        locate(e, top, layers, out.name, from_file);
    }
    out.pulse_text = occupant::pulse_text(s, out.spec);
    const Values* padding_from = top.has("bulkhead.padding_study") ? &top : nullptr;
    for (auto layer = layers.rbegin(); layer != layers.rend(); ++layer)
        if ((*layer)->given("bulkhead.padding_study")) padding_from = *layer;
    if (padding_from) {
        const std::string file = padding_from->string("bulkhead.padding_study");
        if (file != "none") {
            if (s.bulkhead_padding)
                throw padding_from->error("bulkhead.padding_study",
                                          "give the padding either as a file (bulkhead.padding) or as a study, not both");
            if (!s.bulkhead_distance)
                throw padding_from->error("bulkhead.padding_study", "a padding needs bulkhead.distance (where the bulkhead stands)");
            const std::filesystem::path path = s.base_directory / file;
            if (!std::filesystem::exists(path))
                throw padding_from->error("bulkhead.padding_study", "\"" + file + "\": no such file (looked for " + path.string() + ")");
            out.padding_study = std::filesystem::absolute(path);
        }
    }

    // Field by field: a reference value the variant leaves out is its test's, then the study's.
    out.reference = reference_of(top);
    for (auto layer = layers.rbegin(); layer != layers.rend(); ++layer) overlay(out.reference, reference_of(**layer));
    return out;
}

// A test: its reference is the study's with the test's own on top.
SledTest test_of(const Values& top, const Values& item) {
    SledTest t;
    t.name = item.string("name");
    t.reference = reference_of(top);
    overlay(t.reference, reference_of(item));
    static const std::vector<Values> none;
    for (const Values& c : item.has("codes") ? item.tables("codes") : none) {
        auto num = [&](const char* key, double factor) {
            return c.has(key) ? std::optional<double>(c.number(key) / factor) : std::nullopt;
        };
        t.codes.push_back({c.string("code"), c.string("source"), num("hic", 1.0), num("lumbar_load", lbf),
                           num("lumbar_shear", lbf)});
    }
    return t;
}

// The test a variant runs: its own `test`, or the study's only test; none without [[tests]].
const Values* test_values(const Values& var, const std::vector<Values>& tests) {
    if (tests.empty()) {
        if (var.has("test")) throw var.error("test", "the study names no [[tests]]");
        return nullptr;
    }
    if (!var.has("test")) {
        if (tests.size() == 1) return &tests.front();
        throw var.error("name", "name the test this variant runs (test = \"...\"): the study has " +
                                    std::to_string(tests.size()) + " [[tests]]");
    }
    std::string list;
    for (const Values& t : tests) {
        if (t.string("name") == var.string("test")) return &t;
        list += (list.empty() ? "" : ", ") + t.string("name");
    }
    throw var.error("test", "no test named '" + var.string("test") + "'; the tests are: " + list);
}

// A test is run by its variants, one per spine model: the comparison and the growth table have
// a row per spine model.
void check_tests(const std::vector<Values>& tests, const std::vector<Values>& variants, const SledInputs& in) {
    for (const Values& t : tests) {
        std::map<occupant::LumbarModel, std::string> spines;
        for (std::size_t i = 0; i < in.variants.size(); ++i) {
            const SledVariant& v = in.variants[i];
            if (v.test != t.string("name")) continue;
            const auto [it, fresh] = spines.emplace(v.spec.lumbar_model, v.name);
            if (!fresh)
                throw variants[i].error(variants[i].given("lumbar.model") ? "lumbar.model" : "name",
                                        "variants '" + it->second + "' and '" + v.name + "' run test '" + v.test +
                                            "' with the same spine model (" + occupant::lumbar_model_name(v.spec.lumbar_model) +
                                            "); a test's variants are its spine models side by side");
        }
        if (spines.empty()) throw t.error("name", "no variant runs test '" + t.string("name") + "'");
    }
}

// The keys of a layer over the study's (a variant, a test): its name, the setup keys a layer may
// override, its padding study and its reference values.
Schema setup_layer(const core::ParameterList& model, const std::string& name_doc) {
    Schema s;
    s.string("name", name_doc).file_safe_name();
    for (const core::ParameterInfo& k : model.keys())
        if (variant_key(k.path)) s.add_copy(k).make_optional();
    padding_study_key(s);
    reference_keys(s);
    return s;
}

}  // namespace

Schema sled_schema() {
    const core::ParameterList& model = occupant::sled_parameters().list();
    Schema s = model;
    padding_study_key(s);
    reference_keys(s);
    s.string("model.parameter_file", "a calibrated parameter file (a calibrate study's calibrated_<fit>.toml), relative to "
                                     "this study: its [[parameters]] are set first, and this study's own [[parameters]] "
                                     "override them")
        .make_optional();
    Schema parameter;
    parameter.string("name", "a model parameter, e.g. lumbar.axial_stiffness (list in occupant/README.md)");
    parameter.number("value", "its value in SI (the parameter's unit)");
    s.tables("parameters", std::move(parameter), "named model parameter overrides, one [[parameters]] each, for every variant")
        .make_optional()
        .items(1, 500);
    s.number("report.agreement_factor", "the model agrees with a reference value within this factor")
        .default_value(2.0)
        .at_least(1.0)
        .at_most(100.0);
    Schema variant = setup_layer(model, "variant name (file-safe), used in tables, legends and file names");
    variant.string("test", "the test ([[tests]]) this variant runs: its keys are taken under the variant's own; "
                           "default: the study's only test")
        .make_optional();
    Schema test = setup_layer(model, "test name (file-safe), used in tables, chart names and report.growth");
    Schema code;
    code_keys(code);
    test.tables("codes", std::move(code),
                "other codes' published results for this test, one [[tests.codes]] each, set beside the spine models")
        .make_optional()
        .items(1, 16);
    s.tables("tests", std::move(test),
             "the tests the variants reproduce, one [[tests]] each: a test's setup keys (pulse...) and measurements "
             "(reference.*) are its variants', under their own; the report sets each test's spine models beside it "
             "and its codes, with lumbar load, shear and head, chest, pelvis acceleration charts per test")
        .make_optional()
        .items(1, 8);
    s.strings("report.growth", "two test names: the growth of HIC and peak lumbar load from the first to the second, "
                               "for each spine model, the test and each code named in both")
        .make_optional()
        .items(2, 2);
    s.tables("variants", std::move(variant),
             "runs of the same test differing in restraint, webbing, cushion or pulse, one [[variants]] each; keys left "
             "out take the study's")
        .make_optional()
        .items(1, 16);
    Schema ordering;
    std::vector<std::string> responses;
    occupant::SledSpec harness;  // every belt element: the responses of any restraint
    harness.seat.restraint.kind = occupant::RestraintKind::FivePoint;
    for (const core::ResponseInfo& r : occupant::sled_responses(harness)) responses.push_back(r.name);
    ordering.string("response", "the response compared").one_of(responses);
    ordering.strings("variants", "variant names, expected from the largest response to the smallest").items(2, 16);
    ordering.number("separator", "a value the first variant's response exceeds and the others stay below").make_optional();
    ordering.string("source", "where the expected ordering comes from").default_text("");
    s.tables("orderings", std::move(ordering), "expected orderings of a response over the variants, reported as reproduced or not")
        .make_optional()
        .items(1, 16);
    return s;
}

SledInputs sled_inputs(const Values& v) {
    SledInputs in;
    static const std::vector<Values> none;
    const auto& variants = v.has("variants") ? v.tables("variants") : none;
    const auto& tests = v.has("tests") ? v.tables("tests") : none;
    std::set<std::string> test_names;
    for (const Values& t : tests) {
        if (!test_names.insert(t.string("name")).second)
            throw t.error("name", "test '" + t.string("name") + "' is named twice");
        in.tests.push_back(test_of(v, t));
    }
    if (!tests.empty() && variants.empty())
        throw tests.front().error("name", "a test is run by [[variants]] that name it (test = \"" +
                                              tests.front().string("name") + "\"), one per spine model");
    std::set<std::string> names;
    if (variants.empty()) {
        in.variants.push_back(make_variant(v, nullptr, nullptr));
    } else {
        for (const Values& item : variants) {
            if (!names.insert(item.string("name")).second)
                throw item.error("name", "variant '" + item.string("name") + "' is named twice");
            in.variants.push_back(make_variant(v, &item, test_values(item, tests)));
        }
    }
    check_tests(tests, variants, in);
    if (v.has("report.growth")) {
        const auto& g = v.strings("report.growth");
        for (const std::string& name : g)
            if (!test_names.count(name))
                throw v.error("report.growth", "no test named '" + name + "'" +
                                                   (tests.empty() ? std::string("; the growth is between [[tests]]") : ""));
        if (g[0] == g[1]) throw v.error("report.growth", "give two different tests");
        in.growth = std::pair{g[0], g[1]};
    }
    const auto& first = in.variants.front().spec;
    in.occupant = (first.limits ? *first.limits : first.dummy.occupant) == core::Occupant::Child3yo ? "child" : "adult";
    in.agreement_factor = v.number("report.agreement_factor");
    for (const Values& item : v.has("orderings") ? v.tables("orderings") : none) {
        SledOrdering o;
        o.response = item.string("response");
        o.variants = item.strings("variants");
        for (const std::string& name : o.variants)
            if (!names.count(name)) {
                std::string list;
                for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
                throw item.error("variants", "no variant named '" + name + "'" +
                                                 (names.empty() ? std::string("; orderings compare [[variants]]")
                                                                : "; the variants are: " + list));
            }
        if (item.has("separator")) o.separator = item.number("separator");
        o.source = item.string("source");
        in.orderings.push_back(std::move(o));
    }
    return in;
}

}  // namespace crushpad::studies
