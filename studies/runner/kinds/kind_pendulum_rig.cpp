// Study kind `pendulum_rig`: its schema, inputs, verdict and run. The report, the data files and
// the charts are in pendulum_rig_report.cpp.
#include "studies/runner/kinds/kind_pendulum_rig.hpp"

#include <chrono>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/units.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/kinds/limit_checks.hpp"
#include "studies/runner/kinds/us_units.hpp"
#include "studies/runner/results/summary.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies {

using core::Dimension;
namespace st = crushpad::structures;

namespace {

using namespace us_units;

st::Material preset(const std::string& name) {
    if (name == "steel_a36") return st::steel_a36();
    if (name == "aluminium_2024_t4") return st::aluminium_2024_t4();
    return st::aluminium_6061_t6();
}

st::Section section_of(const Values& v) {
    const std::string shape = v.string("section.shape");
    const double d = v.number("section.depth"), b = v.number("section.width"), t = v.number("section.wall");
    const double tw = v.number("section.web"), tf = v.number("section.flange");
    try {
        if (shape == "box") return st::hollow_rectangle(b, d, t);
        if (shape == "c_channel") return st::c_channel(d, b, tw, tf);
        if (shape == "i_section") return st::i_section(d, b, tw, tf);
        if (shape == "tube") return st::circular_tube(d, t);
        return st::solid_rectangle(b, d);
    } catch (const Error& e) {
        throw v.error("section.shape", "the " + shape + " of these dimensions is refused: " + std::string(e.what()) +
                                           " (box: wall < half the width and depth; c_channel and i_section: web <= width, "
                                           "2 flanges < depth; tube: depth is the outer diameter, wall <= half of it)");
    }
}

}  // namespace

Schema pendulum_rig_schema() {
    Schema s;
    s.string("rig.name", "name of the rig run in the report (empty: material and section)").default_text("");
    s.quantity("rig.length", Dimension::Length, "length of the striking pendulum (the seed's FE model: 18 ft, Figure 4.10; built: 19 ft, 4.6)")
        .default_text("18 ft").above(0.0).at_most(20.0);
    s.integer("rig.elements", "beam elements (the seed's nine bar elements, Figure 4.10)").default_value(9).at_least(1).at_most(2000);
    s.string("section.shape", "box (hollow rectangle), c_channel, i_section, tube or solid_rectangle, bent in the plane of the swing")
        .default_text("c_channel").one_of({"box", "c_channel", "i_section", "tube", "solid_rectangle"});
    s.quantity("section.depth", Dimension::Length, "depth in the plane of the swing (tube: outer diameter)").default_text("3 in").above(0.0).at_most(1.0);
    s.quantity("section.width", Dimension::Length, "width (box, rectangle) or flange width (c_channel, i_section)").default_text("1.75 in").above(0.0).at_most(1.0);
    s.quantity("section.wall", Dimension::Length, "wall thickness (box, tube)").default_text("0.25 in").above(0.0).at_most(0.5);
    s.quantity("section.web", Dimension::Length, "web thickness (c_channel, i_section)").default_text("0.25 in").above(0.0).at_most(0.5);
    s.quantity("section.flange", Dimension::Length, "flange thickness (c_channel, i_section)").default_text("0.25 in").above(0.0).at_most(0.5);
    s.string("material.preset", "aluminium_6061_t6 [EST: the seed says aluminium], steel_a36 [EST: the seed says steel] or aluminium_2024_t4")
        .default_text("aluminium_6061_t6").one_of({"aluminium_6061_t6", "steel_a36", "aluminium_2024_t4"});
    s.quantity("material.yield_stress", Dimension::Pressure, "yield stress (absent: the preset's)").make_optional().above(0.0);
    s.quantity("material.youngs_modulus", Dimension::Pressure, "E (absent: the preset's)").make_optional().above(0.0);
    s.quantity("material.density", Dimension::Density, "density (absent: the preset's)").make_optional().at_least(0.0);
    s.quantity("plates.thickness", Dimension::Length, "reinforcing cover plate on each face normal to the swing (Table 4.1: 0.5 in); 0: none")
        .default_text("0 in").at_least(0.0).at_most(0.5);
    s.quantity("plates.width", Dimension::Length, "width of each plate [EST: 2 in, the sections' width]").default_text("2 in").above(0.0).at_most(1.0);
    s.quantity("plates.start", Dimension::Length, "plates from this distance from the hinge (Table 4.1: 2 ft)").default_text("2 ft").at_least(0.0);
    s.quantity("plates.end", Dimension::Length, "plates to this distance from the hinge (Table 4.1: 10 or 12 ft)").default_text("10 ft").above(0.0);
    s.string("shock.law", "constant (Table 4.1's), power_law or exponential (through the seed's measured 26.62 lbf s/in at 1.3 in/s "
                          "and 13.05 at 4.75 in/s, 4.4)")
        .default_text("power_law").one_of({"constant", "power_law", "exponential"});
    s.quantity("shock.coefficient", Dimension::Damping, "damping coefficient of one shock (constant law; Table 4.1: 10 or 20 lbf s/in)")
        .default_text("10 lbf*s/in").above(0.0);
    s.quantity("shock.floor", Dimension::Damping, "exponential law: the coefficient it falls to at speed (the data cannot fix it)")
        .default_text("2 lbf*s/in").at_least(0.0);
    s.quantity("shock.distance", Dimension::Length, "distance of the shocks from the hinge (Table 4.1: 4 or 6 ft)").default_text("4 ft").above(0.0);
    s.integer("shock.count", "shocks in parallel [EST: the seed's are plural, their number unsaid]").default_value(1).at_least(1).at_most(100);
    s.quantity("shock.stroke_limit", Dimension::Length, "the shocks' stroke (seed 4.5: 8 in)").default_text("8 in").above(0.0);
    s.quantity("swing.release_angle", Dimension::Angle, "release angle from the vertical [EST: 90 deg reproduces the seed's 0.1 rad, 5 in]")
        .default_text("90 deg").above(0.0).at_most(core::pi);
    s.quantity("swing.impact_velocity", Dimension::Velocity, "end velocity at the vertical (absent: seed eq. 4.1 from the release angle)")
        .make_optional().above(0.0).at_most(100.0);
    s.quantity("swing.end_mass", Dimension::Mass, "mass at the end (the padded panel of 4.7 weighs 6 lb) [EST: none]").default_text("0 kg").at_least(0.0).at_most(1000.0);
    s.quantity("swing.gravity", Dimension::Acceleration, "gravity").default_text("9.80665 m/s^2").at_least(0.0).at_most(100.0);
    s.boolean("analysis.elastic", "linear stress check as the seed's NASTRAN run (false: the bilinear material yields)").default_value(true);
    s.quantity("analysis.max_duration", Dimension::Time, "longest run; the run ends when the swing has turned back").default_text("5 s").above(0.0).at_most(60.0);
    s.quantity("analysis.output_interval", Dimension::Time, "sample interval of the histories").default_text("1 ms").above(0.0).at_most(0.1);
    s.number("quality.max_energy_error", "a rig run whose energy balance error exceeds this fraction of its initial kinetic energy is INVALID")
        .default_value(0.01).above(0.0).at_most(1.0);
    s.boolean("table41.run", "compute the six rows of Table 4.1 beside the seed's Yield and Shock Fail columns").default_value(true);
    s.quantity("table41.release_angle", Dimension::Angle, "release angle of every row [EST: unsaid in the seed]").default_text("90 deg").above(0.0).at_most(core::pi);
    s.quantity("table41.length", Dimension::Length, "pendulum length of every row (Figure 4.10: 18 ft)").default_text("18 ft").above(0.0).at_most(20.0);
    s.integer("table41.elements", "beam elements of every row (Figure 4.10: 9)").default_value(9).at_least(1).at_most(200);
    s.quantity("table41.steel_yield_stress", Dimension::Pressure, "yield of the rows' steel [EST: A36's 250 MPa; the seed says steel]")
        .default_text("250 MPa").above(0.0);
    s.quantity("table41.aluminium_yield_stress", Dimension::Pressure, "yield of the rows' aluminium [EST: 6061-T6's 276 MPa]")
        .default_text("276 MPa").above(0.0);
    s.quantity("table41.plate_thickness", Dimension::Length, "the reinforcing plates (Table 4.1: 0.5 in)").default_text("0.5 in").above(0.0).at_most(0.5);
    s.quantity("table41.plate_width", Dimension::Length, "width of the plates [EST: 2 in]").default_text("2 in").above(0.0).at_most(1.0);
    s.quantity("table41.end_mass", Dimension::Mass, "mass at the end of every row [EST: none]").default_text("0 kg").at_least(0.0).at_most(1000.0);
    s.quantities("table41.sensitivity_angles", Dimension::Angle, "release angles at which the six rows are rerun to show the columns' sensitivity")
        .default_texts({}).above(0.0).at_most(core::pi).items(0, 8);
    s.boolean("trial.run", "the trial test of section 4.7: eq. 4.1 against the measured velocity, and a drag estimate").default_value(true);
    s.quantity("trial.length", Dimension::Length, "the built pendulum (4.6: 19 ft)").default_text("19 ft").above(0.0).at_most(20.0);
    s.quantity("trial.release_angle", Dimension::Angle, "release angle (4.7: 30 deg)").default_text("30 deg").above(0.0).below(0.5 * core::pi);
    s.quantity("trial.measured_velocity", Dimension::Velocity, "velocity measured with the Ektapro motion analyser (4.7: 11.93 ft/s)")
        .default_text("11.93 ft/s").above(0.0);
    s.number("trial.beam_mass_per_length_kg_m", "mass per length of the built channel, kg/m [EST: 3 x 1.75 x 0.25 in aluminium, 1.5 in^2 at 2700 kg/m^3]")
        .default_value(2.6129).at_least(0.0).at_most(1000.0);
    s.quantity("trial.panel_mass", Dimension::Mass, "the padded panel at the end (4.7: 6 lb)").default_text("6 lbm").at_least(0.0).at_most(1000.0);
    s.number("trial.panel_drag_area_m2", "drag area Cd A of the panel with its padding, m^2 [EST: 2 x 1.5 ft, Cd 1.2]")
        .default_value(0.33).at_least(0.0).at_most(100.0);
    s.quantity("trial.beam_drag_width", Dimension::Length, "Cd times the width of the channel in the flow [EST: Cd 2.0 x 1.75 in]")
        .default_text("3.5 in").at_least(0.0).at_most(10.0);
    s.quantity("trial.air_density", Dimension::Density, "air density [EST: sea level]").default_text("1.2 kg/m^3").above(0.0).at_most(10.0);
    return s;
}

RigStudyInputs RigStudyInputs::from(const Values& v) {
    RigStudyInputs out;
    st::PendulumRigInput& r = out.rig;
    r.length = v.number("rig.length");
    r.elements = static_cast<int>(v.integer("rig.elements"));
    r.section = section_of(v);
    r.material = preset(v.string("material.preset"));
    if (v.has("material.yield_stress")) r.material.yield_stress = v.number("material.yield_stress");
    if (v.has("material.youngs_modulus")) r.material.youngs_modulus = v.number("material.youngs_modulus");
    if (v.has("material.density")) r.material.density = v.number("material.density");
    if (!(r.material.tangent_modulus < r.material.youngs_modulus))
        throw v.error("material.youngs_modulus", "must exceed the preset's post-yield slope (" + fmt("%.3g", r.material.tangent_modulus / 1e6) + " MPa)");
    r.name = v.string("rig.name");
    if (r.name.empty()) r.name = r.material.name + " " + v.string("section.shape") + " " + fmt("%g", v.number("section.depth") / in) + " in deep";
    r.plate_thickness = v.number("plates.thickness");
    r.plate_width = v.number("plates.width");
    r.plate_start = v.number("plates.start");
    r.plate_end = v.number("plates.end");
    if (r.plate_thickness > 0.0) {
        if (!(r.plate_start < r.plate_end)) throw v.error("plates.start", "must be below plates.end (" + fmt("%g", r.plate_end / core::foot_in_metre) + " ft)");
        if (r.plate_end > r.length) throw v.error("plates.end", "is beyond the pendulum's end (rig.length " + fmt("%g", r.length / core::foot_in_metre) + " ft)");
    }
    out.shock_law = v.string("shock.law");
    if (out.shock_law == "constant") r.damping = st::constant_damping(v.number("shock.coefficient"));
    else if (out.shock_law == "power_law") r.damping = st::seed_shock_power_law();
    else {
        const double floor = v.number("shock.floor");
        if (!(floor < st::lbf_s_per_in(13.05)))
            throw v.error("shock.floor", "must be below the slower measured point, 13.05 lbf*s/in (seed 4.4)");
        r.damping = st::seed_shock_exponential(floor);
    }
    r.damper_distance = v.number("shock.distance");
    if (r.damper_distance > r.length) throw v.error("shock.distance", "is beyond the pendulum's end (rig.length " + fmt("%g", r.length / core::foot_in_metre) + " ft)");
    r.damper_count = static_cast<int>(v.integer("shock.count"));
    r.stroke_limit = v.number("shock.stroke_limit");
    r.release_angle = v.number("swing.release_angle");
    r.impact_velocity = v.has("swing.impact_velocity") ? v.number("swing.impact_velocity") : 0.0;
    r.end_mass = v.number("swing.end_mass");
    r.gravity = v.number("swing.gravity");
    r.elastic = v.boolean("analysis.elastic");
    r.max_duration = v.number("analysis.max_duration");
    r.output_interval = v.number("analysis.output_interval");
    if (!(r.output_interval < r.max_duration)) throw v.error("analysis.output_interval", "must be shorter than analysis.max_duration");
    out.max_energy_error = v.number("quality.max_energy_error");
    try {
        st::validate(r);
    } catch (const Error& e) {
        throw v.error("study.kind", std::string("the rig the keys describe is refused: ") + e.what());
    }
    out.table41 = v.boolean("table41.run");
    st::Table41Assumptions& a = out.table41_assumptions;
    a.release_angle = v.number("table41.release_angle");
    a.length = v.number("table41.length");
    if (a.length < 12.0 * core::foot_in_metre)
        throw v.error("table41.length", "must reach the rows' plates (to 12 ft) and shocks (6 ft): give at least 12 ft");
    a.elements = static_cast<int>(v.integer("table41.elements"));
    a.steel.yield_stress = v.number("table41.steel_yield_stress");
    a.aluminium.yield_stress = v.number("table41.aluminium_yield_stress");
    a.plate_thickness = v.number("table41.plate_thickness");
    a.plate_width = v.number("table41.plate_width");
    a.end_mass = v.number("table41.end_mass");
    a.gravity = r.gravity;
    out.sensitivity_angles = v.numbers("table41.sensitivity_angles");
    out.trial = v.boolean("trial.run");
    st::TrialTestInput& t = out.trial_input;
    t.length = v.number("trial.length");
    t.release_angle = v.number("trial.release_angle");
    t.measured_velocity = v.number("trial.measured_velocity");
    t.beam_mass_per_length = v.number("trial.beam_mass_per_length_kg_m");
    t.panel_mass = v.number("trial.panel_mass");
    if (!(t.beam_mass_per_length + t.panel_mass > 0.0))
        throw v.error("trial.panel_mass", "the pendulum has no mass: give trial.beam_mass_per_length_kg_m or trial.panel_mass above 0");
    t.panel_drag_area = v.number("trial.panel_drag_area_m2");
    t.beam_drag_width = v.number("trial.beam_drag_width");
    t.air_density = v.number("trial.air_density");
    return out;
}

RigStudyResult run_rig_study(const RigStudyInputs& inputs) {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    RigStudyResult out;
    out.rig = st::run_pendulum_rig(inputs.rig);
    out.rig_time = std::chrono::duration<double>(clock::now() - t0).count();
    const st::PendulumRigResult& r = out.rig;
    if (!(r.energy_error_ratio <= inputs.max_energy_error))
        out.quality.invalidate("energy balance error " + fmt("%.3g", r.energy_error_ratio) + " of the initial kinetic energy > " +
                               fmt("%.3g", inputs.max_energy_error) + " (quality.max_energy_error): the run is not a solution");
    if (!r.stopped)
        out.quality.invalidate("the swing had not turned back by " + fmt("%g", inputs.rig.max_duration) +
                               " s (analysis.max_duration): the largest stroke and stress may come later");
    out.checks.push_back(limit_check("bending stress", r.max_combined_stress / 1e6, r.yield_stress / 1e6, "MPa"));
    out.checks.push_back(limit_check("shock stroke (beam model)", r.max_stroke / in, r.stroke_limit / in, "in"));
    out.checks.push_back(limit_check("shock stroke (rigid body, seed 4.3 d)", r.rigid_max_stroke / in, r.stroke_limit / in, "in"));
    out.verdict = core::verdict(out.checks, out.quality);
    const auto t1 = clock::now();
    if (inputs.table41) {
        out.table41 = st::seed_table_4_1(inputs.table41_assumptions);
        for (std::size_t i = 0; i < out.table41.size(); ++i) {
            const st::Table41Row& row = out.table41[i];
            // Under constant damping the stress and the stroke grow about linearly with the speed
            // (gravity aside): the speed that brings the value to its limit would flip the verdict.
            auto flip = [&](bool yield, double ratio) {
                Table41Flip f;
                f.row = i;
                f.yield = yield;
                f.speed_factor = 1.0 / ratio;
                st::PendulumRigInput again = row.input;
                again.impact_velocity = row.result.impact_velocity * f.speed_factor;
                f.rerun = st::run_pendulum_rig(again);
                out.flips.push_back(std::move(f));
            };
            if (!row.yield_agrees()) flip(true, row.result.max_combined_stress / row.result.yield_stress);
            if (!row.shock_agrees()) flip(false, row.result.rigid_max_stroke / row.result.stroke_limit);
        }
        for (double angle : inputs.sensitivity_angles) {
            st::Table41Assumptions a = inputs.table41_assumptions;
            a.release_angle = angle;
            out.sensitivity.push_back(st::seed_table_4_1(a));
        }
    }
    out.table41_time = std::chrono::duration<double>(clock::now() - t1).count();
    if (inputs.trial) out.trial = st::seed_trial_test(inputs.trial_input);
    out.wall_time = std::chrono::duration<double>(clock::now() - t0).count();
    return out;
}

namespace {

nlohmann::json row_json(const st::Table41Row& row) {
    const st::PendulumRigResult& r = row.result;
    return {{"material", row.material}, {"section", row.section}, {"reinforcement", row.reinforcement},
            {"damping_n_s_per_m", row.damping}, {"damper_distance_m", row.damper_distance},
            {"seed_yield", row.seed_yield}, {"seed_shock_fail", row.seed_shock_fail},
            {"yields", r.yields}, {"rigid_shock_fails", r.rigid_shock_fails}, {"beam_shock_fails", r.shock_fails},
            {"yield_agrees", row.yield_agrees()}, {"shock_agrees", row.shock_agrees()},
            {"max_combined_stress_pa", r.max_combined_stress}, {"yield_stress_pa", r.yield_stress},
            {"rigid_max_stroke_m", r.rigid_max_stroke}, {"max_stroke_m", r.max_stroke},
            {"beam_mass_kg", r.beam_mass}, {"inertia_about_hinge_kg_m2", r.inertia_about_hinge},
            {"impact_velocity_m_s", r.impact_velocity}};
}

StudyOutcome run_rig(const StudyFile& study, ResultDir& results, const Progress& progress) {
    const RigStudyInputs inputs = RigStudyInputs::from(study.values);
    progress(0.0, "the rig run, Table 4.1 and the trial test");
    const RigStudyResult res = run_rig_study(inputs);
    progress(0.7, "writing histories and charts");
    write_rig_data(res, results);
    const st::PendulumRigResult& r = res.rig;
    nlohmann::json rows = nlohmann::json::array(), flips = nlohmann::json::array(), sens = nlohmann::json::array();
    for (const st::Table41Row& row : res.table41) rows.push_back(row_json(row));
    for (const Table41Flip& f : res.flips)
        flips.push_back({{"row", f.row + 1}, {"column", f.yield ? "yield" : "shock_fail"}, {"speed_factor", f.speed_factor},
                         {"impact_velocity_m_s", f.rerun.impact_velocity},
                         {"stress_ratio", f.rerun.max_combined_stress / f.rerun.yield_stress},
                         {"rigid_stroke_ratio", f.rerun.rigid_max_stroke / f.rerun.stroke_limit}});
    for (std::size_t i = 0; i < res.sensitivity.size(); ++i) {
        nlohmann::json t = nlohmann::json::array();
        for (const st::Table41Row& row : res.sensitivity[i]) t.push_back({{"yields", row.result.yields}, {"rigid_shock_fails", row.result.rigid_shock_fails}});
        sens.push_back({{"release_angle_rad", inputs.sensitivity_angles[i]}, {"rows", t}});
    }
    const st::TrialTestResult& tr = res.trial;
    const nlohmann::json trial = inputs.trial ? nlohmann::json{
        {"velocity_eq41_m_s", tr.velocity_eq41}, {"velocity_eq41_g32_m_s", tr.velocity_eq41_g32},
        {"velocity_eq41_ft_s", tr.velocity_eq41 / ft}, {"velocity_eq41_g32_ft_s", tr.velocity_eq41_g32 / ft},
        {"measured_velocity_m_s", tr.measured_velocity}, {"velocity_compound_m_s", tr.velocity_compound},
        {"estimated_velocity_with_drag_m_s", tr.estimated_velocity_with_drag}, {"angle_for_measured_rad", tr.angle_for_measured},
        {"energy_deficit", tr.energy_deficit}, {"required_drag_area_point_m2", tr.required_drag_area_point},
        {"required_drag_area_compound_m2", tr.required_drag_area_compound}, {"required_friction_torque_n_m", tr.required_friction_torque}}
                                              : nlohmann::json(nullptr);
    progress(0.9, "writing report.md and summary.json");
    results.write_text("report.md", rig_report_markdown(study, inputs, res));
    write_summary(study, results, {
        {"inputs", study.values.to_json()},
        {"outputs", r.responses()},
        {"checks", limit_checks_json(res.checks)},
        {"quality", quality_json(res.quality)},
        {"table41", {{"rows", rows}, {"flips", flips}, {"sensitivity", sens}}},
        {"trial_test", trial},
        {"run_time_s", {{"rig", res.rig_time}, {"table41", res.table41_time}, {"total", res.wall_time}}},
        {"verdict", core::to_string(res.verdict)},
        {"pass", res.verdict == core::Verdict::Pass},
    });
    progress(1.0, "done");

    StudyOutcome outcome;
    outcome.verdict = res.verdict;
    outcome.verdict_text = limits_verdict_line(res.checks, res.quality);
    outcome.lines.push_back(inputs.rig.name + ": " + fmt("%.2f", r.impact_velocity / ft) + " ft/s at the end; stress " +
                            fmt("%.0f", r.max_combined_stress / 1e6) + " MPa (yield " + fmt("%.0f", r.yield_stress / 1e6) +
                            "); stroke " + fmt("%.2f", r.max_stroke / in) + " in beam, " + fmt("%.2f", r.rigid_max_stroke / in) +
                            " in rigid body (limit " + fmt("%.3g", r.stroke_limit / in) + " in); rotation " +
                            fmt("%.3f", r.max_rotation) + " rad (seed 4.5, aluminium C: 0.1 rad, 5 in at 4 ft)");
    if (!res.table41.empty()) {
        int yield_ok = 0, shock_ok = 0;
        std::string yield_off, shock_off;
        for (std::size_t i = 0; i < res.table41.size(); ++i) {
            const st::Table41Row& row = res.table41[i];
            yield_ok += row.yield_agrees() ? 1 : 0;
            shock_ok += row.shock_agrees() ? 1 : 0;
            if (!row.yield_agrees()) yield_off += (yield_off.empty() ? "" : ", ") + std::to_string(i + 1);
            if (!row.shock_agrees()) shock_off += (shock_off.empty() ? "" : ", ") + std::to_string(i + 1);
        }
        const std::string n = std::to_string(res.table41.size());
        outcome.lines.push_back("Table 4.1: Yield agrees with the seed in " + std::to_string(yield_ok) + " of " + n + " rows" +
                                (yield_off.empty() ? "" : " (not rows " + yield_off + ")") + ", Shock Fail in " +
                                std::to_string(shock_ok) + " of " + n + (shock_off.empty() ? "" : " (not rows " + shock_off + ")"));
    }
    if (inputs.trial)
        outcome.lines.push_back("trial test (4.7): eq. 4.1 " + fmt("%.2f", tr.velocity_eq41 / ft) + " ft/s (" +
                                fmt("%.2f", tr.velocity_eq41_g32 / ft) + " with g = 32 ft/s^2), measured " +
                                fmt("%.2f", tr.measured_velocity / ft) + " ft/s; compound pendulum " +
                                fmt("%.2f", tr.velocity_compound / ft) + " ft/s, with the estimated drag " +
                                fmt("%.2f", tr.estimated_velocity_with_drag / ft) + " ft/s");
    for (const std::string& w : rig_warnings(inputs, r)) outcome.lines.push_back("warning: " + w);
    outcome.lines.push_back("run time " + fmt("%.2f", res.wall_time) + " s (rig " + fmt("%.2f", res.rig_time) + " s, Table 4.1 " +
                            fmt("%.2f", res.table41_time) + " s)");
    return outcome;
}

}  // namespace

StudyKind pendulum_rig_kind() {
    StudyKind k;
    k.name = "pendulum_rig";
    k.summary =
        "The seed's pendulum head-strike rig (chapter 4) with the structures library: the striking pendulum as beam elements "
        "released from its angle (velocity by seed eq. 4.1) and arrested by rate-dependent shocks: largest bending stress "
        "against yield, shock stroke against its 8 in (beam model and the seed's rigid-body analysis), rotation; Table 4.1's "
        "six rows beside the seed's Yield and Shock Fail columns, each disagreeing row rerun at the speed that would flip it, "
        "their sensitivity to the release angle; the trial test of 4.7 with a drag estimate. INVALID when the energy balance "
        "breaks or the swing has not turned back. Writes histories.csv, stress_along_beam.csv, table41.csv, rig_stress_along_beam/"
        "rig_stroke/rig_rotation/rig_damper_force/table41 .svg/.png, summary.json and report.md.";
    k.schema = pendulum_rig_schema();
    k.check = [](const StudyFile& study) { RigStudyInputs::from(study.values); };
    k.run = run_rig;
    k.model = nullptr;
    return k;
}

}  // namespace crushpad::studies
