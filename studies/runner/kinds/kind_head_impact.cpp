// Study kind `head_impact`: its schema (the model's keys, declared in fe_head's
// head_impact_parameters(), plus the kind's own report, reference and compare keys), its inputs,
// and its run. The charts and the report are in head_impact_report.cpp.
#include "studies/runner/kinds/kind_head_impact.hpp"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/criteria.hpp"
#include "fe_head/head_impact_model.hpp"
#include "fe_head/head_impact_parameters.hpp"
#include "studies/runner/kinds/head_impact_report.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/kinds/us_units.hpp"
#include "studies/runner/schema/model_inputs.hpp"
#include "studies/runner/schema/study_file.hpp"
#include "studies/runner/results/summary.hpp"

namespace crushpad::studies {
namespace {

using core::Dimension;
using namespace us_units;

StudyOutcome run_head_impact(const StudyFile& study, ResultDir& results, const Progress& progress) {
    const HeadImpactInputs inputs = head_impact_inputs(study.values);
    std::vector<HeadImpactInputs> overlay_inputs;
    std::vector<std::string> overlay_names;
    const std::filesystem::path here = std::filesystem::path(study.file).parent_path();
    for (const std::string& other : inputs.compare) {
        const StudyFile o = load_study(here / other);
        if (o.kind == nullptr || o.kind->name != "head_impact")
            throw study.values.error("compare.studies", "\"" + other + "\" is not a head_impact study");
        overlay_inputs.push_back(head_impact_inputs(o.values));
        overlay_names.push_back(o.name);
    }
    progress(0.0, "running the FE model");
    const fe::HeadImpactResult r = fe::run_validated_head_impact(inputs.spec);
    std::vector<Overlay> overlays;
    for (std::size_t i = 0; i < overlay_inputs.size(); ++i) {
        progress(0.5 * static_cast<double>(i + 1) / static_cast<double>(overlay_inputs.size() + 1),
                 "running " + overlay_names[i]);
        overlays.push_back({overlay_names[i], fe::run_validated_head_impact(overlay_inputs[i].spec)});
    }
    progress(0.6, "writing histories and charts");
    results.write_csv("histories.csv", histories_table(r));
    results.write_csv("force_indentation.csv", force_crush_table(r));
    write_charts(inputs, study.name, r, overlays, overlay_inputs, results);

    const double theory = theoretical_crush(r);
    core::InjuryMeasures measures;
    measures.hic = r.hic.hic;
    const std::vector<core::CriterionCheck> checks = core::check_injury(measures, core::injury_limits(inputs.occupant));
    const core::Verdict verdict = core::verdict(checks, r.quality);
    const bool pass = verdict == core::Verdict::Pass;
    nlohmann::json reference = nlohmann::json::object();
    const auto& ref = inputs.reference;
    if (!ref.source.empty()) reference["source"] = ref.source;
    auto put = [&](const char* key, const std::optional<double>& v) {
        if (v) reference[key] = *v;
    };
    put("hic", ref.hic);
    put("peak_g", ref.peak_g);
    put("max_crush_m", ref.max_crush);
    put("rebound_velocity_m_s", ref.rebound_velocity);
    put("velocity_change_m_s", ref.delta_v);
    put("permanent_set_m", ref.permanent_set);
    nlohmann::json compared = nlohmann::json::array();
    for (const Overlay& o : overlays)
        compared.push_back({{"study", o.name},
                            {"outputs", scalars_json(o.result, theoretical_crush(o.result))},
                            {"quality", quality_json(o.result.quality)}});

    progress(0.9, "writing report.md and summary.json");
    results.write_text("report.md", report_markdown(study, inputs, r, overlays, overlay_inputs));
    write_summary(study, results, {
        {"inputs", study.values.to_json()},
        {"outputs", scalars_json(r, theory)},
        {"reference", reference},
        {"compared", compared},
        {"occupant_limits", inputs.occupant == core::Occupant::Child3yo ? "child" : "adult"},
        {"checks", checks_json(checks, inputs.occupant)},
        {"quality", quality_json(r.quality)},
        {"verdict", core::to_string(verdict)},
        {"pass", pass},
    });
    progress(1.0, "done");

    StudyOutcome outcome;
    outcome.verdict = verdict;
    outcome.verdict_text = core::verdict_line(checks, r.quality);
    if (r.quality.valid)
        outcome.lines.push_back("HIC " + fmt("%.0f", r.hic.hic) + " (limit " + fmt("%.0f", checks.front().limit) + ", " +
                                (pass ? "pass" : "FAIL") + "), HIC15 " + fmt("%.0f", r.hic15.hic) + ", peak " +
                                fmt("%.1f", r.peak_g) + " g");
    else
        outcome.lines.push_back("HIC not a result: the run is invalid (computed " + fmt("%.0f", r.hic.hic) +
                                ", see the verdict below), peak " + fmt("%.1f", r.peak_g) + " g");
    outcome.lines.push_back("max crush " + fmt("%.4f", r.max_crush) + " m (" + fmt("%.2f", r.max_crush / in) +
                            " in; eq. 3.4 with this dv and HIC: " + fmt("%.4f", theory) + " m), rebound " +
                            fmt("%.2f", r.rebound_velocity) + " m/s, dv " + fmt("%.2f", r.velocity_change) + " m/s");
    for (const Overlay& o : overlays)
        outcome.lines.push_back("compared " + o.name + ": " +
                                (o.result.quality.valid ? "HIC " + fmt("%.0f", o.result.hic.hic)
                                                        : "HIC not a result (invalid run: " + o.result.quality.reasons.front() + ")") +
                                ", max crush " + fmt("%.4f", o.result.max_crush) + " m");
    for (const auto& w : r.warnings) outcome.lines.push_back("warning: " + w);
    return outcome;
}


}  // namespace

Schema head_impact_schema() {
    Schema s = fe::head_impact_parameters().list();
    s.string("report.occupant", "whose HIC limit is checked: adult (1000) or child (3-year-old, 1200)")
        .default_text("adult")
        .one_of({"adult", "child"});
    // Reference values shown beside the computed ones.
    s.string("reference.source", "where the reference values come from (a test, the seed's figure...)").default_text("");
    s.number("reference.hic", "reference HIC").make_optional().at_least(0.0);
    s.number("reference.peak_g", "reference peak resultant acceleration, in g").make_optional().at_least(0.0);
    s.quantity("reference.max_crush", Dimension::Length, "reference maximum crush (indentation)").make_optional().at_least(0.0);
    s.quantity("reference.rebound_velocity", Dimension::Velocity, "reference rebound velocity").make_optional();
    s.quantity("reference.delta_v", Dimension::Velocity, "reference velocity change").make_optional().at_least(0.0);
    s.quantity("reference.permanent_set", Dimension::Length, "reference permanent deformation").make_optional().at_least(0.0);
    s.strings("compare.studies", "other head_impact study files (relative to this one) run and drawn on the same charts")
        .default_texts({})
        .items(0, 8);
    return s;
}

HeadImpactInputs head_impact_inputs(const Values& v) {
    HeadImpactInputs in;
    apply_values(fe::head_impact_parameters(), v, in.spec);
    try {
        fe::validate(in.spec);
    } catch (const core::ParameterError& e) {
        throw_located(v, e);
    }
    in.occupant = v.string("report.occupant") == "child" ? core::Occupant::Child3yo : core::Occupant::Adult50th;
    auto opt = [&](const char* key) { return v.has(key) ? std::optional<double>(v.number(key)) : std::nullopt; };
    in.reference.source = v.string("reference.source");
    in.reference.hic = opt("reference.hic");
    in.reference.peak_g = opt("reference.peak_g");
    in.reference.max_crush = opt("reference.max_crush");
    in.reference.rebound_velocity = opt("reference.rebound_velocity");
    in.reference.delta_v = opt("reference.delta_v");
    in.reference.permanent_set = opt("reference.permanent_set");
    in.compare = v.strings("compare.studies");
    return in;
}

StudyKind head_impact_kind() {
    StudyKind k;
    k.name = "head_impact";
    k.summary =
        "A headform striking padding on a rigid backing, by explicit nonlinear FE (fe_head): head acceleration, "
        "HIC (unlimited, HIC36, HIC15), crush, rebound, energies; the theoretical crush of seed eq. 3.4 beside the "
        "computed one. Writes histories.csv, force_indentation.csv, acceleration/velocity/indentation/"
        "force_indentation/energy .svg/.png, summary.json and report.md.";
    k.schema = head_impact_schema();
    k.check = [](const StudyFile& study) { head_impact_inputs(study.values); };
    k.run = run_head_impact;
    k.model = [](const StudyFile& study) -> std::unique_ptr<core::Model> {
        return std::make_unique<fe::HeadImpactModel>(head_impact_inputs(study.values).spec, study.file);
    };
    return k;
}

}  // namespace crushpad::studies
