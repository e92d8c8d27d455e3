#pragma once
// The solver's state in one place, as struct-of-arrays (LULESH's Domain): every field is one
// contiguous array indexed by node or element, so a kernel streams through what it needs and the
// layout can change here alone.
#include <cstdint>
#include <vector>

namespace crushpad::fe {

struct NodeState {
    std::vector<double> x, y, z;      ///< position at t^n (m); advanced at the end of a cycle
    std::vector<double> vx, vy, vz;   ///< velocity at t^(n-1/2) -> t^(n+1/2) during a cycle (m/s)
    std::vector<double> fcx, fcy, fcz;  ///< contact force on the node at t^n (N), 0 off contact
    std::vector<double> mass;         ///< lumped mass (kg): physical + added by mass scaling
    std::vector<double> mass0;        ///< physical lumped mass (kg), fixed
    std::vector<double> scaling_loss;  ///< kinetic energy removed by mass addition (J), with mass scaling
    std::vector<double> inv_mass;     ///< 1 / mass
    std::vector<std::uint8_t> fixed;  ///< FixedDof bits
    std::vector<double> kinetic;      ///< 1/2 m v^(n-1/2).v^(n+1/2), written on energy cycles
    /// Node -> element corners (CSR): corners of node i are corner[corner_begin[i] ..
    /// corner_begin[i+1]), each an index e*8 + k into the element corner-force arrays, ascending.
    std::vector<std::int32_t> corner_begin, corner;
};

struct ElementState {
    std::vector<std::int32_t> connectivity;  ///< 8 nodes per element
    std::vector<std::int32_t> material;      ///< index into the compiled materials
    std::vector<double> sxx, syy, szz, sxy, syz, szx;  ///< committed Cauchy stress at t^n (Pa)
    std::vector<double> hourglass;           ///< 12 per element: stiffness-form Q[a][i] (N)
    std::vector<double> plastic_strain;      ///< J2 equivalent plastic strain, committed
    std::vector<double> volume0, volume;     ///< reference and current volume (m^3)
    std::vector<double> internal_energy;     ///< accumulated stress + bulk-viscosity work (J)
    std::vector<double> hourglass_energy;    ///< accumulated hourglass work (J)
    std::vector<double> plastic_work;        ///< accumulated dissipated work, part of internal (J)
    std::vector<double> time_step;           ///< stable step of the element at t^n (s)
    std::vector<double> added_mass;          ///< mass added by mass scaling (kg), never decreases; empty when off
    std::vector<std::uint8_t> mass_grew;     ///< 1 when added_mass grew this cycle; empty when off
    std::vector<std::uint8_t> inverted;      ///< 1 when the Jacobian went <= 0 (or NaN) this cycle
    std::vector<double> fx, fy, fz;          ///< corner forces on the nodes, 8 per element (N)
};

/// Committed state of the integration points of the selective-reduced hex (ElementFormulation::
/// SelectiveReduced; empty otherwise): 8 points per element, point g of element e at 8 e + g.
/// Written by the element loop each cycle; the ElementState stress and plastic strain then hold
/// the volume-weighted mean over the element's points.
struct PointState {
    std::vector<double> sxx, syy, szz, sxy, syz, szx;  ///< Cauchy stress at t^n (Pa)
    std::vector<double> plastic_strain;                ///< J2 equivalent plastic strain
};

/// The rigid impactor's state (at t^n except the velocity, which is at the half step).
struct ImpactorState {
    double mass = 0.0;
    double x[3] = {0, 0, 0}, v[3] = {0, 0, 0};
    double force[3] = {0, 0, 0};  ///< contact force on the impactor at t^n (N)
};

}  // namespace crushpad::fe
