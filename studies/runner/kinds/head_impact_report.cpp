#include "studies/runner/kinds/head_impact_report.hpp"

#include <cmath>
#include <optional>

#include "core/criteria.hpp"
#include "core/chart_series.hpp"
#include "core/crush.hpp"
#include "studies/runner/kinds/us_units.hpp"
#include "studies/runner/results/summary.hpp"

namespace crushpad::studies {
namespace {

using namespace us_units;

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
    return core::line_chart(title, "time (ms)", y_label);
}

nlohmann::json hic_json(const core::HicResult& h) {
    return {{"value", h.hic}, {"t1_s", h.t1}, {"t2_s", h.t2}, {"window_s", h.window()}};
}

}  // namespace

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

double theoretical_crush(const fe::HeadImpactResult& r) {
    return r.hic.hic > 0.0 ? core::min_crush_ideal(r.velocity_change, r.hic.hic) : 0.0;
}

core::CsvTable force_crush_table(const fe::HeadImpactResult& r) {
    core::CsvTable fc;
    fc.names = {"crush", "force", "force_lbf"};
    fc.units = {"m", "N", "lbf"};
    fc.columns = {r.force_crush.crush, r.force_crush.force, {}};
    for (double f : r.force_crush.force) fc.columns[2].push_back(f / lbf);
    return fc;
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
    a.series.push_back(core::series_of(many ? name : "CFC " + fmt("%g", inputs.spec.output.cfc) + " resultant", r.head_a));
    if (!many) a.series.push_back(core::series_of("unfiltered", r.head_a_unfiltered, 1e3, 1.0, core::LineStyle::Dotted, 7));
    for (const Overlay& o : overlays) a.series.push_back(core::series_of(o.name, o.result.head_a, 1e3, 1.0, core::LineStyle::Dashed));
    a.bands.push_back({r.hic.t1 * 1e3, r.hic.t2 * 1e3, "HIC " + fmt("%.0f", r.hic.hic)});
    results.write_chart("acceleration", a);

    core::LineChart v = time_chart("Head velocity along the impact direction", "velocity (m/s)");
    v.y2 = core::SecondaryAxis{1.0 / ft, "velocity (ft/s)"};
    v.series.push_back(core::series_of(name, velocity_along_impact(inputs.spec, r)));
    for (std::size_t i = 0; i < overlays.size(); ++i)
        v.series.push_back(core::series_of(overlays[i].name, velocity_along_impact(overlay_inputs[i].spec, overlays[i].result),
                                     1e3, 1.0, core::LineStyle::Dashed));
    results.write_chart("velocity", v);

    core::LineChart c = time_chart("Indentation (head depth below the undeformed face)", "indentation (m)");
    c.y2 = core::SecondaryAxis{1.0 / in, "indentation (in)"};
    c.series.push_back(core::series_of(name, r.crush));
    for (const Overlay& o : overlays) c.series.push_back(core::series_of(o.name, o.result.crush, 1e3, 1.0, core::LineStyle::Dashed));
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
    e.series.push_back(core::series_of("kinetic", r.energy_kinetic));
    e.series.push_back(core::series_of("internal", r.energy_internal));
    e.series.push_back(core::series_of("plastic work", r.energy_plastic, 1e3, 1.0, core::LineStyle::Dashed));
    e.series.push_back(core::series_of("hourglass", r.energy_hourglass, 1e3, 1.0, core::LineStyle::Dotted));
    e.series.push_back(core::series_of("contact", r.energy_contact, 1e3, 1.0, core::LineStyle::Dotted));
    core::TimeSeries total = r.energy_kinetic;
    total.name = "total";
    for (std::size_t k = 0; k < total.size(); ++k)
        total.y[k] += r.energy_internal.y[k] + r.energy_hourglass.y[k] + r.energy_contact.y[k];
    e.series.push_back(core::series_of("total (kinetic + internal + hourglass + contact)", total));
    results.write_chart("energy", e);
}

namespace {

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

}  // namespace

std::string report_markdown(const StudyFile& study, const HeadImpactInputs& inputs, const fe::HeadImpactResult& r,
                            const std::vector<Overlay>& overlays, const std::vector<HeadImpactInputs>& overlay_inputs) {
    const fe::HeadImpactSpec& s = inputs.spec;
    const auto& v0 = s.headform.velocity;
    const double speed = std::sqrt(v0[0] * v0[0] + v0[1] * v0[1] + v0[2] * v0[2]);
    double thickness = 0.0;
    for (const auto& l : s.padding.layers) thickness += l.thickness;
    const double theory = theoretical_crush(r);
    const core::InjuryLimits limits = core::injury_limits(inputs.occupant);
    const bool pass = r.hic.hic <= limits.hic;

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
    if (!r.quality.valid) {
        md += "**Verdict: INVALID.** This run is not a result:\n\n";
        for (const std::string& reason : r.quality.reasons) md += "- " + reason + "\n";
        md += "\nIts numbers below are shown for diagnosis only: they are set by what is named above, not by the "
              "padding, and no verdict on the padding follows from them.\n\n";
        md += "HIC (not a result) " + fmt("%.0f", r.hic.hic) + ", window " + fmt("%.1f", r.hic.t1 * 1e3) + " to " +
              fmt("%.1f", r.hic.t2 * 1e3) + " ms; HIC36 " + fmt("%.0f", r.hic36.hic) + ", HIC15 " + fmt("%.0f", r.hic15.hic) + ".\n\n";
    } else {
        md += std::string("**Verdict: ") + (pass ? "PASS" : "FAIL") + ".** **HIC " + fmt("%.0f", r.hic.hic) + "** (" +
              (inputs.occupant == core::Occupant::Child3yo ? "child" : "adult") + " limit " + fmt("%.0f", limits.hic) + "), window " +
              fmt("%.1f", r.hic.t1 * 1e3) + " to " + fmt("%.1f", r.hic.t2 * 1e3) + " ms; HIC36 " + fmt("%.0f", r.hic36.hic) +
              ", HIC15 " + fmt("%.0f", r.hic15.hic) + ". Acceleration after CFC " + fmt("%g", s.output.cfc) +
              (s.output.cfc > 0 ? "" : " (unfiltered)") + ". The run is valid: no bottoming out, hourglass energy, energy "
              "error and added mass within their limits, and the impact over by the end time.\n\n";
    }
    const auto& ref = inputs.reference;
    md += "| quantity | crushpad | " + (ref.source.empty() ? std::string("reference") : ref.source) + " | difference |\n";
    md += "|---|---|---|---|\n";
    md += row(r.quality.valid ? "HIC" : "HIC (not a result)", r.hic.hic, ref.hic, "%.0f", "");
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
           : s.solver.element == fe::ElementFormulation::FullyIntegrated
               ? std::string("fully integrated hexahedra without mean dilatation (C3D8: no hourglass modes, "
                             "solver.hourglass_* ignored; it locks as nu -> 0.5, so its crush is too small)")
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
        md += "Compared on the charts (dashed):\n\n| study | HIC | peak (g) | max crush (m) | rebound (m/s) | dv (m/s) | run |\n"
              "|---|---|---|---|---|---|---|\n";
        auto line = [&](const std::string& name, const fe::HeadImpactResult& x) {
            return "| " + name + " | " + fmt("%.0f", x.hic.hic) + (x.quality.valid ? "" : " (not a result)") + " | " +
                   fmt("%.1f", x.peak_g) + " | " + fmt("%.4f", x.max_crush) + " | " + fmt("%.2f", x.rebound_velocity) + " | " +
                   fmt("%.2f", x.velocity_change) + " | " + (x.quality.valid ? "valid" : "**INVALID**: " + x.quality.reasons.front()) +
                   " |\n";
        };
        md += line(study.name, r);
        for (const Overlay& o : overlays) md += line(o.name, o.result);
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

}  // namespace crushpad::studies
