// Chart descriptions for the seat and the rig; see charts.hpp.
#include "structures/charts.hpp"

#include <cmath>

#include "core/chart_series.hpp"
#include "core/enum_names.hpp"
#include "core/units.hpp"

namespace crushpad::structures {
namespace {

constexpr core::EnumName<Formulation> formulation_labels[] = {
    {Formulation::PlasticHinge, "plastic hinges"}, {Formulation::RigidFlexible, "rigid-flexible"}, {Formulation::BeamFE, "beam FE"}};

std::string label(Formulation f) { return std::string(core::enum_name(formulation_labels, f, "")); }

}  // namespace

std::vector<NamedChart> seat_charts(const SeatStructureResult& r) {
    const double ms = 1000.0, g = 1.0 / core::standard_gravity, mm = 1000.0;
    std::vector<NamedChart> charts;
    core::LineChart acc =
        core::line_chart("Seat-pan acceleration (seed Figure 7.17)", "time (ms)", "pan acceleration x (g)");
    for (const auto& run : r.runs) acc.series.push_back(core::series_of(label(run.formulation), run.pan_ax_filtered, ms, g));
    charts.emplace_back("seat_pan_acceleration", acc);

    core::LineChart load =
        core::line_chart("Loaded node (middle of the front leg)", "time (ms)", "displacement x (mm)");
    for (const auto& run : r.runs) load.series.push_back(core::series_of(label(run.formulation), run.load_node_ux, ms, mm));
    charts.emplace_back("seat_load_node", load);

    core::LineChart rear =
        core::line_chart("Rear leg: seed nodes 3 (mid-leg) and 5 (top) (Figures 7.14-7.15)", "time (ms)", "displacement x (mm)");
    for (const auto& run : r.runs) {
        rear.series.push_back(core::series_of(label(run.formulation) + ", node 5", run.rear_top_ux, ms, mm));
        rear.series.push_back(core::series_of(label(run.formulation) + ", node 3", run.rear_mid_ux, ms, mm, core::LineStyle::Dashed));
    }
    charts.emplace_back("seat_rear_nodes", rear);

    core::LineChart push =
        core::line_chart("Static push of the loaded node (Figures 7.12-7.13)", "displacement along the load (mm)", "load (kN)");
    for (const auto& run : r.runs) {
        core::Series s;
        s.label = label(run.formulation);
        for (std::size_t i = 0; i < run.push_load.size(); ++i) {
            s.x.push_back(run.push_displacement[i] * mm);
            s.y.push_back(run.push_load[i] / 1000.0);
        }
        push.series.push_back(s);
    }
    charts.emplace_back("seat_push", push);

    core::LineChart t71 =
        core::line_chart("Table 7.1: linear static displacement", "seed node number", "displacement (mm)");
    core::Series sh, sf;
    sh.label = "seed, plastic hinges";
    sf.label = "seed, finite elements";
    sh.style = sf.style = core::LineStyle::LinePoints;
    for (int i = 0; i < 5; ++i) {
        sh.x.push_back(SeatStructureResult::table71_nodes[i]);
        sh.y.push_back(SeatStructureResult::seed_table71_hinge[i] * mm);
        sf.x.push_back(SeatStructureResult::table71_nodes[i]);
        sf.y.push_back(SeatStructureResult::seed_table71_fe[i] * mm);
    }
    t71.series = {sh, sf};
    for (const auto& run : r.runs) {
        core::Series s;
        s.label = "crushpad, " + label(run.formulation);
        s.style = core::LineStyle::LinePoints;
        for (int i = 0; i < 5; ++i) {
            s.x.push_back(SeatStructureResult::table71_nodes[i]);
            s.y.push_back(run.table71_displacement[i] * mm);
        }
        t71.series.push_back(s);
    }
    charts.emplace_back("seat_table71", t71);

    for (const auto& run : r.runs) {
        if (run.formulation != Formulation::PlasticHinge) continue;
        core::LineChart h =
            core::line_chart("Moment-rotation of the five hinges (plastic-hinge model)", "hinge rotation (mrad)", "moment (N m)");
        for (std::size_t j = 0; j < run.hinge_rotation.size(); ++j) {
            core::Series s;
            s.label = "hinge " + std::to_string(j + 1);
            for (std::size_t i = 0; i < run.hinge_rotation[j].size(); ++i) {
                s.x.push_back(run.hinge_rotation[j].y[i] * 1000.0);
                s.y.push_back(run.hinge_moment[j].y[i]);
            }
            h.series.push_back(s);
        }
        charts.emplace_back("seat_hinges", h);
    }
    return charts;
}

std::vector<NamedChart> rig_charts(const PendulumRigResult& r, const std::string& title) {
    const double ft = core::foot_in_metre, in = core::inch_in_metre;
    std::vector<NamedChart> charts;
    core::LineChart env =
        core::line_chart(title + ": peak stress along the beam", "distance from the hinge (ft)", "|N|/A + |M|/S (MPa)");
    core::Series s;
    s.label = "crushpad";
    s.style = core::LineStyle::LinePoints;
    for (std::size_t i = 0; i < r.envelope_position.size(); ++i) {
        s.x.push_back(r.envelope_position[i] / ft);
        s.y.push_back(r.envelope_stress[i] / 1e6);
    }
    env.series = {s, core::level_line("yield stress", s.x.front(), s.x.back(), r.yield_stress / 1e6)};
    charts.emplace_back("rig_stress_along_beam", env);

    core::LineChart st =
        core::line_chart(title + ": shock stroke", "time (s)", "stroke (in)");
    st.series.push_back(core::series_of("beam model", r.stroke, 1.0, 1.0 / in));
    st.series.push_back(core::level_line("stroke limit", r.stroke.t.front(), r.stroke.t.back(), r.stroke_limit / in));
    charts.emplace_back("rig_stroke", st);

    core::LineChart rot =
        core::line_chart(title + ": rotation of the pendulum", "time (s)", "rotation (rad)");
    rot.series.push_back(core::series_of("chord hinge-end", r.rotation, 1.0));
    charts.emplace_back("rig_rotation", rot);

    core::LineChart force =
        core::line_chart(title + ": shock force", "time (s)", "force (N)");
    force.series.push_back(core::series_of("all shocks", r.damper_force, 1.0));
    charts.emplace_back("rig_damper_force", force);
    return charts;
}

NamedChart table41_chart(const std::vector<Table41Row>& rows) {
    core::LineChart c =
        core::line_chart("Table 4.1: stress / yield and stroke / 8 in (> 1: fails)", "row of Table 4.1", "ratio to the limit");
    core::Series stress, stroke, seed_y, seed_f;
    stress.label = "crushpad stress / yield";
    stroke.label = "crushpad stroke / limit (rigid body)";
    seed_y.label = "seed: yields (1.1) or not (0.9)";
    seed_f.label = "seed: shock fails (1.1) or not (0.9)";
    stress.style = stroke.style = core::LineStyle::LinePoints;
    seed_y.style = seed_f.style = core::LineStyle::Points;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double x = static_cast<double>(i + 1);
        stress.x.push_back(x);
        stress.y.push_back(rows[i].result.max_combined_stress / rows[i].result.yield_stress);
        stroke.x.push_back(x);
        stroke.y.push_back(rows[i].result.rigid_max_stroke / rows[i].result.stroke_limit);
        seed_y.x.push_back(x - 0.08);
        seed_y.y.push_back(rows[i].seed_yield ? 1.1 : 0.9);
        seed_f.x.push_back(x + 0.08);
        seed_f.y.push_back(rows[i].seed_shock_fail ? 1.1 : 0.9);
    }
    c.series = {stress, stroke, seed_y, seed_f, core::level_line("limit", 0.5, rows.size() + 0.5, 1.0)};
    return {"table41", c};
}

}  // namespace crushpad::structures
