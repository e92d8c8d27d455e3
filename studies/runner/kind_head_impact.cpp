#include "studies/runner/kind_head_impact.hpp"
#include "studies/runner/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/criteria.hpp"
#include "core/crush.hpp"
#include "studies/runner/hic_window.hpp"
#include "studies/runner/kinds.hpp"
#include "studies/runner/study_file.hpp"

namespace crushpad::studies {
namespace {

using core::Dimension;
constexpr double ft = core::foot_in_metre;
constexpr double in = core::inch_in_metre;
constexpr double lbf = core::lbf_in_newton;

// Keys of a material, shared by the padding layers and (later) a deformable head. Every value may
// override the named preset; without a preset, `model` and its parameters are required (checked
// by fe::validate, whose message names the key).
void material_keys(Schema& s) {
    s.string("material", "material preset the layer starts from: seed_rigid_foam, seed_ideal_padding, seed_head, steel, "
                         "or custom (then give model and its parameters)")
        .default_text("seed_rigid_foam");
    s.string("model", "material model, overriding the preset's: elastic, j2_plastic, crushable_foam, ideal_padding")
        .make_optional()
        .one_of({"elastic", "j2_plastic", "crushable_foam", "ideal_padding"});
    s.quantity("rho", Dimension::Density, "density").make_optional().above(0.0).at_most(30000.0);
    s.quantity("E", Dimension::Pressure, "Young's modulus (all models but ideal_padding)").make_optional().above(0.0);
    s.number("nu", "Poisson's ratio; crushable foams [0, 0.3]").make_optional().at_least(0.0).below(0.5);
    s.quantity("yield_stress", Dimension::Pressure, "j2_plastic: initial yield stress (the seed's Sy)")
        .make_optional()
        .above(0.0);
    s.quantity("tangent_modulus", Dimension::Pressure, "j2_plastic: slope of the bilinear curve after yield, [0, E)")
        .make_optional()
        .at_least(0.0);
    s.numbers("foam_strain", "crushable_foam: volumetric strains 1 - V/V0 of the yield table, increasing from 0")
        .make_optional()
        .at_least(0.0)
        .below(1.0)
        .items(2, 32);
    s.quantities("foam_stress", Dimension::Pressure, "crushable_foam: yield stresses at foam_strain, non-decreasing")
        .make_optional()
        .above(0.0)
        .items(2, 32);
    s.quantity("tension_cutoff", Dimension::Pressure, "crushable_foam: largest principal tension").make_optional().at_least(0.0);
    s.quantity("crush_stress", Dimension::Pressure, "ideal_padding: constant crush stress sigma_c").make_optional().above(0.0);
    s.number("elastic_strain", "ideal_padding: strain at which crushing starts (E = sigma_c / it), (0, 0.1]")
        .make_optional()
        .above(0.0)
        .at_most(0.1);
    s.number("lockup_strain", "ideal_padding: volumetric strain at which it locks up, [0.3, 0.95]")
        .make_optional()
        .at_least(0.3)
        .at_most(0.95);
}

fe::Material material_of(const Values& t) {
    const std::string& preset = t.string("material");
    fe::Material m;
    if (preset != "custom") {
        try {
            m = fe::material_preset(preset);
        } catch (const Error& e) {
            throw t.error("material", e.what());
        }
    } else {
        m.name = "custom";
        if (!t.has("model"))
            throw t.error("material", "\"custom\" needs model = elastic, j2_plastic, crushable_foam or ideal_padding");
    }
    if (t.has("model")) m.kind = fe::material_kind_from_string(t.string("model"));
    if (t.has("rho")) m.density = t.number("rho");
    if (t.has("E")) m.youngs_modulus = t.number("E");
    if (t.has("nu")) m.poissons_ratio = t.number("nu");
    if (t.has("yield_stress")) m.yield_stress = t.number("yield_stress");
    if (t.has("tangent_modulus")) m.tangent_modulus = t.number("tangent_modulus");
    if (t.has("foam_strain")) m.foam_volumetric_strain = t.numbers("foam_strain");
    if (t.has("foam_stress")) m.foam_yield_stress = t.numbers("foam_stress");
    if (t.has("tension_cutoff")) m.tension_cutoff = t.number("tension_cutoff");
    if (t.has("crush_stress")) m.crush_stress = t.number("crush_stress");
    if (t.has("elastic_strain")) m.elastic_strain = t.number("elastic_strain");
    if (t.has("lockup_strain")) m.lockup_strain = t.number("lockup_strain");
    bool overridden = false;
    for (const char* k : {"model", "rho", "E", "nu", "yield_stress", "tangent_modulus", "foam_strain", "foam_stress",
                          "tension_cutoff", "crush_stress", "elastic_strain", "lockup_strain"})
        overridden = overridden || t.has(k);
    if (overridden && preset != "custom") m.name = preset + " (modified)";
    return m;
}

// The solver validates what the schema cannot (a tangent modulus below E, a foam table's order,
// an impact point inside the face, quarter symmetry with a central impact...). Its messages start
// with the dotted key "padding.layers[1].material.E: ..."; point them at the study file's line.
[[noreturn]] void rethrow_located(const Values& v, const Error& e) {
    const std::string what = e.what();
    const std::size_t colon = what.find(": ");
    if (colon == std::string::npos) throw v.error("study.kind", what);
    std::string key = what.substr(0, colon);
    const std::string problem = what.substr(colon + 2);
    // padding.layers[i].material.<field> -> the layer item's own key.
    const std::string layers = "padding.layers[";
    if (key.rfind(layers, 0) == 0) {
        const std::size_t close = key.find(']');
        const std::size_t index = std::stoul(key.substr(layers.size(), close - layers.size()));
        std::string field = key.substr(close + 2);
        if (field.rfind("material.", 0) == 0) field = field.substr(9);
        if (field.rfind("strain", 0) == 0) field = "foam_" + field;
        if (field.rfind("stress", 0) == 0) field = "foam_" + field;
        const std::size_t bracket = field.find('[');
        const std::string base = field.substr(0, bracket);
        const auto& items = v.tables("padding.layers");
        if (index < items.size()) {
            const Values& item = items[index];
            if (item.has(base)) throw item.error(base, bracket == std::string::npos ? problem : field + ": " + problem);
            throw item.error("material", field + " (from the preset): " + problem);
        }
    }
    // Array elements (headform.impact_point[0]) point at the array; the solver's velocity vector
    // is (tangential_velocity, 0, -velocity); a too-large mesh at the element size.
    std::string base = key.substr(0, key.find('['));
    if (base == "headform.velocity")
        base = key == "headform.velocity[0]" ? "headform.tangential_velocity" : "headform.velocity";
    if (base == "padding") base = "padding.element_size";
    static const Schema schema = head_impact_schema();
    if (schema.find(base) != nullptr) throw v.error(base, problem);
    throw v.error("study.kind", what);
}

struct Overlay {
    std::string name;
    fe::HeadImpactResult result;
};

core::Series series_of(const std::string& label, const core::TimeSeries& ts, double y_factor = 1.0,
                       core::LineStyle style = core::LineStyle::Solid, int color = -1) {
    core::Series s;
    s.label = label;
    s.x.reserve(ts.size());
    for (double t : ts.t) s.x.push_back(t * 1e3);
    for (double y : ts.y) s.y.push_back(y * y_factor);
    s.style = style;
    s.color = color;
    return s;
}

// Head velocity along the impact direction (positive toward the padding), as the seed plots it.
core::TimeSeries velocity_along_impact(const fe::HeadImpactSpec& spec, const fe::HeadImpactResult& r) {
    const auto& v0 = spec.headform.velocity;
    const double speed = std::sqrt(v0[0] * v0[0] + v0[1] * v0[1] + v0[2] * v0[2]);
    core::TimeSeries out = r.head_vz;
    out.name = "head_v_impact";
    for (std::size_t k = 0; k < out.size(); ++k)
        out.y[k] = (r.head_vx.y[k] * v0[0] + r.head_vy.y[k] * v0[1] + r.head_vz.y[k] * v0[2]) / speed;
    return out;
}

core::LineChart time_chart(const std::string& title, const std::string& y_label) {
    core::LineChart c;
    c.title = title;
    c.x_label = "time (ms)";
    c.y_label = y_label;
    return c;
}

nlohmann::json hic_json(const core::HicResult& h) {
    return {{"value", h.hic}, {"t1_s", h.t1}, {"t2_s", h.t2}, {"window_s", h.window()}};
}

nlohmann::json scalars_json(const fe::HeadImpactResult& r, double theory_crush) {
    return {{"hic", hic_json(r.hic)},
            {"hic36", hic_json(r.hic36)},
            {"hic15", hic_json(r.hic15)},
            {"peak_g", r.peak_g},
            {"max_crush_m", r.max_crush},
            {"max_crush_in", r.max_crush / in},
            {"theoretical_crush_eq_3_4_m", theory_crush},
            {"rebound_velocity_m_s", r.rebound_velocity},
            {"velocity_change_m_s", r.velocity_change},
            {"permanent_set_m", r.permanent_set},
            {"peak_contact_force_n", r.contact_force.max()},
            {"peak_contact_force_lbf", r.contact_force.max() / lbf},
            {"max_energy_error", r.max_energy_error},
            {"hourglass_share", r.hourglass_share},
            {"added_mass_kg", r.added_mass},
            {"cycles", r.cycles},
            {"elements", r.elements},
            {"head_density_kg_m3", r.head_density},
            {"head_peak_strain_energy_j", r.energy_head_internal.max()},
            {"nodes", r.nodes},
            {"simulated_time_s", r.end_time},
            {"wall_time_s", r.wall_time},
            {"warnings", r.warnings}};
}

// Theoretical crush of an ideal padding with the run's own velocity change and HIC (seed eq. 3.4),
// as the seed compares its Figure 3.8 with it.
double theoretical_crush(const fe::HeadImpactResult& r) {
    return r.hic.hic > 0.0 ? core::min_crush_ideal(r.velocity_change, r.hic.hic) : 0.0;
}

core::CsvTable histories_table(const fe::HeadImpactResult& r) {
    core::CsvTable t;
    const auto hs = r.histories();
    t.names.push_back("time");
    t.units.push_back("s");
    t.columns.push_back(hs.front()->t);
    for (const core::TimeSeries* h : hs) {
        t.names.push_back(h->name);
        t.units.push_back(h->unit);
        t.columns.push_back(h->y);
    }
    return t;
}

void write_charts(const HeadImpactInputs& inputs, const std::string& name, const fe::HeadImpactResult& r,
                  const std::vector<Overlay>& overlays, const std::vector<HeadImpactInputs>& overlay_inputs,
                  ResultDir& results) {
    const bool many = !overlays.empty();
    // Acceleration: filtered resultant, unfiltered in grey, the HIC window shaded.
    core::LineChart a = time_chart("Head resultant acceleration", "acceleration (g)");
    a.series.push_back(series_of(many ? name : "CFC " + fmt("%g", inputs.spec.output.cfc) + " resultant", r.head_a));
    if (!many) a.series.push_back(series_of("unfiltered", r.head_a_unfiltered, 1.0, core::LineStyle::Dotted, 7));
    for (const Overlay& o : overlays) a.series.push_back(series_of(o.name, o.result.head_a, 1.0, core::LineStyle::Dashed));
    a.bands.push_back({r.hic.t1 * 1e3, r.hic.t2 * 1e3, "HIC " + fmt("%.0f", r.hic.hic)});
    results.write_chart("acceleration", a);

    core::LineChart v = time_chart("Head velocity along the impact direction", "velocity (m/s)");
    v.y2 = core::SecondaryAxis{1.0 / ft, "velocity (ft/s)"};
    v.series.push_back(series_of(name, velocity_along_impact(inputs.spec, r)));
    for (std::size_t i = 0; i < overlays.size(); ++i)
        v.series.push_back(series_of(overlays[i].name, velocity_along_impact(overlay_inputs[i].spec, overlays[i].result),
                                     1.0, core::LineStyle::Dashed));
    results.write_chart("velocity", v);

    core::LineChart c = time_chart("Indentation (head depth below the undeformed face)", "indentation (m)");
    c.y2 = core::SecondaryAxis{1.0 / in, "indentation (in)"};
    c.series.push_back(series_of(name, r.crush));
    for (const Overlay& o : overlays) c.series.push_back(series_of(o.name, o.result.crush, 1.0, core::LineStyle::Dashed));
    results.write_chart("indentation", c);

    core::LineChart f;
    f.title = "Contact force versus indentation";
    f.x_label = "indentation (m)";
    f.y_label = "contact force (N)";
    f.y2 = core::SecondaryAxis{1.0 / lbf, "contact force (lbf)"};
    f.x2 = core::SecondaryAxis{1.0 / in, "indentation (in)"};
    auto fc = [](const std::string& label, const fe::HeadImpactResult& res, core::LineStyle style) {
        core::Series s;
        s.label = label;
        s.x = res.force_crush.crush;
        s.y = res.force_crush.force;
        s.style = style;
        return s;
    };
    f.series.push_back(fc(name, r, core::LineStyle::Solid));
    for (const Overlay& o : overlays) f.series.push_back(fc(o.name, o.result, core::LineStyle::Dashed));
    results.write_chart("force_indentation", f);

    core::LineChart e = time_chart("Energy balance", "energy (J)");
    e.series.push_back(series_of("kinetic", r.energy_kinetic));
    e.series.push_back(series_of("internal", r.energy_internal));
    e.series.push_back(series_of("plastic work", r.energy_plastic, 1.0, core::LineStyle::Dashed));
    e.series.push_back(series_of("hourglass", r.energy_hourglass, 1.0, core::LineStyle::Dotted));
    e.series.push_back(series_of("contact", r.energy_contact, 1.0, core::LineStyle::Dotted));
    core::TimeSeries total = r.energy_kinetic;
    total.name = "total";
    for (std::size_t k = 0; k < total.size(); ++k)
        total.y[k] += r.energy_internal.y[k] + r.energy_hourglass.y[k] + r.energy_contact.y[k];
    e.series.push_back(series_of("total (kinetic + internal + hourglass + contact)", total));
    results.write_chart("energy", e);
}

std::string row(const std::string& what, double value, const std::optional<double>& ref, const char* format,
                const std::string& unit) {
    std::string s = "| " + what + " | " + fmt(format, value) + " " + unit + " |";
    if (ref) {
        s += " " + fmt(format, *ref) + " " + unit + " | " + fmt("%+.1f", 100.0 * (value - *ref) / *ref) + "% |";
    } else {
        s += " | |";
    }
    return s + "\n";
}

std::string headform_text(const fe::HeadformSpec& h, const fe::HeadImpactResult& r) {
    switch (h.kind) {
        case fe::HeadformKind::RigidSphere: return "rigid sphere, radius " + fmt("%.4f", h.radius) + " m";
        case fe::HeadformKind::RigidEllipsoid: return "rigid ellipsoid";
        case fe::HeadformKind::FlatPlate: return "rigid flat plate";
        case fe::HeadformKind::DeformableSphere:
            return "deformable hex sphere, radius " + fmt("%.4f", h.radius) + " m, " + std::to_string(h.elements_radius) +
                   " elements from centre to surface, " + h.material.name + " (E " + fmt("%g", h.material.youngs_modulus) +
                   " Pa, nu " + fmt("%g", h.material.poissons_ratio) + "; density " + fmt("%.0f", r.head_density) +
                   " kg/m^3, set so that the mesh weighs the head mass), peak strain energy " +
                   fmt("%.3g", r.energy_head_internal.max()) + " J";
    }
    return "?";
}

std::string report_markdown(const StudyFile& study, const HeadImpactInputs& inputs, const fe::HeadImpactResult& r,
                            const std::vector<Overlay>& overlays, const std::vector<HeadImpactInputs>& overlay_inputs) {
    const fe::HeadImpactSpec& s = inputs.spec;
    const auto& v0 = s.headform.velocity;
    const double speed = std::sqrt(v0[0] * v0[0] + v0[1] * v0[1] + v0[2] * v0[2]);
    double thickness = 0.0;
    for (const auto& l : s.padding.layers) thickness += l.thickness;
    const double theory = theoretical_crush(r);
    const bool pass = r.hic.hic <= inputs.hic_limit;

    std::string md = "# " + study.name + ": head impact onto padding\n\n";
    if (!study.description.empty()) md += study.description + "\n\n";
    md += "Study kind `head_impact`, from `" + study.file + "`: explicit nonlinear FE (fe_head), " +
          std::to_string(r.elements) + " hexahedra, " + std::to_string(r.nodes) + " nodes" +
          (s.padding.quarter_symmetry ? " (a quarter of the block, symmetry planes x = 0 and y = 0)" : "") + ", " +
          std::to_string(r.cycles) + " cycles in " + fmt("%.2f", r.wall_time) + " s of wall time.\n\n";
    md += "## Set-up\n\n";
    md += "- Headform: " + headform_text(s.headform, r) + ", mass " + fmt("%.3f", s.headform.mass) + " kg, impact speed " +
          fmt("%.3f", speed) + " m/s (" + fmt("%.1f", speed / ft) + " ft/s).\n";
    md += "- Padding: " + fmt("%.3f", s.padding.length) + " x " + fmt("%.3f", s.padding.width) + " m, " +
          fmt("%.4f", thickness) + " m (" + fmt("%.2f", thickness / in) + " in) thick, " +
          (s.padding.rigid_backing ? "rigid backing" : "free back face") + ", " +
          (s.padding.edges == fe::EdgeCondition::Fixed ? "fixed" : "free") + " edges.\n";
    for (std::size_t i = 0; i < s.padding.layers.size(); ++i) {
        const auto& l = s.padding.layers[i];
        const auto& m = l.material;
        md += "  - layer " + std::to_string(i + 1) + ": " + fmt("%.4f", l.thickness) + " m of " + m.name + " (" +
              std::string(fe::to_string(m.kind)) + ", rho " + fmt("%g", m.density) + " kg/m^3";
        if (m.kind != fe::MaterialKind::IdealPadding)
            md += ", E " + fmt("%g", m.youngs_modulus) + " Pa, nu " + fmt("%g", m.poissons_ratio);
        if (m.kind == fe::MaterialKind::J2Plastic) md += ", Sy " + fmt("%g", m.yield_stress) + " Pa";
        if (m.kind == fe::MaterialKind::IdealPadding) md += ", crush stress " + fmt("%g", m.crush_stress) + " Pa";
        md += ")\n";
    }
    md += "\n## Results\n\n";
    md += std::string("**HIC ") + fmt("%.0f", r.hic.hic) + "** (" + inputs.occupant + " limit " +
          fmt("%.0f", inputs.hic_limit) + ": " + (pass ? "pass" : "**FAIL**") + "), window " +
          fmt("%.1f", r.hic.t1 * 1e3) + " to " + fmt("%.1f", r.hic.t2 * 1e3) + " ms; HIC36 " + fmt("%.0f", r.hic36.hic) +
          ", HIC15 " + fmt("%.0f", r.hic15.hic) + ". Acceleration after CFC " + fmt("%g", s.output.cfc) +
          (s.output.cfc > 0 ? "" : " (unfiltered)") + ".\n\n";
    const auto& ref = inputs.reference;
    md += "| quantity | crushpad | " + (ref.source.empty() ? std::string("reference") : ref.source) + " | difference |\n";
    md += "|---|---|---|---|\n";
    md += row("HIC", r.hic.hic, ref.hic, "%.0f", "");
    md += row("peak acceleration", r.peak_g, ref.peak_g, "%.1f", "g");
    md += row("max crush (indentation)", r.max_crush, ref.max_crush, "%.4f", "m");
    md += row("rebound velocity", r.rebound_velocity, ref.rebound_velocity, "%.2f", "m/s");
    md += row("velocity change", r.velocity_change, ref.delta_v, "%.2f", "m/s");
    md += row("permanent set", r.permanent_set, ref.permanent_set, "%.4f", "m");
    md += row("peak contact force", r.contact_force.max() / lbf, std::nullopt, "%.0f", "lbf");
    md += "\n";
    md += "Theoretical crush of an ideal padding with this run's velocity change and HIC (seed eq. 3.4, "
          "dx = dv^(8/3) [1 / (8 HIC^2 g^5)]^(1/3)): **" + fmt("%.4f", theory) + " m** against the computed " +
          fmt("%.4f", r.max_crush) + " m (" + fmt("%+.1f", theory > 0 ? 100.0 * (r.max_crush - theory) / theory : 0.0) +
          "%). An ideal padding holds a constant force from the first millimetre; a padding that builds up its "
          "force elastically, or whose force rises as it crushes, needs a different depth for the same HIC, and "
          "a head that rebounds has dv above the impact speed.\n\n";
    md += "Numerical health: energy balance error at most " + fmt("%.2f", 100.0 * r.max_energy_error) + "%, " +
          (s.solver.element == fe::ElementFormulation::SelectiveReduced
               ? std::string("selective-reduced hexahedra (fully integrated: no hourglass modes, solver.hourglass_* ignored)")
               : "hourglass energy " + fmt("%.2f", 100.0 * r.hourglass_share) + "% of the internal energy at the end") +
          (s.solver.mass_scaling_time_step > 0.0
               ? "; mass scaling to " + fmt("%.3g", s.solver.mass_scaling_time_step * 1e6) + " us added " +
                     fmt("%.3g", r.added_mass * 1e3) + " g (" + fmt("%.2f", 100.0 * r.added_mass / s.headform.mass) +
                     "% of the head mass)"
               : std::string()) +
          ".\n\n";
    if (!r.warnings.empty()) {
        md += "**Warnings**\n\n";
        for (const auto& w : r.warnings) md += "- " + w + "\n";
        md += "\n";
    }
    if (!overlays.empty()) {
        md += "Compared on the charts (dashed):\n\n| study | HIC | peak (g) | max crush (m) | rebound (m/s) | dv (m/s) |\n"
              "|---|---|---|---|---|---|\n";
        md += "| " + study.name + " | " + fmt("%.0f", r.hic.hic) + " | " + fmt("%.1f", r.peak_g) + " | " +
              fmt("%.4f", r.max_crush) + " | " + fmt("%.2f", r.rebound_velocity) + " | " + fmt("%.2f", r.velocity_change) + " |\n";
        for (const Overlay& o : overlays)
            md += "| " + o.name + " | " + fmt("%.0f", o.result.hic.hic) + " | " + fmt("%.1f", o.result.peak_g) + " | " +
                  fmt("%.4f", o.result.max_crush) + " | " + fmt("%.2f", o.result.rebound_velocity) + " | " +
                  fmt("%.2f", o.result.velocity_change) + " |\n";
        md += "\n";
        (void)overlay_inputs;
    }
    md += "## Charts\n\n";
    md += "![Head resultant acceleration](acceleration.png)\n\n";
    md += "![Head velocity](velocity.png)\n\n";
    md += "![Indentation](indentation.png)\n\n";
    md += "![Contact force versus indentation](force_indentation.png)\n\n";
    md += "![Energy balance](energy.png)\n\n";
    md += "Vector versions: the same names with .svg. Data: [histories.csv](histories.csv) (every channel at " +
          fmt("%g", s.output.rate) + " Hz), [force_indentation.csv](force_indentation.csv); inputs and numbers: "
          "[summary.json](summary.json).\n";
    return md;
}

fe::HeadImpactResult run_one(const HeadImpactInputs& inputs) { return fe::run_head_impact(inputs.spec); }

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
    const fe::HeadImpactResult r = run_one(inputs);
    std::vector<Overlay> overlays;
    for (std::size_t i = 0; i < overlay_inputs.size(); ++i) {
        progress(0.5 * static_cast<double>(i + 1) / static_cast<double>(overlay_inputs.size() + 1),
                 "running " + overlay_names[i]);
        overlays.push_back({overlay_names[i], run_one(overlay_inputs[i])});
    }
    progress(0.6, "writing histories and charts");
    results.write_csv("histories.csv", histories_table(r));
    core::CsvTable fc;
    fc.names = {"crush", "force", "force_lbf"};
    fc.units = {"m", "N", "lbf"};
    fc.columns = {r.force_crush.crush, r.force_crush.force, {}};
    for (double f : r.force_crush.force) fc.columns[2].push_back(f / lbf);
    results.write_csv("force_indentation.csv", fc);
    write_charts(inputs, study.name, r, overlays, overlay_inputs, results);

    const double theory = theoretical_crush(r);
    const bool pass = r.hic.hic <= inputs.hic_limit;
    nlohmann::json checks = nlohmann::json::array();
    checks.push_back({{"criterion", "HIC"},
                      {"occupant", inputs.occupant},
                      {"value", r.hic.hic},
                      {"limit", inputs.hic_limit},
                      {"pass", pass},
                      {"margin", 1.0 - r.hic.hic / inputs.hic_limit}});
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
        compared.push_back({{"study", o.name}, {"outputs", scalars_json(o.result, theoretical_crush(o.result))}});

    progress(0.9, "writing report.md and summary.json");
    results.write_text("report.md", report_markdown(study, inputs, r, overlays, overlay_inputs));
    write_summary(study, results, {
        {"inputs", study.values.to_json()},
        {"outputs", scalars_json(r, theory)},
        {"reference", reference},
        {"compared", compared},
        {"checks", checks},
        {"pass", pass},
    });
    progress(1.0, "done");

    StudyOutcome outcome;
    outcome.pass = pass;
    outcome.lines.push_back("HIC " + fmt("%.0f", r.hic.hic) + " (limit " + fmt("%.0f", inputs.hic_limit) + ", " +
                            (pass ? "pass" : "FAIL") + "), HIC15 " + fmt("%.0f", r.hic15.hic) + ", peak " +
                            fmt("%.1f", r.peak_g) + " g");
    outcome.lines.push_back("max crush " + fmt("%.4f", r.max_crush) + " m (" + fmt("%.2f", r.max_crush / in) +
                            " in; eq. 3.4 with this dv and HIC: " + fmt("%.4f", theory) + " m), rebound " +
                            fmt("%.2f", r.rebound_velocity) + " m/s, dv " + fmt("%.2f", r.velocity_change) + " m/s");
    for (const Overlay& o : overlays)
        outcome.lines.push_back("compared " + o.name + ": HIC " + fmt("%.0f", o.result.hic.hic) + ", max crush " +
                                fmt("%.4f", o.result.max_crush) + " m");
    for (const auto& w : r.warnings) outcome.lines.push_back("warning: " + w);
    return outcome;
}

}  // namespace

Schema head_impact_schema() {
    Schema s;
    // Headform.
    s.string("headform.kind",
             "rigid_sphere, rigid_ellipsoid, flat_plate (a rigid impactor wider than the block) or deformable_sphere "
             "(a ball of hexahedra in node-to-surface contact with the padding, as the seed modelled its head)")
        .default_text("rigid_sphere")
        .one_of({"rigid_sphere", "rigid_ellipsoid", "flat_plate", "deformable_sphere"});
    s.quantity("headform.mass", Dimension::Mass, "head mass (Hybrid II 50th head: 4.54 kg, 49 CFR 572 subpart B)")
        .default_text("4.54 kg")
        .above(0.0)
        .at_most(1000.0);
    s.quantity("headform.radius", Dimension::Length,
               "rigid_sphere and deformable_sphere radius (default: an estimate of the Hybrid II forehead curvature; the "
               "seed gives none)")
        .default_text("0.0825 m")
        .above(0.0)
        .at_most(10.0);
    s.quantities("headform.semi_axes", Dimension::Length, "rigid_ellipsoid semi-axes along x, y, z")
        .default_texts({"0.0825 m", "0.0825 m", "0.0825 m"})
        .above(0.0)
        .items(3, 3);
    s.integer("headform.elements_radius",
              "deformable_sphere: elements from the centre to the surface (an inner cube and mapped shells)")
        .default_value(6)
        .at_least(2)
        .at_most(40);
    s.string("headform.material",
             "deformable_sphere: material preset of the head (seed_head: the seed's E 6.5 GPa, nu 0.22); its density "
             "is replaced by the one that makes the meshed ball weigh headform.mass")
        .default_text("seed_head")
        .one_of({"seed_head", "steel", "seed_rigid_foam", "seed_ideal_padding"});
    s.quantity("headform.E", Dimension::Pressure, "deformable_sphere: Young's modulus, overriding the preset's")
        .make_optional()
        .above(0.0);
    s.number("headform.nu", "deformable_sphere: Poisson's ratio, overriding the preset's").make_optional().at_least(0.0).below(0.5);
    s.quantity("headform.velocity", Dimension::Velocity, "impact speed normal to the padding face (toward it)")
        .default_text("36 ft/s")
        .above(0.0)
        .at_most(100.0);
    s.quantity("headform.tangential_velocity", Dimension::Velocity, "velocity along the face (x), for oblique impacts")
        .default_text("0 m/s")
        .at_least(-100.0)
        .at_most(100.0);
    s.quantities("headform.impact_point", Dimension::Length, "x, y of the first contact on the face (0, 0: its centre)")
        .default_texts({"0 m", "0 m"})
        .items(2, 2);
    // Padding.
    s.quantity("padding.length", Dimension::Length, "block length (x)").default_text("0.3 m").above(0.0).at_most(10.0);
    s.quantity("padding.width", Dimension::Length, "block width (y)").default_text("0.3 m").above(0.0).at_most(10.0);
    s.quantity("padding.element_size", Dimension::Length, "element edge used where a count is 0")
        .default_text("10 mm")
        .above(0.0)
        .at_most(1.0);
    s.integer("padding.elements_length", "elements over the length (0: from element_size)").default_value(0).at_least(0).at_most(2000);
    s.integer("padding.elements_width", "elements over the width (0: from element_size)").default_value(0).at_least(0).at_most(2000);
    s.number("padding.grading", "largest over smallest in-plane element, the smallest at the impact point, [1, 50]")
        .default_value(1.0)
        .at_least(1.0)
        .at_most(50.0);
    s.boolean("padding.rigid_backing", "back face fixed (the seed's rigid backing)").default_value(true);
    s.string("padding.edges", "lateral faces free or fixed").default_text("free").one_of({"free", "fixed"});
    s.boolean("padding.quarter_symmetry", "model a quarter with symmetry planes (central normal impact only)")
        .default_value(false);
    Schema layer;
    layer.quantity("thickness", Dimension::Length, "layer thickness").above(0.0).at_most(2.0);
    layer.integer("elements", "elements through the layer (0: from padding.element_size)").default_value(0).at_least(0).at_most(1000);
    material_keys(layer);
    s.tables("padding.layers", std::move(layer), "the layers, backing first, impact face last, one [[padding.layers]] each")
        .default_toml("[{thickness = \"0.15 m\", material = \"seed_rigid_foam\"}]")
        .items(1, 16);
    // Solver.
    s.quantity("solver.end_time", Dimension::Time, "simulated time at most").default_text("50 ms").above(0.0).at_most(1.0);
    s.quantity("solver.stop_after_separation", Dimension::Time, "stop this long after the head leaves the padding (0: run to end_time)")
        .default_text("2 ms")
        .at_least(0.0)
        .at_most(1.0);
    s.number("solver.time_step_safety", "fraction of the stable time step taken, (0, 1]").default_value(0.9).above(0.0).at_most(1.0);
    s.string("solver.element",
             "hexahedron: one_point (Flanagan-Belytschko hourglass control) or selective_reduced (2 x 2 x 2 points, "
             "mean-dilatation volumetric part: no hourglass modes, the hourglass keys are ignored, about 3 x the cost)")
        .default_text("one_point")
        .one_of({"one_point", "selective_reduced"});
    s.string("solver.hourglass_form", "Flanagan-Belytschko hourglass control: stiffness or viscous")
        .default_text("stiffness")
        .one_of({"stiffness", "viscous"});
    s.number("solver.hourglass_coefficient", "hourglass coefficient, [0, 0.5]").default_value(0.1).at_least(0.0).at_most(0.5);
    s.number("solver.bulk_viscosity_linear", "linear bulk viscosity coefficient, [0, 1]").default_value(0.06).at_least(0.0).at_most(1.0);
    s.number("solver.bulk_viscosity_quadratic", "quadratic bulk viscosity coefficient, [0, 4]")
        .default_value(1.5)
        .at_least(0.0)
        .at_most(4.0);
    s.number("solver.penalty_scale", "contact penalty stiffness over the faces' stiffness, (0, 10]")
        .default_value(1.0)
        .above(0.0)
        .at_most(10.0);
    s.number("solver.friction", "Coulomb friction coefficient head-padding, [0, 1]").default_value(0.0).at_least(0.0).at_most(1.0);
    s.quantity("solver.min_time_step", Dimension::Time, "a time step below this stops the run with an error")
        .default_text("1e-9 s")
        .above(0.0)
        .at_most(1e-3);
    s.quantity("solver.mass_scaling_time_step", Dimension::Time,
               "selective mass scaling: crushed elements get just enough added mass to keep this step "
               "(reported; a warning above 2% of the head mass); 0 s: off")
        .default_text("0 s")
        .at_least(0.0)
        .at_most(1e-3);
    // Output.
    s.quantity("output.rate", Dimension::Frequency, "sampling rate of the histories (at least 3.3 x the CFC)")
        .default_text("10 kHz")
        .at_least(1000.0)
        .at_most(1e7);
    s.number("output.cfc", "CFC class of the acceleration channels before HIC (SAE J211; 0: unfiltered)")
        .default_value(1000.0)
        .at_least(0.0)
        .at_most(10000.0);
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
    fe::HeadImpactSpec& s = in.spec;
    fe::HeadformSpec& h = s.headform;
    h.kind = fe::headform_kind_from_string(v.string("headform.kind"));
    h.mass = v.number("headform.mass");
    h.radius = v.number("headform.radius");
    const auto& axes = v.numbers("headform.semi_axes");
    std::copy(axes.begin(), axes.end(), h.semi_axes.begin());
    h.velocity = {v.number("headform.tangential_velocity"), 0.0, -v.number("headform.velocity")};
    const auto& point = v.numbers("headform.impact_point");
    h.impact_point = {point[0], point[1]};
    h.elements_radius = static_cast<int>(v.integer("headform.elements_radius"));
    h.material = fe::material_preset(v.string("headform.material"));
    if (v.has("headform.E") || v.has("headform.nu")) h.material.name += " (modified)";
    if (v.has("headform.E")) h.material.youngs_modulus = v.number("headform.E");
    if (v.has("headform.nu")) h.material.poissons_ratio = v.number("headform.nu");

    fe::PaddingSpec& p = s.padding;
    p.length = v.number("padding.length");
    p.width = v.number("padding.width");
    p.element_size = v.number("padding.element_size");
    p.elements_length = static_cast<int>(v.integer("padding.elements_length"));
    p.elements_width = static_cast<int>(v.integer("padding.elements_width"));
    p.grading = v.number("padding.grading");
    p.rigid_backing = v.boolean("padding.rigid_backing");
    p.edges = fe::edge_condition_from_string(v.string("padding.edges"));
    p.quarter_symmetry = v.boolean("padding.quarter_symmetry");
    p.layers.clear();
    for (const Values& t : v.tables("padding.layers")) {
        fe::PaddingLayer layer;
        layer.thickness = t.number("thickness");
        layer.elements = static_cast<int>(t.integer("elements"));
        layer.material = material_of(t);
        p.layers.push_back(std::move(layer));
    }

    fe::SolverSpec& sv = s.solver;
    sv.end_time = v.number("solver.end_time");
    sv.stop_after_separation = v.number("solver.stop_after_separation");
    sv.time_step_safety = v.number("solver.time_step_safety");
    sv.element = fe::element_formulation_from_string(v.string("solver.element"));
    sv.hourglass_form = fe::hourglass_form_from_string(v.string("solver.hourglass_form"));
    sv.hourglass_coefficient = v.number("solver.hourglass_coefficient");
    sv.bulk_viscosity_linear = v.number("solver.bulk_viscosity_linear");
    sv.bulk_viscosity_quadratic = v.number("solver.bulk_viscosity_quadratic");
    sv.penalty_scale = v.number("solver.penalty_scale");
    sv.friction = v.number("solver.friction");
    sv.min_time_step = v.number("solver.min_time_step");
    sv.mass_scaling_time_step = v.number("solver.mass_scaling_time_step");
    s.output.rate = v.number("output.rate");
    s.output.cfc = v.number("output.cfc");
    if (s.output.cfc > 0.0 && s.output.rate < 3.3 * s.output.cfc)
        throw v.error("output.rate", fmt("%g", s.output.rate) + " Hz is too slow for CFC " + fmt("%g", s.output.cfc) +
                                         "; sample at least 3.3 x the CFC (" + fmt("%g", 3.3 * s.output.cfc) + " Hz)");

    in.occupant = v.string("report.occupant");
    in.hic_limit = core::injury_limits(in.occupant == "child" ? core::Occupant::Child3yo : core::Occupant::Adult50th).hic;
    auto opt = [&](const char* key) { return v.has(key) ? std::optional<double>(v.number(key)) : std::nullopt; };
    in.reference.source = v.string("reference.source");
    in.reference.hic = opt("reference.hic");
    in.reference.peak_g = opt("reference.peak_g");
    in.reference.max_crush = opt("reference.max_crush");
    in.reference.rebound_velocity = opt("reference.rebound_velocity");
    in.reference.delta_v = opt("reference.delta_v");
    in.reference.permanent_set = opt("reference.permanent_set");
    in.compare = v.strings("compare.studies");

    try {
        fe::validate(s);
    } catch (const Error& e) {
        rethrow_located(v, e);
    }
    return in;
}

StudyKind head_impact_kind() {
    return {"head_impact",
            "A headform striking padding on a rigid backing, by explicit nonlinear FE (fe_head): head acceleration, "
            "HIC (unlimited, HIC36, HIC15), crush, rebound, energies; the theoretical crush of seed eq. 3.4 beside the "
            "computed one. Writes histories.csv, force_indentation.csv, acceleration/velocity/indentation/"
            "force_indentation/energy .svg/.png, summary.json and report.md.",
            head_impact_schema(), [](const StudyFile& study) { head_impact_inputs(study.values); }, run_head_impact};
}

}  // namespace crushpad::studies
