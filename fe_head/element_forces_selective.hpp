#pragma once
// The element-force loop of the selective-reduced hex (ElementFormulation::SelectiveReduced):
// the same outputs as the one-point loop in solver.cpp (corner forces, stable step, internal and
// plastic energy, inverted flag, element stress), from 8 integration points per element.
//
// What it shows on the seed meshes (studies/seed_*.toml, 12.5 mm elements, 6144 in the quarter,
// one thread, December 2026). On both the fully integrated element stops at about 4 ms with an
// integration point inverted in the top layer at the rim of the contact: the crushed padding
// (perfectly plastic J2 foam, or the ideal padding's flat crush stress) has no shear stiffness
// left, a contact node pushes its corner through, and only the one-point element's hourglass
// springs hold such an element together. Up to then, same mesh, same time:
//   ideal padding to 3.9 ms:  peak 108.8 g one-point / 90.3 g selective-reduced, crush 39.4 /
//     38.8 mm; one-point hourglass energy 15.9 J = 18% of its internal energy (the
//     selective-reduced element absorbs the same 87 J internally, without it).
//   rigid foam to 3.6 ms:  peak 10.4 / 8.8 g, crush 39.2 / 38.2 mm; one-point hourglass energy
//     9.1% of internal.
// So on these meshes the hourglass control stiffens the one-point response by 15-20% in peak
// acceleration while it lasts; the full one-point runs (ideal: 116.6 g, HIC 918, 31% hourglass;
// rigid foam: bottoms out, 14% hourglass) carry that error. A larger hourglass coefficient would
// stiffen them further; a finer mesh under the head is the way to smaller hourglass shares.
#include <cstddef>
#include <functional>

#include "fe_head/material_model.hpp"
#include "fe_head/model.hpp"
#include "fe_head/state.hpp"

namespace crushpad::fe {

/// Exact volume of a trilinear hex (sum of the Gauss weights), or 0 when det J <= 0 (or NaN) at
/// one of its 2 x 2 x 2 Gauss points.
double selective_reduced_volume(const double x[8], const double y[8], const double z[8]);

/// Zeroed point state for `elements` elements.
PointState selective_reduced_points(std::size_t elements);

/// Mass scaling hook, called for element e alone (from the parallel loop) when
/// controls.mass_scaling_time_step > 0 and the element's step times the safety factor falls
/// below it: adds the element's mass and rewrites its time_step (the Solver's
/// scale_element_mass). Arguments: e, physical density, wave modulus, characteristic length, and
/// the linear (c1) and quadratic (C0 l |tr d|) bulk-viscosity terms, 0 unless compressing.
using ScaleElementMass =
    std::function<void(std::size_t e, double rho, double modulus, double lch, double c1, double q2)>;

/// Stress update to t^n (strain increment over dt_strain with the velocities v^(n-1/2) on the
/// geometry x^n) at every integration point, then each element's corner forces f^n, stable step,
/// volume, energies and mean stress. Each element writes only its own entries: bit-identical at
/// any thread count. An element with det J <= 0 at a point gets inverted = 1 and time_step 0.
void selective_reduced_element_forces(const SolverControls& controls,
                                      const MaterialModel* materials, const NodeState& nodes,
                                      double dt_strain, ElementState& elements,
                                      PointState& points, const ScaleElementMass& scale_mass);

}  // namespace crushpad::fe
