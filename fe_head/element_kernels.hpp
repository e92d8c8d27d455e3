#pragma once
// The skeleton and the kernels every element loop shares (element_forces_one_point.cpp,
// element_forces_selective.cpp, and any element added later): element_loop (the parallel loop
// over the elements with the gather of each element's nodes and the reduction of the stable
// step, inverted elements and mass growth), the store of the corner forces, the update of one
// material point (material dispatch, stress power and plastic work), the wave modulus, and the
// bulk viscosity with the element's stable step and selective mass scaling. Free functions over
// small fixed arrays, no allocation: an element's kernel calls these and writes its own entries.
//
// A new material is one MaterialKind (material.hpp), its fields and range declarations
// (head_impact_parameters.cpp), its constants in compile() (material_model.cpp), its stress
// kernel (material_model.hpp) and one case in update_material_point and, if its tangent can
// exceed the elastic P-wave modulus, in wave_modulus (fe_head/README.md lists the steps).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "fe_head/material_model.hpp"
#include "fe_head/model.hpp"
#include "fe_head/solver_internal.hpp"
#include "fe_head/state.hpp"

namespace crushpad::fe {

/// Positions and velocities of an element's 8 nodes (conn: its 8 node indices), in corner order
/// (LULESH's CollectDomainNodesToElemNodes).
inline void gather_element_nodes(const NodeState& nd, const std::int32_t conn[8], double x[8],
                                 double y[8], double z[8], double vx[8], double vy[8],
                                 double vz[8]) {
    for (int k = 0; k < 8; ++k) {
        const auto n = static_cast<std::size_t>(conn[k]);
        x[k] = nd.x[n]; y[k] = nd.y[n]; z[k] = nd.z[n];
        vx[k] = nd.vx[n]; vy[k] = nd.vy[n]; vz[k] = nd.vz[n];
    }
}

/// Element e's own 8 corner forces, summed per node later in a fixed order (the gather of
/// Solver::update_velocities).
inline void store_corner_forces(ElementState& el, std::size_t e, const double fx[8],
                                const double fy[8], const double fz[8]) {
    for (int k = 0; k < 8; ++k) {
        el.fx[8 * e + k] = fx[k];
        el.fy[8 * e + k] = fy[k];
        el.fz[8 * e + k] = fz[k];
    }
}

/// Stress power sigma_mid : de and plastic work of one material point over one step, per unit
/// volume (J/m^3).
struct PointWork {
    double power = 0.0;
    double plastic = 0.0;  ///< dissipated, part of power
};

/// Modulus of the fastest wave at volumetric strain ev = 1 - V / V0 (Pa): the elastic P-wave
/// modulus, or a crushable foam's yield-curve slope when that is steeper (densification).
inline double wave_modulus(const MaterialModel& m, double ev) {
    if (m.kind != MaterialKind::CrushableFoam) return m.constrained;
    double y_stress, slope;
    foam_yield(m, ev, y_stress, slope);
    return std::max(m.constrained, slope);
}

/// One material point over one step: s holds the committed stress already rotated by the
/// Jaumann rate and returns the new stress; de is the strain increment (tensor shears); ev the
/// element's volumetric strain (crushable foam); eps_p the equivalent plastic strain (J2),
/// committed on entry and updated on return.
inline PointWork update_material_point(const MaterialModel& m, const double de[6], double ev,
                                       double s[6], double& eps_p) {
    const double s_old[6] = {s[0], s[1], s[2], s[3], s[4], s[5]};
    add_elastic_increment(m, de, s);
    PointWork w;
    switch (m.kind) {
        case MaterialKind::J2Plastic: w.plastic = j2_return(m, s, eps_p); break;
        case MaterialKind::CrushableFoam:
            if (foam_limit(m, ev, s)) w.plastic = plastic_work(m, s_old, s, de);
            break;
        default: break;
    }
    for (int k = 0; k < 3; ++k) w.power += 0.5 * (s_old[k] + s[k]) * de[k];
    for (int k = 3; k < 6; ++k) w.power += (s_old[k] + s[k]) * de[k];
    return w;
}

/// What the stable step and the bulk viscosity need from the controls (SolverControls).
struct StepControls {
    double c0 = 0.0;           ///< quadratic bulk viscosity C0
    double c1 = 0.0;           ///< linear bulk viscosity C1
    double safety = 1.0;       ///< time_step_safety
    double scaled_step = 0.0;  ///< mass_scaling_time_step, 0 = off

    static StepControls of(const SolverControls& c) {
        return {c.bulk_viscosity_quadratic, c.bulk_viscosity_linear, c.time_step_safety,
                c.mass_scaling_time_step};
    }
};

/// Bulk-viscosity pressure and stable step of one element.
struct ElementStep {
    double qv = 0.0;         ///< viscous pressure (Pa), 0 unless compressing
    double time_step = 0.0;  ///< stable step without the safety factor (s)
    bool mass_grew = false;  ///< mass scaling added to the element's mass this cycle
};

/// Bulk viscosity (compression only: tr d < 0) q = rho l (C1 c + C0 l |tr d|) |tr d| and the
/// element's stable step l_s / (Q + sqrt(Q^2 + c^2)), Q = C1 c + C0 l |tr d|, c = sqrt(modulus /
/// rho), l = lch (V / A_max, the viscosity's length), l_s = min(lch, step_length) with
/// step_length the element's frequency bound (stable_step.hpp). With mass scaling on (added_mass not null) an element whose step times the
/// safety factor falls below the target gets just enough added mass (never less than it has) to
/// keep it: solving for the c that gives safety * step = target,
/// c^2 + 2 L C1 c - (L^2 - 2 L q2) = 0 with L = l_s safety / target and q2 = C0 l |tr d|, and the
/// density that gives it. When the quadratic term alone is too large (L <= 2 q2) no mass helps;
/// the step stays short and the solver reports it. mass is the element's physical mass rho V;
/// added_mass is element e's entry of ElementState::added_mass (added_mass_of).
inline ElementStep viscosity_and_step(const StepControls& k, double lch, double step_length, double modulus,
                                      double rho, double mass, double trd, double* added_mass) {
    ElementStep out;
    const double c = std::sqrt(modulus / rho);
    const double ls = std::min(lch, step_length);
    double qs = 0.0;
    if (trd < 0.0) {
        qs = k.c1 * c + k.c0 * lch * (-trd);
        out.qv = rho * lch * qs * (-trd);
    }
    out.time_step = ls / (qs + std::sqrt(qs * qs + c * c));
    if (added_mass && k.safety * out.time_step < k.scaled_step) {
        const double c1 = trd < 0.0 ? k.c1 : 0.0;
        const double q2 = trd < 0.0 ? k.c0 * lch * (-trd) : 0.0;
        const double big_l = ls * k.safety / k.scaled_step;
        const double disc = big_l * big_l * c1 * c1 + big_l * big_l - 2.0 * big_l * q2;
        if (big_l > 2.0 * q2 && disc > 0.0) {
            const double c_needed = std::sqrt(disc) - big_l * c1;
            const double needed = mass * (modulus / (c_needed * c_needed) / rho - 1.0);
            if (needed > *added_mass) {
                *added_mass = needed;
                out.mass_grew = true;
            }
        }
        const double cs = std::sqrt(modulus / (rho * (1.0 + *added_mass / mass)));
        const double q = c1 * cs + q2;
        out.time_step = ls / (q + std::sqrt(q * q + cs * cs));
    }
    return out;
}

/// Element e's added mass for viscosity_and_step: null when mass scaling is off (the array is
/// then empty).
inline double* added_mass_of(ElementState& el, std::size_t e) {
    return el.added_mass.empty() ? nullptr : &el.added_mass[e];
}

/// What an element loop reports besides its per-element entries, reduced over the elements in
/// a way that does not depend on the thread count (min and or).
struct ElementLoopSummary {
    double min_time_step = 0.0;        ///< smallest element step (s), 0 when one inverted
    std::int64_t first_inverted = -1;  ///< lowest index of an inverted element, -1 if none
    bool mass_grew = false;            ///< some element's added mass grew this cycle
};

/// What one element's kernel tells the loop: its stable step, or that it is inverted.
struct ElementOutcome {
    double time_step = 0.0;  ///< stable step without the safety factor (s); 0 when inverted
    bool inverted = false;   ///< det J <= 0 (or NaN) at a point: the solver reports it
    bool mass_grew = false;  ///< mass scaling added to the element's mass
};

inline ElementOutcome inverted_element() { return {0.0, true, false}; }

/// The loop skeleton of every element formulation (LULESH's per-element loops): for each
/// element, in parallel above parallel_threshold, gather its 8 nodes' positions and velocities
/// and call kernel(e, x, y, z, vx, vy, vz), which writes only element e's own entries (stress,
/// energies, corner forces) and returns its ElementOutcome; the loop stores the step in
/// el.time_step and reduces the outcomes by min and or, so the summary and every entry are the
/// same bits at any thread count.
template <class Kernel>
ElementLoopSummary element_loop(const NodeState& nd, ElementState& el, Kernel&& kernel) {
    const auto ne = static_cast<std::ptrdiff_t>(el.material.size());
    double dt_min = std::numeric_limits<double>::infinity();
    std::int64_t first_inverted = ne;
    bool grew = false;
#pragma omp parallel for schedule(static) if (ne > parallel_threshold) \
    reduction(min : dt_min, first_inverted) reduction(|| : grew)
    for (std::ptrdiff_t ei = 0; ei < ne; ++ei) {
        const auto e = static_cast<std::size_t>(ei);
        double x[8], y[8], z[8], vx[8], vy[8], vz[8];
        gather_element_nodes(nd, &el.connectivity[8 * e], x, y, z, vx, vy, vz);
        const ElementOutcome out = kernel(e, x, y, z, vx, vy, vz);
        el.time_step[e] = out.time_step;
        dt_min = std::min(dt_min, out.time_step);
        if (out.inverted) first_inverted = std::min<std::int64_t>(first_inverted, ei);
        grew = grew || out.mass_grew;
    }
    return {dt_min, first_inverted < ne ? first_inverted : -1, grew};
}

}  // namespace crushpad::fe
