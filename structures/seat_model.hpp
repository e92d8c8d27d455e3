#pragma once
// The seat structure as a core::Model, for coupling it to an occupant model through the model
// interface (never by including one simulator library in the other): named parameters in, the
// frame's answer to a load on its seat pan out. The case pushes the pan's middle (SeatNodes::pan_mid)
// statically, in displacement control, along a direction in seat axes, and reports the largest load
// the frame carries over the push (its collapse load) and its initial stiffness: what a rigid-plastic
// stroking seat pan of an occupant model needs from the frame.
//
//   SeatStructureModel m(input, "seed seat");
//   core::ModelOutput out = m.evaluate({{{"pan.load_angle", 0.0}}, {{"formulation", "plastic_hinge"}}});
//   out.scalars.at("pan_collapse_load")   // N
#include <string>
#include <utility>
#include <vector>

#include "core/parameter_table.hpp"
#include "core/table_model.hpp"
#include "structures/seat_structure.hpp"

namespace crushpad::structures {

/// One case of the seat-pan push.
struct SeatPanCase {
    SeatStructureInput seat;
    Formulation formulation = Formulation::PlasticHinge;
    double load_angle = 0.0;            ///< rad from straight down (-y) toward forward (+x); [-pi/2, pi/2]
    double push_displacement = 0.1016;  ///< m of the pan middle along the load (4 in); (0, 0.3]
    int increments = 40;                ///< [1, 10000]
};

/// The pan push's answer.
struct SeatPanPush {
    double collapse_load = 0.0;         ///< N, largest load over the push
    double collapse_displacement = 0.0; ///< m, where it is reached
    double mean_load = 0.0;             ///< N, the work over the push divided by its displacement: the
                                        ///< constant (rigid-plastic) load that absorbs the same energy
    double stiffness = 0.0;             ///< N/m, secant over the first increment
    std::vector<double> displacement;   ///< m, of the pan middle along the load
    std::vector<double> load;           ///< N
};

/// Pushes the pan middle of the seat (its step load and initial velocities left out). Error for a bad input.
SeatPanPush seat_pan_push(const SeatPanCase& c);

/// The parameters a point may set: pan.load_angle, pan.push_displacement, pan.increments,
/// formulation (plastic_hinge, rigid_flexible, beam_fe), tube.outer_diameter, tube.wall,
/// material.yield_stress, material.tangent_modulus, hinges.stiffness_factor, hinges.hardening_ratio.
const core::ParameterTable<SeatPanCase>& seat_pan_parameters();

class SeatStructureModel : public core::TableModel<SeatPanCase> {
public:
    /// `base` must pass validate(); `label` names it in messages.
    SeatStructureModel(SeatPanCase base, std::string label);

    /// pan_collapse_load (N), pan_collapse_load_lbf, pan_collapse_displacement (m), pan_mean_load (N),
    /// pan_stiffness (N/m).
    std::vector<core::ResponseInfo> responses() const override;
    core::ModelOutput evaluate(const core::ParameterPoint& point) const override;

private:
    /// The case, validated; its Error as a ParameterError of the key "seat".
    SeatPanCase make_spec(SeatPanCase c) const override;
};

}  // namespace crushpad::structures
