#pragma once
// What the solver runs: mesh, materials, constraints, a rigid impactor with its contact surface,
// and the numerical controls. head_impact.hpp builds one from a HeadImpactSpec; tests build small
// ones by hand.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "fe_head/contact_search.hpp"
#include "fe_head/impactor.hpp"
#include "fe_head/material.hpp"
#include "fe_head/mesh.hpp"

namespace crushpad::fe {

enum class HourglassForm {
    Viscous,    ///< Flanagan-Belytschko viscous form (LS-DYNA IHQ 1-3 family)
    Stiffness,  ///< Flanagan-Belytschko stiffness form (LS-DYNA IHQ 4-5 family), the default
};

enum class ElementFormulation {
    OnePoint,          ///< one-point hex8 with Flanagan-Belytschko hourglass control, the default
    /// Fully integrated hex8 (2 x 2 x 2 Gauss points) with a mean-dilatation (B-bar) volumetric
    /// part: no hourglass modes, so no hourglass control (the hourglass settings are ignored);
    /// about 3 times the cost per element. For checking hourglass effects (hex8_selective.hpp).
    SelectiveReduced,
    /// Fully integrated hex8 (2 x 2 x 2 Gauss points), every point with its own volumetric strain:
    /// CalculiX's and Abaqus's C3D8, most likely COSMOS/M's 8-node brick. No hourglass modes; it
    /// locks volumetrically as nu -> 0.5 and under J2 plastic flow (too stiff: a smaller crush
    /// and a higher HIC than the converged answer). For comparing with those codes, not for design.
    FullyIntegrated,
};

struct SolverControls {
    double end_time = 0.05;               ///< s, > 0
    double time_step_safety = 0.9;        ///< fraction of the stable step, (0, 1]
    HourglassForm hourglass_form = HourglassForm::Stiffness;
    double hourglass_coefficient = 0.1;   ///< FB epsilon (LS-DYNA QM), [0, 0.5]
    double bulk_viscosity_linear = 0.06;  ///< C1 (LS-DYNA Q2), [0, 1]
    double bulk_viscosity_quadratic = 1.5;  ///< C0 (LS-DYNA Q1), [0, 4]
    double min_time_step = 1e-9;          ///< s: a step below this stops the run, > 0
    /// s, >= 0; 0 = off. Selective mass scaling (LS-DYNA DT2MS < 0): an element whose stable step
    /// times the safety factor would fall below this gets just enough added mass to keep it.
    /// Crushed foam elements flatten and would otherwise shrink the step a hundredfold; their
    /// added mass is reported and momentum is conserved when it is added.
    double mass_scaling_time_step = 0.0;
    ElementFormulation element = ElementFormulation::OnePoint;
    /// Threads of the run's parallel loops, >= 0; 0 = OpenMP's default (omp_get_max_threads()).
    int threads = 0;
    /// Choose between those threads and one by measured speed as the run goes (thread_tuner.hpp).
    bool adaptive_threads = true;

    /// Throws core::ParameterError ("solver.<key>: ...") for a value outside its declaration in
    /// solver_parameters() (head_impact_parameters.hpp), where the ranges above are declared.
    void validate() const;
};

struct ContactControls {
    /// Penalty k = scale * M * A * a / V per contact node: M the P-wave modulus and V the volume
    /// of the element under the node, a its face on the surface, A the node's tributary area
    /// (uniform gap, uniform pressure). 1 makes the contact about as stiff as that element.
    /// (0, 10].
    double penalty_scale = 1.0;
    double friction = 0.0;  ///< Coulomb coefficient, [0, 1]

    /// Throws core::ParameterError ("solver.penalty_scale: ...") for a value out of its range.
    void validate() const;
};

/// Bits of Model::fixed: a fixed degree of freedom keeps its initial velocity (0 for a support,
/// the prescribed value for a driven node).
enum FixedDof : std::uint8_t { fix_x = 1, fix_y = 2, fix_z = 4, fix_all = 7 };

/// Node-to-surface penalty contact between two deformable surfaces (faces as 4 node indices,
/// outward normal by the right-hand rule, e.g. hex8::faces of their elements). Pass 1: the nodes
/// of `a` against the faces of `b`; with two_pass also the nodes of `b` against the faces of `a`
/// (symmetric: neither surface can push through the other where its nodes are sparser).
struct SurfaceContact {
    std::vector<Face> a, b;
    bool two_pass = true;
};

/// A deformable body whose motion is reported as the head's (ImpactorSample): nodes
/// [first_node, end_node) and elements [first_element, end_element) of the mesh.
struct DeformableHead {
    std::int32_t first_node = 0, end_node = 0;
    std::int32_t first_element = 0, end_element = 0;
    /// FixedDof bits of the axes on which the full body's mean motion is zero by symmetry (x, y
    /// under quarter symmetry): those components of the sample are reported as 0.
    std::uint8_t symmetric = 0;
};

struct Model {
    Mesh mesh;
    std::vector<Material> materials;           ///< indexed by mesh.element_material
    std::vector<std::uint8_t> fixed;           ///< per node FixedDof bits; empty = all free
    std::vector<double> vx0, vy0, vz0;         ///< initial nodal velocities; empty = at rest
    std::optional<RigidImpactor> impactor;
    /// Padding faces the impactor can touch (4 node indices each); their nodes are the contact
    /// nodes and share each face's area.
    std::vector<std::array<std::int32_t, 4>> contact_faces;
    /// A rigid backing plane z = backing_z that the impactor itself hits once it has crushed
    /// through the padding (penalty: the sum of the contact nodes' stiffness), and that the
    /// nodes of backing_faces meet from above (penalty of each node from its own elements).
    /// NaN: none.
    double backing_z = std::numeric_limits<double>::quiet_NaN();
    std::vector<Face> backing_faces;              ///< e.g. a deformable head's surface
    std::vector<SurfaceContact> surface_contacts;  ///< between deformable parts
    std::optional<DeformableHead> deformable_head;
    SolverControls controls;
    ContactControls contact;
};

}  // namespace crushpad::fe
