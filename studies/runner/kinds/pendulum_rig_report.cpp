// Study kind `pendulum_rig`: report.md, the data files and the charts of a run.
#include <algorithm>
#include <cmath>

#include "core/crush.hpp"
#include "core/units.hpp"
#include "structures/charts.hpp"
#include "studies/runner/kinds/kind_pendulum_rig.hpp"
#include "studies/runner/kinds/limit_checks.hpp"
#include "studies/runner/kinds/us_units.hpp"
#include "studies/runner/results/summary.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies {
namespace {

namespace st = crushpad::structures;
using namespace us_units;
constexpr double ksi = 1e3 * lbf / (in * in);
constexpr double measured_top_rate = 4.75 * in;  // m/s, the faster of the seed's two shock tests (4.4)

std::string yes_no(bool b) { return b ? "Yes" : "No"; }

std::string law_text(const RigStudyInputs& inputs) {
    const st::DampingLaw& d = inputs.rig.damping;
    if (inputs.shock_law == "constant") return "constant " + fmt("%.3g", d.coefficient / st::lbf_s_per_in(1.0)) + " lbf s/in per shock";
    if (inputs.shock_law == "power_law")
        return "power law through the seed's two measured points (4.4: 26.62 lbf s/in at 1.3 in/s, 13.05 at 4.75 in/s), c = 26.62 (v / 1.3 in/s)^-" +
               fmt("%.3f", d.exponent) + " above 1.3 in/s, held below";
    return "exponential through the seed's two measured points (4.4) above a floor of " + fmt("%.3g", d.floor / st::lbf_s_per_in(1.0)) +
           " lbf s/in [EST: the data cannot fix it]";
}

std::string section_text(const st::Section& s) {
    return fmt("A %.3f in^2", s.area / (in * in)) + fmt(", I %.3f in^4", s.second_moment / std::pow(in, 4)) +
           fmt(", S %.3f in^3", s.elastic_modulus / std::pow(in, 3)) + fmt(", %.2f in deep", s.depth / in);
}

}  // namespace

std::vector<std::string> rig_warnings(const RigStudyInputs& inputs, const st::PendulumRigResult& r) {
    std::vector<std::string> w;
    if (inputs.shock_law != "constant" && r.max_damper_rate > 1.5 * measured_top_rate)
        w.push_back("the shocks stroke at up to " + fmt("%.0f", r.max_damper_rate / in) + " in/s, " +
                    fmt("%.0f", r.max_damper_rate / measured_top_rate) +
                    " times the fastest rate the seed measured (4.75 in/s, 4.4): the shock law is extrapolated there");
    return w;
}

void write_rig_data(const RigStudyResult& res, ResultDir& results) {
    const st::PendulumRigResult& r = res.rig;
    core::CsvTable h;
    h.names = {"time", "rotation", "stroke", "stroke_in", "damper_force", "damper_force_lbf", "max_stress_along_beam", "kinetic_energy"};
    h.units = {"s", "rad", "m", "in", "N", "lbf", "Pa", "J"};
    h.columns = {r.rotation.t, r.rotation.y, r.stroke.y, {}, r.damper_force.y, {}, r.max_stress_along_beam.y, r.kinetic_energy.y};
    for (double x : r.stroke.y) h.columns[3].push_back(x / in);
    for (double f : r.damper_force.y) h.columns[5].push_back(f / lbf);
    results.write_csv("histories.csv", h);
    core::CsvTable e;
    e.names = {"position", "position_ft", "stress", "stress_mpa"};
    e.units = {"m", "ft", "Pa", "MPa"};
    e.columns = {r.envelope_position, {}, r.envelope_stress, {}};
    for (double x : r.envelope_position) e.columns[1].push_back(x / ft);
    for (double s : r.envelope_stress) e.columns[3].push_back(s / 1e6);
    results.write_csv("stress_along_beam.csv", e);
    for (const auto& [name, chart] : st::rig_charts(r, "Striking pendulum")) results.write_chart(name, chart);
    if (res.table41.empty()) return;
    core::CsvTable t;
    t.names = {"row", "seed_yield", "yields", "seed_shock_fail", "rigid_shock_fails", "stress", "yield_stress", "rigid_stroke", "beam_stroke", "inertia"};
    t.units = {"", "", "", "", "", "Pa", "Pa", "m", "m", "kg*m^2"};
    t.columns.resize(t.names.size());
    for (std::size_t i = 0; i < res.table41.size(); ++i) {
        const st::Table41Row& row = res.table41[i];
        const std::vector<double> v = {double(i + 1), double(row.seed_yield), double(row.result.yields), double(row.seed_shock_fail),
                                       double(row.result.rigid_shock_fails), row.result.max_combined_stress, row.result.yield_stress,
                                       row.result.rigid_max_stroke, row.result.max_stroke, row.result.inertia_about_hinge};
        for (std::size_t k = 0; k < v.size(); ++k) t.columns[k].push_back(v[k]);
    }
    results.write_csv("table41.csv", t);
    const auto [name, chart] = st::table41_chart(res.table41);
    results.write_chart(name, chart);
}

std::string rig_report_markdown(const StudyFile& study, const RigStudyInputs& inputs, const RigStudyResult& res) {
    const st::PendulumRigInput& p = inputs.rig;
    const st::PendulumRigResult& r = res.rig;
    std::string md = "# " + study.name + ": the pendulum head-strike rig (seed chapter 4)\n\n";
    if (!study.description.empty()) md += study.description + "\n\n";
    md += "Study kind `pendulum_rig`, from `" + study.file + "`, " + fmt("%.2f", res.wall_time) + " s of wall time (rig run " +
          fmt("%.2f", res.rig_time) + " s, Table 4.1 and its reruns " + fmt("%.2f", res.table41_time) + " s).\n\n";
    md += "## Verdict of the rig run: " + (res.verdict == core::Verdict::Pass ? std::string("PASS") : "**" + core::to_string(res.verdict) + "**") + "\n\n";
    if (!res.quality.valid) {
        md += "This run is not a result:\n\n";
        for (const std::string& why : res.quality.reasons) md += "- " + why + "\n";
        md += "\nIts numbers below are for diagnosis only.\n\n";
    }
    md += "| check | value | limit | margin | |\n|---|---|---|---|---|\n";
    for (const core::CriterionCheck& c : res.checks)
        md += "| " + c.criterion + " | " + fmt("%.3g", c.value) + " " + c.unit + " | " + fmt("%.3g", c.limit) + " " + c.unit + " | " +
              fmt("%.0f", 100.0 * c.margin) + "% | " + (c.pass ? "pass" : "**FAIL**") + " |\n";
    md += "\nThe stress check is the seed's (4.3 c, a linear NASTRAN run): |N|/A + |M|/S at the element ends against the yield "
          "stress; the stroke check is the seed's rigid-body analysis (4.3 d) and the same from the beam model.\n\n";
    for (const std::string& w : rig_warnings(inputs, r)) md += "**Warning:** " + w + ".\n\n";

    md += "## Set-up\n\n";
    md += "- Pendulum: " + p.name + ", " + fmt("%.2f", p.length / ft) + " ft in " + std::to_string(p.elements) +
          " beam elements (the seed's FE model: 18 ft, nine bar elements, Figure 4.10), hinged at the top; " + section_text(p.section) +
          "; " + p.material.name + ", E " + fmt("%.3g", p.material.youngs_modulus / 1e9) + " GPa, yield " +
          fmt("%.0f", p.material.yield_stress / 1e6) + " MPa (" + fmt("%.1f", p.material.yield_stress / ksi) + " ksi) [EST], " +
          fmt("%.0f", p.material.density) + " kg/m^3" +
          (p.plate_thickness > 0 ? "; plates " + fmt("%.2f", p.plate_thickness / in) + " x " + fmt("%.2f", p.plate_width / in) +
                                       " in on both faces from " + fmt("%.1f", p.plate_start / ft) + " to " + fmt("%.1f", p.plate_end / ft) + " ft"
                                 : std::string()) +
          ". It weighs " + fmt("%.1f", r.beam_mass / core::lbm_in_kg) + " lbm (" + fmt("%.2f", r.beam_mass) + " kg)" +
          (p.end_mass > 0 ? " plus " + fmt("%.2f", p.end_mass / core::lbm_in_kg) + " lbm at the end" : std::string()) +
          "; inertia about the hinge " + fmt("%.1f", r.inertia_about_hinge) + " kg m^2.\n";
    md += "- Shocks: " + std::to_string(p.damper_count) + " at " + fmt("%.2f", p.damper_distance / ft) + " ft from the hinge, " +
          law_text(inputs) + "; stroke limit " + fmt("%.3g", p.stroke_limit / in) + " in (seed 4.5).\n";
    md += "- Swing: " + (p.impact_velocity > 0 ? "impact velocity given, " + fmt("%.2f", p.impact_velocity / ft) + " ft/s"
                                              : "released from " + fmt("%.1f", p.release_angle * 180.0 / core::pi) +
                                                    " deg [EST], so seed eq. 4.1 gives " + fmt("%.2f", r.impact_velocity / ft) + " ft/s") +
          " at the end (omega0 " + fmt("%.3f", r.initial_angular_velocity) + " rad/s); the analysis starts vertical and moving, as the "
          "seed's (4.5), gravity " + fmt("%.4g", p.gravity) + " m/s^2, " + (p.elastic ? "linear stress check" : "bilinear material") + ".\n\n";

    md += "## Results of the rig run\n\n| quantity | beam model | rigid body (seed 4.3 d) |\n|---|---|---|\n";
    md += "| largest bending stress \\|M\\|/S | " + fmt("%.0f", r.max_bending_stress / 1e6) + " MPa (" + fmt("%.1f", r.max_bending_stress / ksi) +
          " ksi) at " + fmt("%.1f", r.max_stress_position / ft) + " ft, " + fmt("%.3f", r.max_stress_time) + " s | - |\n";
    md += "| largest \\|N\\|/A + \\|M\\|/S | " + fmt("%.0f", r.max_combined_stress / 1e6) + " MPa, " +
          fmt("%.0f", 100.0 * r.max_combined_stress / r.yield_stress) + "% of yield | - |\n";
    md += "| shock stroke | " + fmt("%.2f", r.max_stroke / in) + " in | " + fmt("%.2f", r.rigid_max_stroke / in) + " in |\n";
    md += "| rotation | " + fmt("%.4f", r.max_rotation) + " rad | " + fmt("%.4f", r.rigid_max_rotation) + " rad |\n";
    md += "| largest shock force, rate | " + fmt("%.0f", r.max_damper_force / lbf) + " lbf, " + fmt("%.1f", r.max_damper_rate / in) + " in/s | |\n";
    md += "| swing turned back at | " + fmt("%.3f", r.stop_time) + " s" + (r.stopped ? "" : " (**not stopped**)") + " | |\n";
    md += "| energy balance error | " + fmt("%.1e", r.energy_error_ratio) + " of the initial kinetic energy | |\n";
    if (!p.elastic) md += "| largest plastic strain | " + fmt("%.3f", 100.0 * r.max_plastic_strain) + "% | |\n";
    md += "\nThe seed (4.5) found, for the aluminium C channel with 10 lbf s/in at 4 ft, \"0.1 radian\" and \"5 in\" at the shocks.\n\n";

    if (!res.table41.empty()) {
        const st::Table41Assumptions& a = inputs.table41_assumptions;
        md += "## Table 4.1 beside the seed\n\nEvery row: " + fmt("%.1f", a.length / ft) + " ft in " + std::to_string(a.elements) +
              " elements (Figure 4.10), released from " + fmt("%.0f", a.release_angle * 180.0 / core::pi) + " deg [EST: unsaid], one "
              "shock of the row's constant damping; steel yield " + fmt("%.0f", a.steel.yield_stress / 1e6) + " MPa [EST: A36], aluminium " +
              fmt("%.0f", a.aluminium.yield_stress / 1e6) + " MPa [EST: 6061-T6]; \"3x2x.25 (Rect)\" a box 3 in deep in the plane "
              "of the swing, 2 in wide, 0.25 in wall [EST]; the C channel 3 x 1.75 in, 0.25 in web and flanges [EST]; the 0.5 in plates " +
              fmt("%.2f", a.plate_width / in) + " in wide on both faces [EST]; no end mass [EST]. Yield from the beam model's stress, "
              "Shock Fail from the rigid-body stroke (the seed's method, 4.3); the beam model's stroke in brackets.\n\n";
        md += "| row | material, section | damping @ distance | mass (lbm) | stress / yield (MPa) | Yield seed / crushpad | stroke (in), limit " +
              fmt("%.3g", res.table41.front().result.stroke_limit / in) + " | Shock Fail seed / crushpad |\n|---|---|---|---|---|---|---|---|\n";
        for (std::size_t i = 0; i < res.table41.size(); ++i) {
            const st::Table41Row& row = res.table41[i];
            const st::PendulumRigResult& x = row.result;
            md += "| " + std::to_string(i + 1) + " | " + row.material + " " + row.section +
                  (row.reinforcement == "none" ? "" : ", " + row.reinforcement) + " | " +
                  fmt("%.0f", row.damping / st::lbf_s_per_in(1.0)) + " lbf s/in @ " + fmt("%.0f", row.damper_distance / ft) + " ft | " +
                  fmt("%.0f", x.beam_mass / core::lbm_in_kg) + " | " + fmt("%.0f", x.max_combined_stress / 1e6) + " / " +
                  fmt("%.0f", x.yield_stress / 1e6) + " | " + yes_no(row.seed_yield) + " / " +
                  (row.yield_agrees() ? yes_no(x.yields) + " (agrees)" : "**" + yes_no(x.yields) + "** (disagrees)") + " | " +
                  fmt("%.1f", x.rigid_max_stroke / in) + " (" + fmt("%.1f", x.max_stroke / in) + ") | " + yes_no(row.seed_shock_fail) + " / " +
                  (row.shock_agrees() ? yes_no(x.rigid_shock_fails) + " (agrees)" : "**" + yes_no(x.rigid_shock_fails) + "** (disagrees)") + " |\n";
        }
        md += "\n### Why the disagreeing rows disagree\n\n";
        if (res.flips.empty()) md += "Every row agrees with the seed.\n\n";
        const auto& rows = res.table41;
        if (rows.size() >= 2 && !rows[0].yield_agrees()) {
            const double mass = rows[0].result.beam_mass / rows[1].result.beam_mass;
            const double stress = rows[0].result.max_combined_stress / rows[1].result.max_combined_stress;
            md += "- The bending stress comes from the shocks' force, the damping times the speed at the shocks, which is the same "
                  "whatever the beam weighs; steel and aluminium have about the same E / rho, so one section vibrates alike in both. "
                  "The steel box of row 1 is " + fmt("%.2f", mass) + " times heavier than the aluminium one of row 2 and stressed only " +
                  fmt("%.2f", stress) + " times more: its inertia shows in the stroke (" + fmt("%.1f", rows[0].result.rigid_max_stroke / in) +
                  " against " + fmt("%.1f", rows[1].result.rigid_max_stroke / in) + " in), not in the stress. The seed puts every failure "
                  "down to \"the large inertia associated with the pendulum\" (4.5): for the stroke it is, for the stress it is not.\n";
        }
        for (const Table41Flip& f : res.flips) {
            const st::Table41Row& row = rows[f.row];
            const double v0 = row.result.impact_velocity, v1 = f.rerun.impact_velocity;
            md += "- Row " + std::to_string(f.row + 1) + ", " + (f.yield ? "Yield" : "Shock Fail") + ": ";
            if (f.yield) {
                md += "the largest stress is " + fmt("%.0f", row.result.max_combined_stress / 1e6) + " MPa, " +
                      fmt("%.0f", 100.0 * row.result.max_combined_stress / row.result.yield_stress) + "% of the yield, where the seed says " +
                      yes_no(row.seed_yield) + ". With constant damping the stress grows with the speed: the seed's answer needs " +
                      fmt("%.2f", f.speed_factor) + " times the speed, " + fmt("%.1f", v1 / ft) + " ft/s instead of " + fmt("%.1f", v0 / ft) +
                      " ft/s (rerun there: " + fmt("%.0f", f.rerun.max_combined_stress / 1e6) + " MPa, " +
                      fmt("%.2f", f.rerun.max_combined_stress / f.rerun.yield_stress) + " of the yield)";
                if (v1 > 50.0 * ft) md += ", beyond the 50 ft/s the rig is built for (seed 4.2)";
                md += "; or a yield stress that low, or a weaker section than assumed [EST]. The stress peaks at " +
                      fmt("%.1f", row.result.max_stress_position / ft) + " ft from the hinge.\n";
            } else {
                md += "the rigid-body stroke is " + fmt("%.1f", row.result.rigid_max_stroke / in) + " in against the " +
                      fmt("%.3g", row.result.stroke_limit / in) + " in, where the seed says " + yes_no(row.seed_shock_fail) +
                      ". The stroke goes with the pendulum's inertia about the hinge (" + fmt("%.0f", row.result.inertia_about_hinge) +
                      " kg m^2; row 1's bare steel box: " + fmt("%.0f", rows[0].result.inertia_about_hinge) +
                      ") over the damping times the distance, and with the speed: the seed's answer needs " + fmt("%.2f", f.speed_factor) +
                      " times the speed, " + fmt("%.1f", v1 / ft) + " ft/s instead of " + fmt("%.1f", v0 / ft) + " ft/s (rerun there: " +
                      fmt("%.1f", f.rerun.rigid_max_stroke / in) + " in), or a lighter pendulum in the seed's rigid-body model (one "
                      "without the plates' mass, say) - its release angle and masses are not given.\n";
            }
        }
        if (!res.sensitivity.empty()) {
            md += "\n### Sensitivity to the release angle (Yield / Shock Fail, rows 1-" + std::to_string(rows.size()) + ")\n\n"
                  "| release | rows | agree with the seed (Yield, Shock Fail) |\n|---|---|---|\n";
            auto line = [&](double angle, const std::vector<st::Table41Row>& t) {
                std::string cells;
                int ya = 0, sa = 0;
                for (std::size_t i = 0; i < t.size(); ++i) {
                    cells += (i ? ", " : "") + std::string(t[i].result.yields ? "Y" : "N") + "/" + (t[i].result.rigid_shock_fails ? "Y" : "N");
                    ya += t[i].yield_agrees() ? 1 : 0;
                    sa += t[i].shock_agrees() ? 1 : 0;
                }
                md += "| " + fmt("%.0f", angle * 180.0 / core::pi) + " deg | " + cells + " | " + std::to_string(ya) + ", " + std::to_string(sa) + " |\n";
            };
            std::string seed;
            for (std::size_t i = 0; i < rows.size(); ++i)
                seed += (i ? ", " : "") + std::string(rows[i].seed_yield ? "Y" : "N") + "/" + (rows[i].seed_shock_fail ? "Y" : "N");
            md += "| seed Table 4.1 | " + seed + " | |\n";
            line(a.release_angle, rows);
            for (std::size_t i = 0; i < res.sensitivity.size(); ++i) line(inputs.sensitivity_angles[i], res.sensitivity[i]);
            md += "\n";
        }
        md += "\n![Table 4.1](table41.png)\n\n";
    }

    if (inputs.trial) {
        const st::TrialTestInput& t = inputs.trial_input;
        const st::TrialTestResult& tr = res.trial;
        md += "## The trial test (seed 4.7)\n\n";
        md += "| | velocity at the end |\n|---|---|\n";
        md += "| eq. 4.1, " + fmt("%.0f", t.length / ft) + " ft (4.6), " + fmt("%.0f", t.release_angle * 180.0 / core::pi) + " deg, g = 9.80665 m/s^2 | " +
              fmt("%.2f", tr.velocity_eq41 / ft) + " ft/s |\n";
        md += "| eq. 4.1 with g = 32 ft/s^2 (the seed's 12.76 ft/s, 4.7) | " + fmt("%.2f", tr.velocity_eq41_g32 / ft) + " ft/s |\n";
        md += "| measured, Ektapro motion analyser (4.7) | " + fmt("%.2f", tr.measured_velocity / ft) + " ft/s |\n";
        md += "| the built pendulum as a compound pendulum, no drag [EST masses] | " + fmt("%.2f", tr.velocity_compound / ft) + " ft/s |\n";
        md += "| the same with the estimated drag [EST] | " + fmt("%.2f", tr.estimated_velocity_with_drag / ft) + " ft/s |\n\n";
        md += "- The measurement carries " + fmt("%.1f", 100.0 * tr.energy_deficit) + "% less kinetic energy than eq. 4.1; eq. 4.1 gives the "
              "measured speed from a release of " + fmt("%.1f", tr.angle_for_measured * 180.0 / core::pi) + " deg instead of " +
              fmt("%.0f", t.release_angle * 180.0 / core::pi) + ".\n";
        md += "- Eq. 4.1 treats the pendulum as a point mass at its end. The built one is a channel of " +
              fmt("%.2f", t.beam_mass_per_length) + " kg/m [EST] (" + fmt("%.1f", t.beam_mass_per_length * t.length / core::lbm_in_kg) +
              " lbm) with the " + fmt("%.1f", t.panel_mass / core::lbm_in_kg) + " lb panel (4.7) at its end, a compound pendulum whose end "
              "swings faster: " + fmt("%.2f", tr.velocity_compound / ft) + " ft/s. The gap to explain is " +
              fmt("%.2f", (tr.velocity_compound - tr.measured_velocity) / ft) + " ft/s, not " +
              fmt("%.2f", (tr.velocity_eq41 - tr.measured_velocity) / ft) + ".\n";
        md += "- Drag [EST]: the panel with its padding, Cd A = " + fmt("%.2f", t.panel_drag_area) + " m^2 (2 x 1.5 ft, Cd 1.2), and the "
              "channel, Cd x width = " + fmt("%.2f", t.beam_drag_width / in) + " in, in air of " + fmt("%.2f", t.air_density) +
              " kg/m^3, slow the compound pendulum to " + fmt("%.2f", tr.estimated_velocity_with_drag / ft) + " ft/s: they explain " +
              fmt("%.0f", 100.0 * (tr.velocity_compound - tr.estimated_velocity_with_drag) / (tr.velocity_compound - tr.measured_velocity)) +
              "% of the gap. Drag alone would need Cd A = " + fmt("%.2f", tr.required_drag_area_compound) + " m^2 at the end (" +
              fmt("%.2f", tr.required_drag_area_point) + " m^2 on eq. 4.1's point mass), " +
              fmt("%.1f", tr.required_drag_area_compound / std::max(t.panel_drag_area, 1e-12)) + " times the panel's; hinge friction "
              "alone " + fmt("%.0f", tr.required_friction_torque) + " N m (" + fmt("%.0f", tr.required_friction_torque / (lbf * in)) +
              " lbf in) on the 1 in shaft (4.6).\n";
        md += "- So drag is part of the difference; the rest is more likely what the seed also names (4.7), the inclination: a "
              "release a few degrees short of 30, or the motion analyser's scale.\n\n";
    }

    md += "## Charts\n\n";
    for (const char* c : {"rig_stress_along_beam", "rig_stroke", "rig_rotation", "rig_damper_force"})
        md += std::string("![") + c + "](" + c + ".png)\n\n";
    md += "Vector versions: the same names with .svg. Data: [histories.csv](histories.csv), [stress_along_beam.csv](stress_along_beam.csv)" +
          std::string(res.table41.empty() ? "" : ", [table41.csv](table41.csv)") + "; inputs and numbers: [summary.json](summary.json).\n";
    return md;
}

}  // namespace crushpad::studies
