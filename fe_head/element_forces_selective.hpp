#pragma once
// The element-force loops of the eight-point hexes (ElementFormulation::SelectiveReduced and
// FullyIntegrated):
// the same outputs as the one-point loop (element_forces_one_point.hpp: corner forces, stable
// step, internal and plastic energy, element stress, the loop summary), from 8 integration
// points per element, with the same material-point and viscosity/step kernels
// (element_kernels.hpp). What it shows on the seed meshes is in fe_head/README.md.
#include <cstddef>

#include "fe_head/element_kernels.hpp"
#include "fe_head/material_model.hpp"
#include "fe_head/model.hpp"
#include "fe_head/state.hpp"

namespace crushpad::fe {

/// Exact volume of a trilinear hex (sum of the Gauss weights), or 0 when det J <= 0 (or NaN) at
/// one of its 2 x 2 x 2 Gauss points.
double selective_reduced_volume(const double x[8], const double y[8], const double z[8]);

/// Zeroed point state for `elements` elements.
PointState selective_reduced_points(std::size_t elements);

/// Stress update to t^n (strain increment over dt_strain with the velocities v^(n-1/2) on the
/// geometry x^n) at every integration point, then each element's corner forces f^n, stable step
/// (with mass scaling when controls.mass_scaling_time_step > 0), volume, energies and mean
/// stress. Each element writes only its own entries: bit-identical at any thread count. An
/// element with det J <= 0 at a point gets time_step 0 and is reported in the summary.
ElementLoopSummary selective_reduced_element_forces(const SolverControls& controls,
                                                    const MaterialModel* materials,
                                                    const NodeState& nodes, double dt_strain,
                                                    ElementState& elements, PointState& points);

/// The same for the fully integrated hex without B-bar (ElementFormulation::FullyIntegrated): each
/// point's own volumetric rate and pressure (CalculiX/Abaqus C3D8). The crushable foam's
/// volumetric strain stays the element's, as in the selective-reduced loop.
ElementLoopSummary fully_integrated_element_forces(const SolverControls& controls, const MaterialModel* materials,
                                                   const NodeState& nodes, double dt_strain,
                                                   ElementState& elements, PointState& points);

}  // namespace crushpad::fe
