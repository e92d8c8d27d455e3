// The seat structure as a core::Model: see seat_model.hpp.
#include "structures/seat_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/units.hpp"
#include "structures/checks.hpp"
#include "structures/static_solver.hpp"

namespace crushpad::structures {
namespace {

using core::Dimension;

Formulation formulation_from(const std::string& name) {
    if (name == "plastic_hinge") return Formulation::PlasticHinge;
    if (name == "rigid_flexible") return Formulation::RigidFlexible;
    return Formulation::BeamFE;
}

core::ParameterTable<SeatPanCase> make_table() {
    core::ParameterTable<SeatPanCase> t;
    using C = SeatPanCase;
    t.quantity("pan.load_angle", Dimension::Angle, "direction of the load on the pan middle, from straight down (seat axes) toward forward",
               [](C& c, double v) { c.load_angle = v; }, [](const C& c) { return c.load_angle; })
        .at_least(-0.5 * core::pi).at_most(0.5 * core::pi);
    t.quantity("pan.push_displacement", Dimension::Length, "the pan middle is pushed along the load to this displacement",
               [](C& c, double v) { c.push_displacement = v; }, [](const C& c) { return c.push_displacement; })
        .above(0.0).at_most(0.3);
    t.integer("pan.increments", "increments of the push", [](C& c, std::int64_t v) { c.increments = static_cast<int>(v); },
              [](const C& c) { return std::int64_t{c.increments}; })
        .at_least(1).at_most(10000);
    t.choice("formulation", "plastic_hinge, rigid_flexible or beam_fe", {"plastic_hinge", "rigid_flexible", "beam_fe"},
             [](C& c, const std::string& v) { c.formulation = formulation_from(v); },
             [](const C& c) { return std::string(formulation_name(c.formulation)); });
    t.quantity("tube.outer_diameter", Dimension::Length, "outer diameter of every member's tube",
               [](C& c, double v) { c.seat.tube_outer_diameter = v; }, [](const C& c) { return c.seat.tube_outer_diameter; })
        .above(0.0).at_most(0.5);
    t.quantity("tube.wall", Dimension::Length, "wall of the tube", [](C& c, double v) { c.seat.tube_wall = v; },
               [](const C& c) { return c.seat.tube_wall; })
        .above(0.0).at_most(0.25);
    t.quantity("material.yield_stress", Dimension::Pressure, "yield stress of the tube",
               [](C& c, double v) { c.seat.material.yield_stress = v; }, [](const C& c) { return c.seat.material.yield_stress; })
        .above(0.0);
    t.quantity("material.tangent_modulus", Dimension::Pressure, "post-yield slope of the tube's material",
               [](C& c, double v) { c.seat.material.tangent_modulus = v; }, [](const C& c) { return c.seat.material.tangent_modulus; })
        .at_least(0.0);
    t.number("hinges.stiffness_factor", "c in the member-end flexibility L / (c EI) of a hinge",
             [](C& c, double v) { c.seat.hinge_stiffness_factor = v; }, [](const C& c) { return c.seat.hinge_stiffness_factor; })
        .above(0.0).at_most(100.0);
    t.number("hinges.hardening_ratio", "post-yield hinge stiffness over the elastic one",
             [](C& c, double v) { c.seat.hinge_hardening_ratio = v; }, [](const C& c) { return c.seat.hinge_hardening_ratio; })
        .at_least(0.0).below(1.0);
    return t;
}

void validate_case(const SeatPanCase& c) {
    validate(c.seat);
    if (!(std::abs(c.load_angle) <= 0.5 * core::pi)) detail::refuse("pan.load_angle", c.load_angle, "rad", "in [-pi/2, pi/2]");
    if (!(c.push_displacement > 0.0 && c.push_displacement <= 0.3)) detail::refuse("pan.push_displacement", c.push_displacement, "m", "in (0, 0.3]");
    if (c.increments < 1 || c.increments > 10000) detail::refuse("pan.increments", c.increments, "", "in [1, 10000]");
}

}  // namespace

SeatPanPush seat_pan_push(const SeatPanCase& c) {
    validate_case(c);
    Frame f = seat_frame(c.seat);
    if (c.formulation == Formulation::RigidFlexible)
        for (Member& m : f.members) m.elements = c.seat.rf_elements_per_member;
    f.member_velocities.clear();
    const double dx = std::sin(c.load_angle), dy = -std::cos(c.load_angle);
    NodalLoad load;
    load.node = SeatNodes::pan_mid;
    load.fx = dx;  // a unit load along the push: the load factor is the load in N
    load.fy = dy;
    f.loads = {load};
    const Model m = build_model(f, {c.formulation, false});
    StaticStage s;
    s.name = "pan push";
    s.control = StaticStage::Control::Displacement;
    s.node = SeatNodes::pan_mid;
    s.direction_x = dx;
    s.direction_y = dy;
    s.target = c.push_displacement;
    s.increments = c.increments;
    const StaticResult r = solve_static(m, {s});
    SeatPanPush out;
    for (const StaticPoint& p : r.points) {
        out.displacement.push_back(p.control_displacement);
        out.load.push_back(p.load_factor);
        if (p.load_factor > out.collapse_load) {
            out.collapse_load = p.load_factor;
            out.collapse_displacement = p.control_displacement;
        }
    }
    double work = 0.0;
    for (std::size_t i = 1; i < out.load.size(); ++i)
        work += 0.5 * (out.load[i] + out.load[i - 1]) * (out.displacement[i] - out.displacement[i - 1]);
    if (out.displacement.back() > 0.0) out.mean_load = work / out.displacement.back();
    for (std::size_t i = 1; i < out.load.size() && out.stiffness == 0.0; ++i)
        if (out.displacement[i] > 0.0) out.stiffness = out.load[i] / out.displacement[i];
    return out;
}

const core::ParameterTable<SeatPanCase>& seat_pan_parameters() {
    static const core::ParameterTable<SeatPanCase> table = make_table();
    return table;
}

SeatStructureModel::SeatStructureModel(SeatPanCase base, std::string label)
    : TableModel("seat_structure", seat_pan_parameters(), std::move(base), std::move(label)) {
    validate_case(this->base());
}

std::vector<core::ResponseInfo> SeatStructureModel::responses() const {
    return {{"pan_collapse_load", "N", "largest load the frame carries on its pan middle over the push", false},
            {"pan_collapse_load_lbf", "lbf", "the same in lbf", false},
            {"pan_collapse_displacement", "m", "displacement of the pan middle where it is reached", false},
            {"pan_mean_load", "N", "work over the push divided by its displacement: the rigid-plastic load that absorbs as much", false},
            {"pan_stiffness", "N/m", "initial (secant, first increment) stiffness of the frame at the pan middle", false}};
}

SeatPanCase SeatStructureModel::make_spec(SeatPanCase c) const {
    try {
        validate_case(c);
    } catch (const core::ParameterError&) {
        throw;
    } catch (const Error& e) {
        throw core::ParameterError("seat", e.what());
    }
    return c;
}

core::ModelOutput SeatStructureModel::evaluate(const core::ParameterPoint& point) const {
    const SeatPanPush p = seat_pan_push(spec_at(point));
    core::ModelOutput out;
    out.scalars = {{"pan_collapse_load", p.collapse_load},
                   {"pan_collapse_load_lbf", p.collapse_load / core::lbf_in_newton},
                   {"pan_collapse_displacement", p.collapse_displacement},
                   {"pan_mean_load", p.mean_load},
                   {"pan_stiffness", p.stiffness}};
    if (p.collapse_displacement >= 0.999 * p.displacement.back() && p.load.size() > 2 &&
        p.load.back() > p.load[p.load.size() - 2])
        out.warnings.push_back("the load still rises at the end of the push (" + std::to_string(p.displacement.back()) +
                               " m): the frame hardens, and the collapse load is the load there");
    return out;
}

}  // namespace crushpad::structures
