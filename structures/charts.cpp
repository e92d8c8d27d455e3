// Chart descriptions for the seat and the rig; see charts.hpp.
#include "structures/charts.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "core/chart_series.hpp"
#include "core/enum_names.hpp"
#include "core/units.hpp"

namespace crushpad::structures {
namespace {

constexpr core::EnumName<Formulation> formulation_labels[] = {
    {Formulation::PlasticHinge, "plastic hinges"}, {Formulation::RigidFlexible, "rigid-flexible"}, {Formulation::BeamFE, "beam FE"}};

std::string label(Formulation f) { return std::string(core::enum_name(formulation_labels, f, "")); }

// core::write_chart puts the legend in the top right corner of the plot: raise the top of the
// y axis so that the legend sits above the data instead of on it (about 7.5% of the height a line).
void room_for_legend(core::LineChart& c) {
    double lo = INFINITY, hi = -INFINITY;
    for (const core::Series& s : c.series)
        for (double y : s.y) {
            lo = std::min(lo, y);
            hi = std::max(hi, y);
        }
    if (!(hi > lo)) return;
    const double span = hi - lo, share = std::min(0.6, 0.1 + 0.075 * static_cast<double>(c.series.size()));
    c.y_range = std::make_pair(lo - 0.04 * span, hi + span * share / (1.0 - share));
}

// Adds the chart under its name, with room for its legend and, when given, a right axis in US
// units.
void add_chart(std::vector<NamedChart>& charts, std::string name, core::LineChart c,
               std::optional<core::SecondaryAxis> y2 = std::nullopt) {
    room_for_legend(c);
    c.y2 = std::move(y2);
    charts.emplace_back(std::move(name), std::move(c));
}

// The right axis in inches of a chart in mm.
core::SecondaryAxis inch_axis(std::string label) { return {1.0 / (1000.0 * core::inch_in_metre), std::move(label)}; }

}  // namespace

std::vector<NamedChart> seat_charts(const SeatStructureResult& r) {
    const double ms = 1000.0, g = 1.0 / core::standard_gravity, mm = 1000.0;
    std::vector<NamedChart> charts;
    core::LineChart acc = core::line_chart("Seat-pan acceleration along x, filtered (seed Figure 7.17)", "time (ms)",
                                           "pan acceleration x (g)");
    for (const auto& run : r.runs) acc.series.push_back(core::series_of(label(run.formulation), run.pan_ax_filtered, ms, g));
    add_chart(charts, "seat_pan_acceleration", acc);

    core::LineChart load =
        core::line_chart("Loaded node (middle of the front leg)", "time (ms)", "displacement x (mm)");
    for (const auto& run : r.runs) load.series.push_back(core::series_of(label(run.formulation), run.load_node_ux, ms, mm));
    add_chart(charts, "seat_load_node", load, inch_axis("displacement x (in)"));

    core::LineChart rear =
        core::line_chart("Rear leg: seed nodes 3 (mid-leg) and 5 (top) (Figures 7.14-7.15)", "time (ms)", "displacement x (mm)");
    for (const auto& run : r.runs) {
        rear.series.push_back(core::series_of(label(run.formulation) + ", node 5", run.rear_top_ux, ms, mm));
        rear.series.push_back(core::series_of(label(run.formulation) + ", node 3", run.rear_mid_ux, ms, mm, core::LineStyle::Dashed));
    }
    add_chart(charts, "seat_rear_nodes", rear, inch_axis("displacement x (in)"));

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
    add_chart(charts, "seat_push", push, core::SecondaryAxis{1000.0 / core::lbf_in_newton, "load (lbf)"});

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
    t71.x_range = std::make_pair(2.0, 21.0);  // the first and last nodes off the frame
    add_chart(charts, "seat_table71", t71, inch_axis("displacement (in)"));

    for (const auto& run : r.runs) {
        if (run.formulation != Formulation::PlasticHinge) continue;
        core::LineChart h =
            core::line_chart("Moment-rotation of the five hinges (plastic-hinge model)", "hinge rotation (mrad)", "moment (N m)");
        for (std::size_t j = 0; j < run.hinge_rotation.size(); ++j) {
            core::Series s;
            s.label = "hinge " + std::to_string(j + 1);
            // Hinges 1 and 3 (and 4 and 5) follow nearly the same path: 3 and 5 dashed over them.
            s.style = j == 2 || j == 4 ? core::LineStyle::Dashed : core::LineStyle::Solid;
            for (std::size_t i = 0; i < run.hinge_rotation[j].size(); ++i) {
                s.x.push_back(run.hinge_rotation[j].y[i] * 1000.0);
                s.y.push_back(run.hinge_moment[j].y[i]);
            }
            h.series.push_back(s);
        }
        add_chart(charts, "seat_hinges", h);
    }
    return charts;
}

std::vector<NamedChart> rig_charts(const PendulumRigResult& r, const std::string& title) {
    const double ft = core::foot_in_metre, in = core::inch_in_metre;
    std::vector<NamedChart> charts;
    core::LineChart env =
        core::line_chart(title + ": peak stress along the beam (Figures 4.11-4.13)", "distance from the hinge (ft)", "|N|/A + |M|/S (MPa)");
    core::Series s;
    s.label = "beam model, largest over the run";
    s.style = core::LineStyle::LinePoints;
    for (std::size_t i = 0; i < r.envelope_position.size(); ++i) {
        s.x.push_back(r.envelope_position[i] / ft);
        s.y.push_back(r.envelope_stress[i] / 1e6);
    }
    env.series = {s, core::level_line("yield stress", s.x.front(), s.x.back(), r.yield_stress / 1e6)};
    add_chart(charts, "rig_stress_along_beam", env, core::SecondaryAxis{1e6 / (1e3 * core::lbf_in_newton / (in * in)), "stress (ksi)"});

    core::LineChart st =
        core::line_chart(title + ": shock stroke", "time (s)", "stroke (in)");
    st.series.push_back(core::series_of("beam model", r.stroke, 1.0, 1.0 / in));
    st.series.push_back(core::level_line("stroke limit", r.stroke.t.front(), r.stroke.t.back(), r.stroke_limit / in));
    add_chart(charts, "rig_stroke", st);

    core::LineChart rot =
        core::line_chart(title + ": rotation of the pendulum", "time (s)", "rotation (rad)");
    rot.series.push_back(core::series_of("beam model, chord from the hinge to the end", r.rotation, 1.0));
    add_chart(charts, "rig_rotation", rot);

    core::LineChart force =
        core::line_chart(title + ": shock force", "time (s)", "force (N)");
    force.series.push_back(core::series_of("all shocks", r.damper_force, 1.0));
    add_chart(charts, "rig_damper_force", force, core::SecondaryAxis{1.0 / core::lbf_in_newton, "force (lbf)"});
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
    room_for_legend(c);
    return {"table41", c};
}

}  // namespace crushpad::structures
