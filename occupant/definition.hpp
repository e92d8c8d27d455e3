#pragma once
// The sled model laid out for evaluation: geometry, masses and force laws in double (not
// differentiated), the index of every named parameter, the initial posture, and the pulse. Built
// once per SledSpec by define_model(); the templated dynamics (dynamics.hpp) read it.
//
// Formulation: relative (minimal) coordinates over a tree rooted at the pelvis, 14 generalized
// coordinates: pelvis x, z, angle; lumbar axial and shear translation and bending; one rotation
// each at the lumbar-thoracic, lower neck, head-neck, shoulder, elbow, hip, knee and ankle joints.
// The lumbar coordinates carry either a 3-dof bushing (LumbarModel::Bushing: axial and shear
// springs at the lumbar segment's base, a bending joint) or the flexible column
// (LumbarModel::Flexible: the lumbar segment is the column's top plate, its origin the top
// attachment, its coordinates the top's pose relative to the pelvis; the column's loads are the
// generalized forces on them, the thorax is bolted to the plate and LumbarThoracic is locked). The mass matrix is assembled from body Jacobians and solved
// (Cholesky) every evaluation: joints are exact (no penalty constraints, no drift, no stiff
// constraint springs limiting the step), joint loads are generalized forces, and the ODE the
// integrator sees is the flat vector [q, qdot].
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "occupant/cholesky.hpp"
#include "occupant/dummy.hpp"
#include "core/parameter_set.hpp"
#include "occupant/sled_spec.hpp"
#include "occupant/table.hpp"

namespace crushpad::occupant {

using core::ParameterSet;

inline constexpr int dof_count = 14;
enum Dof : int {
    PelvisX, PelvisZ, PelvisAngle, LumbarAxial, LumbarShear, LumbarBend, LumbarThoracic,
    NeckLower, HeadNeck, Shoulder, Elbow, Hip, Knee, Ankle,
};

/// Parent segment of each segment (-1 for the pelvis) and the rotational coordinate of each.
inline constexpr std::array<int, segment_count> segment_parent = {-1, 0, 1, 2, 3, 2, 5, 0, 7, 8};
inline constexpr std::array<int, segment_count> segment_rotation_dof = {
    PelvisAngle, LumbarBend, LumbarThoracic, NeckLower, HeadNeck, Shoulder, Elbow, Hip, Knee, Ankle};

/// The coordinates as a tree (parent coordinate of each, -1 at the root): the pelvis
/// translations and rotation carry every segment, the lumbar translations carry the lumbar
/// subtree (segments 1-6) beneath the pelvis rotation, and each other rotation's parent is its
/// parent segment's rotation. A coordinate moves a subset of the segments its parent moves, and
/// two coordinates off one another's path move no segment in common, so the mass matrix has
/// M(i, j) != 0 (i > j) only where j is an ancestor of i: the pattern tree_cholesky_solve needs.
inline constexpr std::array<int, dof_count> dof_parent = {
    -1, PelvisX, PelvisZ, PelvisAngle, LumbarAxial, LumbarShear, LumbarBend,
    LumbarThoracic, NeckLower, LumbarThoracic, Shoulder, PelvisAngle, Hip, Knee};

namespace detail {
// True when coordinate a is coordinate d or one of its ancestors in dof_parent.
constexpr bool dof_on_path(int a, int d) {
    for (int j = d; j >= 0; j = dof_parent[static_cast<std::size_t>(j)])
        if (j == a) return true;
    return false;
}
// Every segment's rotation coordinate has its parent segment's rotation on its path, and the
// lumbar subtree's has the lumbar translations: the tree of dof_parent is the model's.
constexpr bool dof_tree_matches_segments() {
    for (std::size_t s = 1; s < segment_parent.size(); ++s) {
        const int dof = segment_rotation_dof[s];
        const int up = segment_rotation_dof[static_cast<std::size_t>(segment_parent[s])];
        if (!dof_on_path(up, dof) || dof_parent[static_cast<std::size_t>(dof)] >= dof) return false;
    }
    return dof_on_path(PelvisZ, PelvisAngle) && dof_on_path(LumbarAxial, LumbarBend) &&
           dof_on_path(LumbarShear, LumbarBend) && !dof_on_path(LumbarAxial, Hip);
}
}  // namespace detail
static_assert(detail::dof_tree_matches_segments(), "dof_parent must be the coordinate tree of the segments");
/// dof_parent's ancestor lists, for the mass-matrix solve.
inline constexpr TreePaths<dof_count> dof_paths{dof_parent};

/// Joint i of joint_names() drives segment i+1's rotation; flexion is +1 or -1 times the
/// coordinate (spine and neck flex clockwise seen from the right, limbs counter-clockwise,
/// the knee clockwise).
inline constexpr std::array<int, 9> joint_flexion_sign = {-1, -1, -1, -1, 1, 1, 1, -1, 1};

/// A segment's contact ellipse against a straight surface.
struct SurfaceContact {
    std::string name;      ///< "<surface>/<segment>"
    int segment = 0;
    std::array<double, 2> p0{}, tangent{}, normal{};
    double length = 0.0;
    Table law;             ///< force (N) against penetration (m): flesh in series with cushion
    double law_range = 0.0;  ///< m: the penetration up to which law is data, not extrapolation
    std::size_t param = 0; ///< index of "<surface>.stiffness_scale"; +1 damping, +2 friction, +3 unload_set
    bool pan = false;      ///< on the seat pan (under its energy absorber, ModelDefinition::pan_contacts)
};

/// Head (as a sphere) against a leg segment's capsule: the child lap-belt head strike.
struct HeadLegContact {
    std::string name;      ///< "head/upper_leg", "head/lower_leg"
    int leg = 0;           ///< UpperLeg or LowerLeg
    double radius_sum = 0.0;
    Table law;
    double law_range = 0.0;  ///< m: the penetration up to which law is data, not extrapolation
    std::size_t param = 0; ///< "head_legs.stiffness_scale"; +1 damping, +2 unload_set
};

struct BeltElement {
    std::string name;      ///< "lap_belt", "shoulder_belt", "crotch_strap"
    int segment = 0;
    std::array<double, 2> anchor{}, point{};  ///< anchor in the seat frame, point in the segment
    double strands = 1.0;
    Table webbing;         ///< force per strand (N) against strain
    std::size_t param = 0; ///< "<belt>.stiffness_scale"; +1 slack, +2 pretension, +3 damping, +4 unload_set
};

struct ModelDefinition {
    std::array<double, segment_count> mass{}, inertia{};
    std::array<std::array<double, 2>, segment_count> com{};      ///< segment frame
    std::array<std::array<double, 2>, segment_count> joint{};    ///< proximal joint in parent frame
    std::array<Ellipse, segment_count> ellipse{};
    std::array<std::array<double, 2>, segment_count> tip{};      ///< distal end drawn, segment frame
    std::array<double, 2> lumbar_base{};   ///< pelvis frame: base of the lumbar spine (load cell), m
    std::array<double, 2> lumbar_axis{};   ///< unit, pelvis frame (axial direction, up the spine)
    std::array<double, 2> lumbar_shear{};  ///< unit, pelvis frame (axial turned -90 deg: forward)
    std::array<double, dof_count> q0{};    ///< initial coordinates (seated posture, placed)
    std::array<double, segment_count> posture{};  ///< absolute seated angles, rad
    std::array<std::array<std::size_t, 10>, 9> joint_param{};  ///< [joint][property] index
    std::array<std::size_t, 4> lumbar_param{};  ///< axial k, axial c, shear k, shear c
    LumbarModel lumbar_model = LumbarModel::Bushing;
    LumbarColumnGeometry column_geometry;        ///< flexible: reference shape and elements
    /// flexible: indices of lumbar.column.* in lumbar_column_parameter_names() order
    std::array<std::size_t, 7> column_param{};
    std::vector<SurfaceContact> contacts;
    /// The seat pan's energy absorber: the pan's contacts (indices into contacts) and the index of
    /// "seat_pan.stroke_load" (+1 "seat_pan.stroke_limit"); no pan, no absorber (empty).
    std::vector<std::size_t> pan_contacts;
    std::size_t stroke_param = 0;
    std::vector<HeadLegContact> head_legs;
    std::vector<BeltElement> belts;
    double pitch = 0.0;                    ///< rad
    std::function<double(double)> pulse;   ///< sled deceleration (m/s^2) at t >= 0
    double pulse_duration = 0.0;           ///< s
    double total_mass = 0.0;               ///< kg
    double gravity = 9.80665;              ///< m/s^2
};

/// The flexible column's named parameters, "lumbar.column." + each of: axial_rigidity (E A, N),
/// bending_stiffness (E I / L, N m/rad, L the column's length), shear_rigidity (k G A, N),
/// mooney_ratio, viscous_time (s), cable_stiffness (N/m), cable_pretension (N): the fields of
/// LumbarColumnProperties in order (bending_rigidity = bending_stiffness L).
const std::array<const char*, 7>& lumbar_column_parameter_names();

/// The column a flexible spec runs: spec.lumbar_column, or the dummy's (Dummy::lumbar_column,
/// beside its data file). ParameterError keyed "lumbar.model" when there is none.
LumbarColumnData lumbar_column_of(const SledSpec& spec);

/// All named parameters of a spec with their defaults (the dummy's joint and lumbar properties,
/// then with the flexible spine the column's lumbar.column.*, per surface
/// "<surface>.stiffness_scale|damping|friction|unload_set", the seat pan's absorber
/// "seat_pan.stroke_load|stroke_limit", "head_legs.*", per belt
/// "<belt>.stiffness_scale|slack|pretension|damping|unload_set"), overrides applied.
ParameterSet parameter_set(const SledSpec& spec);

/// Lays out the model of a validated spec; parameter indices refer to parameter_set(spec).
ModelDefinition define_model(const SledSpec& spec);

/// The force-penetration law of two compliant layers in series (both start at 0, increase).
Table series_law(const Table& a, const Table& b);

}  // namespace crushpad::occupant
