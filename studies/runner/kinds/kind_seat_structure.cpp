// Study kind `seat_structure`: its schema, inputs, verdicts and run. The report, the data files
// and the charts are in seat_structure_report.cpp.
#include "studies/runner/kinds/kind_seat_structure.hpp"

#include <chrono>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/units.hpp"
#include "structures/seat_model.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/kinds/limit_checks.hpp"
#include "studies/runner/kinds/us_units.hpp"
#include "studies/runner/results/summary.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies {

using core::Dimension;
using structures::Formulation;

namespace {

using namespace us_units;
constexpr double g0 = core::standard_gravity;

Formulation formulation_of(const std::string& name) {
    if (name == "plastic_hinge") return Formulation::PlasticHinge;
    if (name == "rigid_flexible") return Formulation::RigidFlexible;
    return Formulation::BeamFE;
}

structures::Point2 point(const Values& v, const char* key) {
    const std::vector<double>& p = v.numbers(key);
    return {p[0], p[1]};
}

}  // namespace

std::string formulation_label(Formulation f) {
    switch (f) {
        case Formulation::PlasticHinge: return "plastic hinges";
        case Formulation::RigidFlexible: return "rigid-flexible";
        case Formulation::BeamFE: return "beam FE";
    }
    return "?";
}

Schema seat_structure_schema() {
    Schema s;
    // Geometry (seed Table 7.2's velocities reconstruct it: structures/README.md).
    s.quantities("geometry.rear_foot", Dimension::Length, "rear foot, hinge 1: (x, y), x forward, y up")
        .default_texts({"0 in", "0 in"}).items(2, 2);
    s.quantities("geometry.rear_top", Dimension::Length, "top of the rear leg, hinge 2 (reconstructed from Table 7.2 [EST])")
        .default_texts({"2 in", "12 in"}).items(2, 2);
    s.quantities("geometry.front_top", Dimension::Length, "top of the front leg, hinge 3 (reconstructed from Table 7.2 [EST])")
        .default_texts({"17 in", "14.1 in"}).items(2, 2);
    s.quantities("geometry.front_foot", Dimension::Length, "front foot, hinge 4 (reconstructed from Table 7.2 [EST])")
        .default_texts({"17 in", "0 in"}).items(2, 2);
    s.quantity("geometry.track_link_length", Dimension::Length,
               "body 5: a track link from the front foot forward to the floor fitting, hinge 5 [EST: the seed does not describe it]")
        .default_text("2 in").above(0.0).at_most(0.5);
    s.quantity("tube.outer_diameter", Dimension::Length, "outer diameter of every member's tube (Table 7.2)")
        .default_text("1.75 in").above(0.0).at_most(0.5);
    s.quantity("tube.wall", Dimension::Length, "wall thickness of the tube (Table 7.2); at most half the diameter")
        .default_text("0.083 in").above(0.0).at_most(0.25);
    s.quantity("material.youngs_modulus", Dimension::Pressure, "E of the tube (Al 2024-T4, Table 7.2)").default_text("72 GPa").above(0.0);
    s.quantity("material.density", Dimension::Density, "density of the tube (Table 7.2)").default_text("2780 kg/m^3").at_least(0.0);
    s.quantity("material.yield_stress", Dimension::Pressure, "yield stress [EST: 2024-T4 typical; the seed gives none]")
        .default_text("324 MPa").above(0.0);
    s.quantity("material.tangent_modulus", Dimension::Pressure, "post-yield slope of the bilinear law (seed 7.5) [EST]; below E")
        .default_text("740 MPa").at_least(0.0);
    s.string("material.hardening", "isotropic or kinematic hardening of the fibres (beam FE)")
        .default_text("isotropic").one_of({"isotropic", "kinematic"});
    s.quantities("load.force", Dimension::Force,
                 "the load at the middle of the front leg, (x, y) (Table 7.2: a step of -15,000 N; along -x [EST])")
        .default_texts({"-15000 N", "0 N"}).items(2, 2);
    s.quantity("load.rise_time", Dimension::Time, "rise time of the load (0: a step, as Table 7.2)").default_text("0 s").at_least(0.0).at_most(1.0);
    s.boolean("velocities.initial", "give the bodies the initial velocities of Table 7.2").default_value(true);
    s.quantities("velocities.vx", Dimension::Velocity, "x velocity of the centres of bodies 2-5 (Table 7.2)")
        .default_texts({"6.144 m/s", "12.144 m/s", "6.0 m/s", "0 m/s"}).items(4, 4);
    s.quantities("velocities.vy", Dimension::Velocity, "y velocity of the centres of bodies 2-5 (Table 7.2)")
        .default_texts({"-1.025 m/s", "-1.025 m/s", "0 m/s", "0 m/s"}).items(4, 4);
    s.numbers("velocities.omega_rad_s", "angular velocity of bodies 2-5, rad/s (Table 7.2)")
        .default_toml("[-40.322, 5.383, -33.488, 0.0]").items(4, 4);
    s.string("hinges.rule", "seed_equal (seed 7.3: the five joint stiffnesses in series, shared equally) or per_hinge")
        .default_text("seed_equal").one_of({"seed_equal", "per_hinge"});
    s.number("hinges.stiffness_factor", "c in the member-end flexibility L / (c EI) that makes a hinge's stiffness [EST]")
        .default_value(6.0).above(0.0).at_most(100.0);
    s.number("hinges.hardening_ratio", "post-yield hinge stiffness over the elastic one [EST: E_t / E]")
        .default_value(0.0103).at_least(0.0).below(1.0);
    s.quantity("mesh.fe_element_length", Dimension::Length, "target element length of the beam FE model [EST: about the tube diameter]")
        .default_text("0.03 m").at_least(0.002).at_most(0.5);
    s.integer("mesh.rf_elements_per_member", "elastic elements per leg member of the rigid-flexible model (two members a leg: four elements, seed 7.7)")
        .default_value(2).at_least(1).at_most(200);
    s.quantity("push.displacement", Dimension::Length, "static push of the loaded node along the load, to this displacement (Figures 7.12-7.13)")
        .default_text("0.05 m").above(0.0).at_most(0.3);
    s.integer("push.increments", "increments of the push").default_value(50).at_least(1).at_most(10000);
    s.quantity("dynamics.duration", Dimension::Time, "length of the dynamic run [EST: the seed's is not given]")
        .default_text("20 ms").above(0.0).at_most(1.0);
    s.quantity("dynamics.output_interval", Dimension::Time, "sample interval of the histories").default_text("0.01 ms").above(0.0).at_most(1e-3);
    s.number("dynamics.pan_filter_cfc", "SAE J211 class of the filtered pan acceleration (0: none); at most 0.3 / output_interval")
        .default_value(180.0).at_least(0.0).at_most(100000.0);
    s.quantity("dynamics.gravity", Dimension::Acceleration, "gravity, downward (the seed's analyses have none)").default_text("0 m/s^2").at_least(0.0).at_most(100.0);
    s.quantity("dynamics.pan_mass", Dimension::Mass, "mass lumped at the pan middle (pan, cushion; the seed's model has only its tubes)")
        .default_text("0 kg").at_least(0.0).at_most(1000.0);
    s.strings("models.formulations", "the models run side by side: plastic_hinge, rigid_flexible, beam_fe")
        .default_texts({"plastic_hinge", "rigid_flexible", "beam_fe"}).one_of({"plastic_hinge", "rigid_flexible", "beam_fe"}).items(1, 3);
    s.quantity("limits.load_node_set", Dimension::Length,
               "largest allowed displacement of the loaded node at the end of the dynamic run (its permanent set plus the "
               "ringing the undamped frame keeps); absent: not checked")
        .make_optional().above(0.0);
    s.quantity("limits.pan_acceleration", Dimension::Acceleration,
               "largest allowed peak of the filtered resultant pan acceleration; absent: not checked")
        .make_optional().above(0.0);
    s.number("quality.max_energy_error", "a dynamic run whose energy balance error exceeds this fraction of its energy is INVALID")
        .default_value(0.01).above(0.0).at_most(1.0);
    s.number("report.table71_tolerance", "Table 7.1 shapes (displacements over node 5's) agree with the seed's within this fraction")
        .default_value(0.05).above(0.0).at_most(1.0);
    return s;
}

SeatStudyInputs SeatStudyInputs::from(const Values& v) {
    SeatStudyInputs out;
    structures::SeatStructureInput& s = out.seat;
    s.rear_foot = point(v, "geometry.rear_foot");
    s.rear_top = point(v, "geometry.rear_top");
    s.front_top = point(v, "geometry.front_top");
    s.front_foot = point(v, "geometry.front_foot");
    const std::pair<const char*, double> lengths[3] = {
        {"geometry.rear_top", std::hypot(s.rear_top.x - s.rear_foot.x, s.rear_top.y - s.rear_foot.y)},
        {"geometry.front_top", std::hypot(s.front_top.x - s.rear_top.x, s.front_top.y - s.rear_top.y)},
        {"geometry.front_foot", std::hypot(s.front_foot.x - s.front_top.x, s.front_foot.y - s.front_top.y)}};
    for (const auto& [key, length] : lengths)
        if (!(length > 1e-3))
            throw v.error(key, "the member ending here is " + fmt("%.3g", length * 1e3) +
                                   " mm long; give points at least 1 mm apart (rear foot, rear top, front top, front foot)");
    s.track_link_length = v.number("geometry.track_link_length");
    s.tube_outer_diameter = v.number("tube.outer_diameter");
    s.tube_wall = v.number("tube.wall");
    if (s.tube_wall > 0.5 * s.tube_outer_diameter)
        throw v.error("tube.wall", fmt("%.4g", s.tube_wall / in) + " in is more than half the outer diameter (" +
                                       fmt("%.4g", 0.5 * s.tube_outer_diameter / in) + " in); give a wall in (0, D/2]");
    structures::Material& m = s.material;
    m.name = "tube material";
    m.youngs_modulus = v.number("material.youngs_modulus");
    m.density = v.number("material.density");
    m.yield_stress = v.number("material.yield_stress");
    m.tangent_modulus = v.number("material.tangent_modulus");
    if (!(m.tangent_modulus < m.youngs_modulus))
        throw v.error("material.tangent_modulus", "must be below material.youngs_modulus (" + fmt("%.4g", m.youngs_modulus / 1e9) + " GPa)");
    m.hardening = v.string("material.hardening") == "kinematic" ? structures::Hardening::Kinematic : structures::Hardening::Isotropic;
    const std::vector<double>& load = v.numbers("load.force");
    s.load_x = load[0];
    s.load_y = load[1];
    if (std::hypot(s.load_x, s.load_y) == 0.0)
        throw v.error("load.force", "is zero; the static analyses scale the load, give it a magnitude (Table 7.2: -15000 N)");
    s.load_rise_time = v.number("load.rise_time");
    s.initial_velocities = v.boolean("velocities.initial");
    const auto& vx = v.numbers("velocities.vx");
    const auto& vy = v.numbers("velocities.vy");
    const auto& om = v.numbers("velocities.omega_rad_s");
    for (std::size_t b = 0; b < 4; ++b) s.body_velocities[b] = {vx[b], vy[b], om[b]};
    s.hinge_rule = v.string("hinges.rule") == "per_hinge" ? structures::HingeStiffnessRule::PerHinge
                                                          : structures::HingeStiffnessRule::SeedEqual;
    s.hinge_stiffness_factor = v.number("hinges.stiffness_factor");
    s.hinge_hardening_ratio = v.number("hinges.hardening_ratio");
    s.fe_element_length = v.number("mesh.fe_element_length");
    s.rf_elements_per_member = static_cast<int>(v.integer("mesh.rf_elements_per_member"));
    s.push_displacement = v.number("push.displacement");
    s.push_increments = static_cast<int>(v.integer("push.increments"));
    s.duration = v.number("dynamics.duration");
    s.output_interval = v.number("dynamics.output_interval");
    if (!(s.output_interval < s.duration))
        throw v.error("dynamics.output_interval", "must be shorter than dynamics.duration (" + fmt("%g", s.duration * 1e3) + " ms)");
    s.pan_filter_cfc = v.number("dynamics.pan_filter_cfc");
    if (s.pan_filter_cfc != 0.0 && (s.pan_filter_cfc < 10.0 || s.pan_filter_cfc > 0.3 / s.output_interval))
        throw v.error("dynamics.pan_filter_cfc", fmt("%g", s.pan_filter_cfc) + ": give 0 (no filter) or a class in [10, 0.3 / output_interval = " +
                                                     fmt("%g", 0.3 / s.output_interval) + "]");
    s.gravity = v.number("dynamics.gravity");
    s.pan_mass = v.number("dynamics.pan_mass");
    s.formulations.clear();
    for (const std::string& f : v.strings("models.formulations")) {
        const Formulation form = formulation_of(f);
        for (Formulation seen : s.formulations)
            if (seen == form) throw v.error("models.formulations", "\"" + f + "\" is listed twice; list each formulation once");
        s.formulations.push_back(form);
    }
    if (v.has("limits.load_node_set")) out.load_node_set_limit = v.number("limits.load_node_set");
    if (v.has("limits.pan_acceleration")) out.pan_acceleration_limit = v.number("limits.pan_acceleration");
    out.max_energy_error = v.number("quality.max_energy_error");
    out.table71_tolerance = v.number("report.table71_tolerance");
    // What the library refuses beyond the schema and the checks above, located at the study.
    try {
        structures::validate(s);
    } catch (const Error& e) {
        throw v.error("study.kind", std::string("the seat the keys describe is refused: ") + e.what());
    }
    return out;
}

std::vector<SeatRunVerdict> judge_seat(const SeatStudyInputs& inputs, const structures::SeatStructureResult& result) {
    std::vector<SeatRunVerdict> out;
    for (const structures::SeatFormulationResult& run : result.runs) {
        SeatRunVerdict v;
        v.formulation = run.formulation;
        if (!(run.energy_error_ratio <= inputs.max_energy_error))
            v.quality.invalidate("energy balance error " + fmt("%.3g", run.energy_error_ratio) + " of the energy > " +
                                 fmt("%.3g", inputs.max_energy_error) + " (quality.max_energy_error): the run is not a solution");
        if (inputs.load_node_set_limit)
            v.checks.push_back(limit_check("loaded-node set", run.final_load_node_displacement / in, *inputs.load_node_set_limit / in, "in"));
        if (inputs.pan_acceleration_limit)
            v.checks.push_back(limit_check("pan acceleration", run.peak_pan_acceleration_g, *inputs.pan_acceleration_limit / g0, "g"));
        v.verdict = core::verdict(v.checks, v.quality);
        out.push_back(std::move(v));
    }
    return out;
}

namespace {

nlohmann::json run_json(const structures::SeatFormulationResult& run, const SeatRunVerdict& v) {
    nlohmann::json t71 = nlohmann::json::array();
    for (int i = 0; i < 5; ++i)
        t71.push_back({{"node", structures::SeatStructureResult::table71_nodes[i]},
                       {"displacement_m", run.table71_displacement[i]},
                       {"ux_m", run.table71_ux[i]},
                       {"uy_m", run.table71_uy[i]}});
    return {{"formulation", std::string(structures::formulation_name(run.formulation))},
            {"table71", t71},
            {"outputs", run.responses()},
            {"time_step_s", run.time_step},
            {"steps", run.steps},
            {"checks", limit_checks_json(v.checks)},
            {"quality", quality_json(v.quality)},
            {"verdict", core::to_string(v.verdict)},
            {"pass", v.verdict == core::Verdict::Pass}};
}

StudyOutcome run_seat(const StudyFile& study, ResultDir& results, const Progress& progress) {
    const SeatStudyInputs inputs = SeatStudyInputs::from(study.values);
    progress(0.0, "Table 7.1, the push and the dynamic runs");
    const auto t0 = std::chrono::steady_clock::now();
    const structures::SeatStructureResult result = structures::run_seat_structure(inputs.seat);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::vector<SeatRunVerdict> verdicts = judge_seat(inputs, result);
    progress(0.7, "writing histories and charts");
    write_seat_data(result, results);

    bool valid = true, pass = true;
    nlohmann::json runs = nlohmann::json::array(), checks = nlohmann::json::array();
    for (std::size_t i = 0; i < result.runs.size(); ++i) {
        valid = valid && verdicts[i].quality.valid;
        pass = pass && verdicts[i].verdict == core::Verdict::Pass;
        runs.push_back(run_json(result.runs[i], verdicts[i]));
        for (const auto& c : limit_checks_json(verdicts[i].checks, std::string(structures::formulation_name(verdicts[i].formulation))))
            checks.push_back(c);
    }
    const core::Verdict overall = !valid ? core::Verdict::Invalid : pass ? core::Verdict::Pass : core::Verdict::Fail;
    nlohmann::json seed = {{"nodes", structures::SeatStructureResult::table71_nodes},
                           {"hinges_m", structures::SeatStructureResult::seed_table71_hinge},
                           {"finite_elements_m", structures::SeatStructureResult::seed_table71_fe},
                           {"source", "seed Table 7.1 (units not stated, read as m)"}};
    progress(0.9, "writing report.md and summary.json");
    results.write_text("report.md", seat_report_markdown(study, inputs, result, verdicts, wall));
    write_summary(study, results, {
        {"inputs", study.values.to_json()},
        {"outputs", {{"hinge_stiffness_n_m_per_rad", result.hinge_stiffness},
                     {"plastic_moment_n_m", result.plastic_moment},
                     {"total_mass_kg", result.total_mass},
                     {"initial_velocity_mismatch_m_s", result.initial_velocity_mismatch},
                     {"wall_time_s", wall}}},
        {"seed_table71", seed},
        {"runs", runs},
        {"checks", checks},
        {"verdict", core::to_string(overall)},
        {"pass", overall == core::Verdict::Pass},
    });
    progress(1.0, "done");

    StudyOutcome outcome;
    outcome.verdict = overall;
    std::string why;
    for (const SeatRunVerdict& v : verdicts)
        if (v.verdict != core::Verdict::Pass)
            why += (why.empty() ? "" : "; ") + formulation_label(v.formulation) + " " + limits_verdict_line(v.checks, v.quality);
    outcome.verdict_text = why.empty() ? "PASS" : core::to_string(overall) + " (" + why + ")";
    for (std::size_t i = 0; i < result.runs.size(); ++i) {
        const structures::SeatFormulationResult& r = result.runs[i];
        outcome.lines.push_back(formulation_label(r.formulation) + ": Table 7.1 node 5 " + fmt("%.2f", r.table71_displacement[1] * 1e3) +
                                " mm, node 20 " + fmt("%.2f", r.table71_displacement[4] * 1e3) + " mm; push peak " +
                                fmt("%.1f", r.collapse_load / 1e3) + " kN (" + fmt("%.0f", r.collapse_load / core::lbf_in_newton) +
                                " lbf); pan peak " + fmt("%.0f", r.peak_pan_acceleration_g) + " g; loaded node max " +
                                fmt("%.3f", r.max_load_node_displacement / in) + " in, end " +
                                fmt("%.3f", r.final_load_node_displacement / in) + " in; energy error " +
                                fmt("%.1e", r.energy_error_ratio) + " (" + core::to_string(verdicts[i].verdict) + ")");
    }
    if (result.initial_velocity_mismatch > 0.05)
        outcome.lines.push_back("warning: the Table 7.2 velocities disagree with this geometry by " +
                                fmt("%.2f", result.initial_velocity_mismatch) + " m/s at the joints (projected onto them)");
    outcome.lines.push_back("run time " + fmt("%.2f", wall) + " s");
    return outcome;
}

}  // namespace

StudyKind seat_structure_kind() {
    StudyKind k;
    k.name = "seat_structure";
    k.summary =
        "The seed's five-hinge aviation seat (chapter 7) by plastic hinges, rigid-flexible links and fibre beam FE "
        "(structures): Table 7.1's linear static displacements beside the seed's, the nonlinear push (Figures 7.12-7.13), "
        "the step-load dynamics with Table 7.2's initial velocities (seat-pan acceleration, Figure 7.17), hinge "
        "moment-rotation and permanent rotations; INVALID when a run's energy balance breaks. Writes table71.csv, "
        "push_<formulation>.csv, histories_<formulation>.csv, seat_pan_acceleration/seat_load_node/seat_rear_nodes/"
        "seat_push/seat_table71/seat_hinges .svg/.png, summary.json and report.md.";
    k.schema = seat_structure_schema();
    k.check = [](const StudyFile& study) { SeatStudyInputs::from(study.values); };
    k.run = run_seat;
    // As a model (the seat_sled kind and the engines): the frame's answer to a load on its pan.
    k.model = [](const StudyFile& study) -> std::unique_ptr<core::Model> {
        structures::SeatPanCase c;
        c.seat = SeatStudyInputs::from(study.values).seat;
        c.formulation = c.seat.formulations.front();
        return std::make_unique<structures::SeatStructureModel>(c, study.file);
    };
    return k;
}

}  // namespace crushpad::studies
