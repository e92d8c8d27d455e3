// Study kind `seat_structure`: report.md, the data files and the charts of a run.
#include <cmath>

#include "core/units.hpp"
#include "structures/charts.hpp"
#include "studies/runner/kinds/kind_seat_structure.hpp"
#include "studies/runner/kinds/limit_checks.hpp"
#include "studies/runner/kinds/us_units.hpp"
#include "studies/runner/results/summary.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies {
namespace {

using structures::Formulation;
using structures::SeatStructureResult;
using namespace us_units;
constexpr const char* node_names[5] = {"rear mid-leg", "rear top (hinge 2)", "pan middle", "front top (hinge 3)", "loaded node (front mid-leg)"};

std::string stem(Formulation f) { return std::string(structures::formulation_name(f)); }

std::string point_text(const structures::Point2& p) {
    return "(" + fmt("%.2f", p.x / in) + ", " + fmt("%.2f", p.y / in) + ") in";
}

// The seed's column a formulation is compared with: the hinge models with the seed's hinge model,
// the beam FE with the seed's FE model.
const std::array<double, 5>& seed_column(Formulation f) {
    return f == Formulation::BeamFE ? SeatStructureResult::seed_table71_fe : SeatStructureResult::seed_table71_hinge;
}

core::CsvTable histories(const structures::SeatFormulationResult& r) {
    core::CsvTable t;
    t.names = {"time"};
    t.units = {"s"};
    t.columns = {r.pan_ax.t};
    auto add = [&](const core::TimeSeries& s, const std::string& name, const std::string& unit) {
        t.names.push_back(name);
        t.units.push_back(unit);
        t.columns.push_back(s.y);
    };
    add(r.pan_ax, "pan_ax", "m/s^2");
    add(r.pan_ay, "pan_ay", "m/s^2");
    add(r.pan_ax_filtered, "pan_ax_filtered", "m/s^2");
    add(r.pan_ay_filtered, "pan_ay_filtered", "m/s^2");
    add(r.pan_ux, "pan_ux", "m");
    add(r.pan_uy, "pan_uy", "m");
    add(r.load_node_ux, "load_node_ux", "m");
    add(r.load_node_uy, "load_node_uy", "m");
    add(r.rear_mid_ux, "rear_mid_ux", "m");
    add(r.rear_top_ux, "rear_top_ux", "m");
    if (r.formulation != Formulation::BeamFE)
        for (std::size_t j = 0; j < r.hinge_rotation.size(); ++j) {
            add(r.hinge_rotation[j], "hinge_" + std::to_string(j + 1) + "_rotation", "rad");
            add(r.hinge_moment[j], "hinge_" + std::to_string(j + 1) + "_moment", "N*m");
        }
    return t;
}

}  // namespace

void write_seat_data(const SeatStructureResult& result, ResultDir& results) {
    core::CsvTable t71;
    t71.names = {"node", "seed_hinges", "seed_fe"};
    t71.units = {"", "m", "m"};
    t71.columns.resize(3);
    for (int i = 0; i < 5; ++i) {
        t71.columns[0].push_back(SeatStructureResult::table71_nodes[i]);
        t71.columns[1].push_back(SeatStructureResult::seed_table71_hinge[i]);
        t71.columns[2].push_back(SeatStructureResult::seed_table71_fe[i]);
    }
    for (const auto& run : result.runs) {
        t71.names.push_back(stem(run.formulation));
        t71.units.push_back("m");
        t71.columns.emplace_back(run.table71_displacement.begin(), run.table71_displacement.end());
    }
    results.write_csv("table71.csv", t71);
    for (const auto& run : result.runs) {
        core::CsvTable p;
        p.names = {"displacement", "load", "load_lbf", "rear_top_displacement"};
        p.units = {"m", "N", "lbf", "m"};
        p.columns = {run.push_displacement, run.push_load, {}, run.push_rear_top};
        for (double f : run.push_load) p.columns[2].push_back(f / lbf);
        results.write_csv("push_" + stem(run.formulation) + ".csv", p);
        results.write_csv("histories_" + stem(run.formulation) + ".csv", histories(run));
    }
    for (const auto& [name, chart] : structures::seat_charts(result)) results.write_chart(name, chart);
}

std::string seat_report_markdown(const StudyFile& study, const SeatStudyInputs& inputs, const SeatStructureResult& result,
                                 const std::vector<SeatRunVerdict>& verdicts, double wall_time) {
    const structures::SeatStructureInput& s = inputs.seat;
    std::string md = "# " + study.name + ": the seed's aviation seat structure (chapter 7)\n\n";
    if (!study.description.empty()) md += study.description + "\n\n";
    md += "Study kind `seat_structure`, from `" + study.file + "`: " + std::to_string(result.runs.size()) +
          " formulations on one geometry (structures), in " + fmt("%.2f", wall_time) + " s of wall time.\n\n";

    md += "## Verdict\n\n| model | run quality | checks | verdict |\n|---|---|---|---|\n";
    for (const SeatRunVerdict& v : verdicts) {
        std::string checks;
        for (const core::CriterionCheck& c : v.checks)
            checks += (checks.empty() ? "" : "; ") + c.criterion + " " + fmt("%.3g", c.value) + " " + c.unit + " (limit " +
                      fmt("%.3g", c.limit) + " " + c.unit + ", margin " + fmt("%.0f", 100.0 * c.margin) + "%)";
        md += "| " + formulation_label(v.formulation) + " | " + v.quality.text() + " | " + (checks.empty() ? "none given" : checks) +
              " | " + (v.verdict == core::Verdict::Pass ? "PASS" : "**" + core::to_string(v.verdict) + "**") + " |\n";
    }
    md += "\nA run is INVALID when its energy balance error exceeds " + fmt("%g", inputs.max_energy_error) +
          " of its energy (quality.max_energy_error); then its numbers are not a result and no verdict follows from them. "
          "The checks are the study's limits (limits.*), on each formulation's dynamic run.\n\n";

    md += "## Set-up and assumptions\n\n"
          "The seed's Figures 7.8, 7.11 and 7.16 (the seat's geometry) are not available, and Table 7.2 points to "
          "\"Figure 4.15\" (the pendulum rig). What is assumed, and where it comes from:\n\n";
    md += "- Geometry [EST, reconstructed from Table 7.2's body velocities: a pin joint is where two bodies' rigid-body "
          "velocities agree]: rear foot (hinge 1) " + point_text(s.rear_foot) + ", rear top (hinge 2) " + point_text(s.rear_top) +
          ", front top (hinge 3) " + point_text(s.front_top) + ", front foot (hinge 4) " + point_text(s.front_foot) +
          "; x forward, y up. The Table 7.2 velocities disagree with this geometry by " +
          fmt("%.3f", result.initial_velocity_mismatch) + " m/s (" + fmt("%.3f", result.initial_velocity_mismatch / core::foot_in_metre) +
          " ft/s) at the joints; the runs use them projected onto the joints.\n";
    md += "- Body 5 and hinge 5 [EST: undescribed in the seed]: a track link " + fmt("%.2f", s.track_link_length / in) +
          " in long from the front foot forward to a floor fitting, so the loop is ground - rear leg (body 2) - pan (3) - "
          "front leg (4) - track link (5) - ground.\n";
    md += "- Section (Table 7.2): every member a tube " + fmt("%.3f", s.tube_outer_diameter / in) + " in OD x " +
          fmt("%.3f", s.tube_wall / in) + " in wall, E " + fmt("%.3g", s.material.youngs_modulus / 1e9) + " GPa, " +
          fmt("%.0f", s.material.density) + " kg/m^3; yield " + fmt("%.0f", s.material.yield_stress / 1e6) + " MPa (" +
          fmt("%.1f", s.material.yield_stress / (1e3 * lbf / (in * in))) + " ksi) [EST], so M_p = " + fmt("%.0f", result.plastic_moment) +
          " N m (" + fmt("%.0f", result.plastic_moment / (lbf * in)) + " lbf in). The tubes weigh " + fmt("%.3f", result.total_mass) +
          " kg (" + fmt("%.2f", result.total_mass / core::lbm_in_kg) + " lbm)" +
          (s.pan_mass > 0 ? ", plus " + fmt("%.3g", s.pan_mass) + " kg at the pan" : std::string()) + ".\n";
    md += "- Load: " + fmt("%.0f", std::hypot(s.load_x, s.load_y)) + " N (" + fmt("%.0f", std::hypot(s.load_x, s.load_y) / lbf) +
          " lbf) along (" + fmt("%.0f", s.load_x) + ", " + fmt("%.0f", s.load_y) + ") N at the middle of the front leg (\"between "
          "hinges 3 and 4\", 7.3; \"node 3 of flexible body 4\", Table 7.2). Its direction is not given: along -x [EST], since a "
          "vertical load on the vertical front leg turns no hinge and Table 7.1 is a sway. Table 7.1's load is not given either: "
          "the same load is used [EST], and its displacements (no unit in the seed) are read as m.\n";
    md += "- Hinges (seed 7.3): " +
          std::string(s.hinge_rule == structures::HingeStiffnessRule::SeedEqual
                          ? "the five joint stiffnesses in series, distributed equally"
                          : "each hinge its own stiffness") +
          "; a joint's stiffness from its member ends' flexibility L / (c EI), c = " + fmt("%g", s.hinge_stiffness_factor) +
          " [EST]. Stiffness per hinge (N m/rad):";
    for (double k : result.hinge_stiffness) md += " " + fmt("%.0f", k);
    md += "; post-yield ratio " + fmt("%g", s.hinge_hardening_ratio) + " [EST].\n";
    md += "- Table 7.1's node numbers read as [EST]: 3 rear mid-leg, 5 rear top, 10 pan middle, 15 front top, 20 the loaded node.\n";
    md += "- Dynamics: the step load with " + std::string(s.initial_velocities ? "Table 7.2's initial velocities" : "the seat at rest") +
          ", " + fmt("%g", s.duration * 1e3) + " ms [EST], no structural damping, pan acceleration filtered at CFC " +
          fmt("%g", s.pan_filter_cfc) + " [EST: SAE J211's class for structural accelerations].\n\n";

    md += "## Table 7.1: linear static displacement (mm)\n\n| seed node | reading [EST] | seed, plastic hinges | seed, finite elements |";
    for (const auto& run : result.runs) md += " crushpad, " + formulation_label(run.formulation) + " |";
    md += "\n|---|---|---|---|";
    for (std::size_t i = 0; i < result.runs.size(); ++i) md += "---|";
    md += "\n";
    for (int i = 0; i < 5; ++i) {
        md += "| " + std::to_string(SeatStructureResult::table71_nodes[i]) + " | " + node_names[i] + " | " +
              fmt("%.1f", SeatStructureResult::seed_table71_hinge[i] * 1e3) + " | " + fmt("%.1f", SeatStructureResult::seed_table71_fe[i] * 1e3) + " |";
        for (const auto& run : result.runs)
            md.append(" ").append(fmt("%.2f", run.table71_displacement[i] * 1e3) + " (" + fmt("%.4f", run.table71_displacement[i] / in) + " in) |");
        md += "\n";
    }
    md += "\nThe shapes (each column over its node 5), each crushpad model against the seed's model of its kind (the hinge "
          "models against the seed's hinges, the beam FE against the seed's FE), agreeing within " +
          fmt("%.0f", 100.0 * inputs.table71_tolerance) + "% (report.table71_tolerance):\n\n"
          "| model | nodes 3 / 5 / 10 / 15 / 20 | seed's | agrees at | scale: seed / crushpad at node 5 |\n|---|---|---|---|---|\n";
    for (const auto& run : result.runs) {
        const auto& seed = seed_column(run.formulation);
        std::string ours, theirs, agree;
        int agreeing = 0;
        for (int i = 0; i < 5; ++i) {
            const double a = run.table71_displacement[i] / run.table71_displacement[1], b = seed[i] / seed[1];
            ours += (i ? " / " : "") + fmt("%.3f", a);
            theirs += (i ? " / " : "") + fmt("%.3f", b);
            const bool ok = std::abs(a - b) <= inputs.table71_tolerance * b;
            agreeing += ok ? 1 : 0;
            if (!ok) agree += (agree.empty() ? "all but " : ", ") + std::to_string(SeatStructureResult::table71_nodes[i]);
        }
        md += "| " + formulation_label(run.formulation) + " | " + ours + " | " + theirs + " | " +
              (agreeing == 5 ? std::string("all five") : agree) + " | " + fmt("%.2f", seed[1] / run.table71_displacement[1]) + " |\n";
    }
    md += "\nThe magnitudes differ by the scale in the last column: the seed does not give Table 7.1's load, and a load about "
          "that many times the 15,000 N (or a section as much less stiff) would close it. The loaded node differs most between "
          "hinge and FE models, in the seed as here: a rigid leg cannot bend under the load.\n\n";

    md += "## Nonlinear static push (Figures 7.12-7.13)\n\nThe loaded node pushed along the load to " +
          fmt("%.0f", s.push_displacement * 1e3) + " mm (" + fmt("%.2f", s.push_displacement / in) + " in):\n\n"
          "| model | largest load | at |\n|---|---|---|\n";
    for (const auto& run : result.runs) {
        std::size_t k = 0;
        for (std::size_t i = 0; i < run.push_load.size(); ++i)
            if (run.push_load[i] > run.push_load[k]) k = i;
        md += "| " + formulation_label(run.formulation) + " | " + fmt("%.1f", run.collapse_load / 1e3) + " kN (" +
              fmt("%.0f", run.collapse_load / lbf) + " lbf) | " + fmt("%.1f", run.push_displacement[k] * 1e3) + " mm |\n";
    }
    md += "\nThe fibre model can form a hinge under the load, in the middle of the front leg, where the five-hinge models have "
          "none; the seed found the two in \"good agreement\".\n\n";

    md += "## Dynamics: step load and Table 7.2's velocities (Figures 7.14-7.15, 7.17)\n\n"
          "| | ";
    for (const auto& run : result.runs) md += formulation_label(run.formulation) + " | ";
    md += "\n|---|";
    for (std::size_t i = 0; i < result.runs.size(); ++i) md += "---|";
    md += "\n";
    auto row = [&](const std::string& what, auto value) {
        md += "| " + what + " |";
        // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on " " + std::string at -O3.
        for (const auto& run : result.runs) md.append(" ").append(value(run)).append(" |");
        md += "\n";
    };
    row("peak pan acceleration (CFC " + fmt("%g", s.pan_filter_cfc) + " resultant)", [](const auto& r) { return fmt("%.0f", r.peak_pan_acceleration_g) + " g"; });
    row("loaded node, largest displacement", [](const auto& r) { return fmt("%.3f", r.max_load_node_displacement / in) + " in (" + fmt("%.1f", r.max_load_node_displacement * 1e3) + " mm)"; });
    row("loaded node at the end of the run", [](const auto& r) { return fmt("%.3f", r.final_load_node_displacement / in) + " in (" + fmt("%.1f", r.final_load_node_displacement * 1e3) + " mm)"; });
    row("permanent hinge rotations 1-5 (mrad)", [](const auto& r) {
        if (r.formulation == Formulation::BeamFE) return std::string("no hinges: fibres yield");
        std::string t;
        for (std::size_t j = 0; j < 5; ++j) t += (j ? ", " : "") + fmt("%.1f", r.final_hinge_plastic_rotation[j] * 1e3);
        return t;
    });
    row("largest fibre plastic strain", [](const auto& r) { return r.formulation == Formulation::BeamFE ? fmt("%.2f", 100.0 * r.final_max_plastic_strain) + "%" : std::string("-"); });
    row("plastic work", [](const auto& r) { return fmt("%.1f", r.plastic_work) + " J (" + fmt("%.1f", r.plastic_work / (lbf * in)) + " in lbf)"; });
    row("energy balance error", [](const auto& r) { return fmt("%.1e", r.energy_error_ratio); });
    row("time step, steps", [](const auto& r) { return fmt("%.2f", r.time_step * 1e6) + " us, " + std::to_string(r.steps); });
    md += "\nThe frame has no structural damping and keeps ringing after the load, so the displacement at the end of the run is "
          "the permanent set plus an oscillation; the hinge models' permanent rotations are the set itself. Figure 7.17's values "
          "are not available to compare; the seed says only that the flexible model's pan response \"does not abruptly change\"";
    const structures::SeatFormulationResult *rigid = nullptr, *flexible = nullptr;
    for (const auto& run : result.runs) {
        if (run.formulation == Formulation::PlasticHinge) rigid = &run;
        if (run.formulation == Formulation::RigidFlexible) flexible = &run;
    }
    if (rigid && flexible && rigid->peak_pan_acceleration_g > 0.0)
        md += "; here the rigid-flexible pan peak is " +
              fmt("%.1f", 100.0 * (1.0 - flexible->peak_pan_acceleration_g / rigid->peak_pan_acceleration_g)) +
              "% below the rigid (plastic-hinge) one";
    md += ".";
    if (s.initial_velocities)
        md += " Pan accelerations this large come from the initial velocities (" +
              fmt("%.1f", std::hypot(s.body_velocities[1].vx, s.body_velocities[1].vy)) + " m/s at the pan, Table 7.2) stopped in a "
              "few milliseconds by a frame of " + fmt("%.2f", result.total_mass + s.pan_mass) + " kg with no occupant on it.";
    md += "\n\n";

    md += "## Charts\n\n";
    for (const char* c : {"seat_table71", "seat_push", "seat_pan_acceleration", "seat_load_node", "seat_rear_nodes", "seat_hinges"})
        md += std::string("![") + c + "](" + c + ".png)\n\n";
    md += "Vector versions: the same names with .svg. Data: [table71.csv](table71.csv)";
    for (const auto& run : result.runs)
        md += ", [push_" + stem(run.formulation) + ".csv](push_" + stem(run.formulation) + ".csv), [histories_" + stem(run.formulation) +
              ".csv](histories_" + stem(run.formulation) + ".csv)";
    md += "; inputs and numbers: [summary.json](summary.json).\n";
    return md;
}

}  // namespace crushpad::studies
