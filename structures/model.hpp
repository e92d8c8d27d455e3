#pragma once
// The discrete model a solver runs: a Frame (frame.hpp) turned into degrees of freedom and
// components under one of three formulations on the same geometry:
//
//   PlasticHinge   every member is a rigid link; joints of kind Hinge are moment-rotation springs
//                  (plastic_hinge.hpp); other joints rigid. The seed's Dynamic Analysis Program
//                  model (7.2-7.4).
//   RigidFlexible  members with `flexible` = true are elastic co-rotational beams (`elements`
//                  per member), the others rigid links; hinges are springs (seed 7.7, RIFLEX).
//   BeamFE         every member is co-rotational fibre beams with the bilinear von Mises material;
//                  hinges are continuous joints and plasticity forms in the fibres (seed 7.5,
//                  COSMOS/M).
//
// Degrees of freedom: the displacement (ux, uy) of every free node, and one rotation per group of
// beam ends rigidly joined at a node (interior beam nodes have their own). A rigid link carries no
// rotation: its angle is its chord's, from its end nodes, and its length is held by a constraint;
// where a rigid link is rigidly joined to something else an angle constraint holds the joint.
// Rigid links have the exact mass matrix of a uniform bar, m/6 [[2, 1], [1, 2]] per direction on
// their end nodes; beams a lumped (HRZ) mass, m/2 per node and m L^2 / 78 rotary, plus the
// section's rotary inertia rho I L / 2 per node.
//
// State lives in struct-of-arrays here (the model is const once built; `State` holds what
// changes). Every array says when it changes.
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "structures/corotational_beam.hpp"
#include "structures/frame.hpp"

namespace crushpad::structures {

enum class Formulation { PlasticHinge, RigidFlexible, BeamFE };
std::string_view formulation_name(Formulation formulation);  ///< "plastic_hinge", ...

struct ModelOptions {
    Formulation formulation = Formulation::BeamFE;
    bool elastic = false;  ///< materials and hinges never yield (the seed's linear analyses)
};

/// The source of an angle: a rotation dof, the chord of a rigid link, or the ground (0).
struct AngleRef {
    enum class Kind { Ground, Rotation, Chord };
    Kind kind = Kind::Ground;
    int index = -1;  ///< the dof (Rotation) or the rigid link (Chord)
};

/// Fibre layout and law of one member's section.
struct SectionData {
    std::vector<double> y, area;  ///< fibres
    Bilinear1D law;
    double area_total = 0.0, second_moment = 0.0, elastic_modulus = 0.0, half_depth = 0.0;
    double fibre_area = 0.0, fibre_first_moment = 0.0, fibre_second_moment = 0.0;
    FibreSection view() const {
        return {y.data(), area.data(), static_cast<int>(y.size()), law, fibre_area, fibre_second_moment, fibre_first_moment};
    }
};

/// Beam elements, struct of arrays. Fixed at build.
struct BeamElements {
    std::vector<int> node_i, node_j;  ///< model nodes
    std::vector<int> rot_i, rot_j;    ///< rotation dofs (-1: fixed)
    std::vector<BeamGeometry> geometry;
    std::vector<int> member;          ///< frame member
    std::vector<int> section;         ///< into Model::sections
    std::vector<int> fibre_offset;    ///< first fibre state (3 points x fibres per element)
    std::size_t size() const { return node_i.size(); }
};

struct RigidLink {
    int node_i = -1, node_j = -1;
    double length = 0.0, angle = 0.0;  ///< at rest, m and rad
    double mass = 0.0;                 ///< kg
    int member = -1;
};

/// A moment-rotation spring between two angle sources: rotation = angle(a) - angle(b).
struct Spring {
    AngleRef a, b;
    Bilinear1D law;
    int joint = -1;  ///< frame joint
};

/// angle(a) - angle(b) = 0.
struct AngleConstraint {
    AngleRef a, b;
};

struct ModelLoad {
    int dof_x = -1, dof_y = -1;
    double fx = 0.0, fy = 0.0, moment = 0.0;
    AngleRef moment_on;
    LoadHistory history;
};

struct ModelDamper {
    int dof_x = -1, dof_y = -1, node = -1;
    double ex = 1.0, ey = 0.0;  ///< unit direction
    DampingLaw law;
    int count = 1;
};

struct Model {
    Formulation formulation = Formulation::BeamFE;
    int dof_count = 0;
    int frame_node_count = 0;
    // Nodes: the frame's first (same indices), then interior beam nodes. Fixed at build.
    std::vector<double> x0, y0;
    std::vector<int> dof_x, dof_y;   ///< -1: fixed by a support
    std::vector<AngleRef> node_angle;  ///< the angle reported as a node's rotation
    std::vector<std::string> node_names;  ///< frame nodes: the frame's name, or "n<i>"
    std::vector<SectionData> sections;
    BeamElements beams;
    std::vector<RigidLink> links;
    std::vector<Spring> springs;
    std::vector<AngleConstraint> angle_constraints;
    std::vector<int> joint_spring;     ///< frame joint -> spring (-1 in BeamFE / Pin)
    std::vector<int> joint_element;    ///< frame joint -> the member_a element at the node (beams)
    std::vector<int> joint_point;      ///< ... and its Lobatto point there (0 or 2)
    std::vector<std::string> joint_names;
    std::vector<int> member_first_element, member_element_count;  ///< beams of each frame member
    std::vector<double> beam_mass;     ///< mass of each beam element, kg
    // Mass. Fixed at build. Diagonal (lumped) unless rigid links couple their end nodes.
    bool diagonal_mass = true;
    Eigen::VectorXd mass_diagonal;
    Eigen::MatrixXd mass_matrix;       ///< the full matrix (always filled), kg / kg m^2
    Eigen::VectorXd mass_x, mass_y;    ///< M e_x, M e_y: the body force of a unit acceleration
    double total_mass = 0.0;
    // Loading. Fixed at build.
    std::vector<ModelLoad> loads;
    std::vector<ModelDamper> dampers;
    double gravity_x = 0.0, gravity_y = 0.0;
    core::TimeSeries base_acceleration_x, base_acceleration_y;
    // Initial velocity (before projection onto the constraints) and the largest disagreement
    // between member velocities that share a node (m/s): a check of seed-style body velocities.
    Eigen::VectorXd initial_velocity;
    double initial_velocity_mismatch = 0.0;
    std::size_t fibre_state_count = 0;

    int constraint_count() const { return static_cast<int>(links.size() + angle_constraints.size()); }
    /// The acceleration every mass feels at time t (gravity minus the base acceleration), m/s^2.
    void body_acceleration(double t, double& ax, double& ay) const;
};

/// Builds the model; throws Error for an invalid frame (validate(frame)) or connections that
/// contradict each other, naming the joint and the node.
Model build_model(const Frame& frame, const ModelOptions& options);

/// What changes during a run: displacements, velocities and the committed/trial plastic states.
struct State {
    Eigen::VectorXd q;  ///< displacements (m) and rotations (rad) from rest; every step
    Eigen::VectorXd v;  ///< velocities; every step
    std::vector<PlasticState1D> fibres, fibres_trial;    ///< committed at each accepted step
    std::vector<PlasticState1D> springs, springs_trial;  ///< committed at each accepted step
    void commit() {
        std::copy(fibres_trial.begin(), fibres_trial.end(), fibres.begin());
        std::copy(springs_trial.begin(), springs_trial.end(), springs.begin());
    }
};
State initial_state(const Model& model);

/// Internal forces and what goes with them at displacement q, from the committed states.
struct Evaluation {
    Eigen::VectorXd internal;            ///< f_int(q)
    Eigen::MatrixXd tangent;             ///< d f_int / dq (when asked)
    std::vector<double> beam_axial, beam_moment;   ///< N, M at 3 points per element
    std::vector<double> spring_rotation, spring_moment;
};
void evaluate_internal(const Model& model, const Eigen::VectorXd& q, State& state,
                       bool with_tangent, Evaluation& out);

/// Constraint values g(q) (length: m, angle: rad), their Jacobian G and, when lambda is given,
/// sum_k lambda_k d^2 g_k / dq^2 added to `hessian_sum`.
void evaluate_constraints(const Model& model, const Eigen::VectorXd& q, Eigen::VectorXd& g,
                          Eigen::MatrixXd* jacobian, const Eigen::VectorXd* lambda = nullptr,
                          Eigen::MatrixXd* hessian_sum = nullptr);

/// The model linearised at rest on the null space of its constraints: what the stable time step
/// and the natural frequencies are computed on.
struct RestLinearisation {
    Eigen::MatrixXd null_space;  ///< orthonormal basis N of the null space of G (n x (n - rank G))
    Eigen::MatrixXd stiffness;   ///< N' (K + K') / 2 N, K the tangent at rest
};
RestLinearisation linearise_at_rest(const Model& model);

/// Applied nodal loads, each scaled by factor(load) (statics: the load factor; dynamics: the
/// history at t). Moments on rigid-link chords depend on q: their stiffness goes to `tangent`.
void applied_loads(const Model& model, const Eigen::VectorXd& q, const std::vector<double>& factors,
                   Eigen::VectorXd& force, Eigen::MatrixXd* tangent = nullptr);

/// Angle of a source at q (rad, from rest).
double angle_of(const Model& model, const AngleRef& ref, const Eigen::VectorXd& q);

/// Position of a model node at q.
inline double node_ux(const Model& m, const Eigen::VectorXd& q, int n) { return m.dof_x[n] >= 0 ? q[m.dof_x[n]] : 0.0; }
inline double node_uy(const Model& m, const Eigen::VectorXd& q, int n) { return m.dof_y[n] >= 0 ? q[m.dof_y[n]] : 0.0; }

}  // namespace crushpad::structures
