#pragma once
// The equations of motion of the sled model, templated on the scalar (double, or ceres::Jet for
// exact parameter derivatives). State y = [q (14), qdot (14)], written in the seat frame, which
// translates with the sled without rotating: every body feels gravity (lab frame, turned by the
// pitch) minus the seat frame's acceleration. derivative() assembles M(q) from the body
// Jacobians, the generalized forces (gravity and pulse, velocity-product terms, joints, lumbar
// bushing or column, contacts, belts) and solves M qddot = Q by the tree's LTL factorization.
//
// History (maximum penetration or strain, for the unloading branches) is committed after each
// accepted step, never inside a stage, so a step's stages all see the same law. While settling
// the laws stay on their loading branches (elastic), so the settled pose is an equilibrium of
// the laws the test starts from.
//
// Flexible lumbar spine (LumbarModel::Flexible, occupant/LUMBAR.md): the column is kineto-static.
// Every stage evaluates it at the stage's top pose (LumbarAxial, LumbarShear, LumbarBend - q0)
// warm-started from the column state committed with the last accepted step (commit()), so a
// stage is a function of (y, committed state) and runs repeat bit for bit; the column's top
// loads are the generalized forces on the three lumbar coordinates (its loads on the pelvis and
// on the plate are in equilibrium, so the pelvis coordinates get none). Its properties are the
// named parameters lumbar.column.* (T: a Jet run differentiates them); the committed state is
// double and solved from the state's values, so a Jet run's values are a double run's.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <type_traits>
#include <vector>

#include <Eigen/Dense>

#include "core/assert.hpp"
#include "core/error.hpp"
#include "occupant/cholesky.hpp"
#include "occupant/definition.hpp"
#include "occupant/force_laws.hpp"
#include "occupant/kinematics.hpp"
#include "occupant/lumbar_column.hpp"

namespace crushpad::occupant {

/// The run's extremes that say whether its laws stayed in their tables (occupant/sled_quality.hpp).
struct RunExtremes {
    std::vector<double> contact_depth;   ///< largest penetration of each surface contact, m
    std::vector<double> head_leg_depth;  ///< of each head-to-leg contact, m
    std::vector<double> belt_strain;     ///< largest strain of each belt element
    std::array<double, 9> joint_overtravel{};  ///< largest travel past a stop of each joint, rad
};

/// The flexible column's end loads when they come from outside rather than from the
/// kineto-static column (the dynamic-column check, lumbar_coupling_check.hpp), in the column's
/// base frame: x along the lumbar axis, z = x turned +90 deg, moments counter-clockwise.
template <class T>
struct LumbarEndLoads {
    std::array<T, 3> on_top{};     ///< on the top plate (LumbarSpine) at its origin, the top attachment
    std::array<T, 3> on_pelvis{};  ///< on the pelvis at the base attachment (lumbar_base)
    T compression{}, shear{}, moment{};  ///< the load cell, as Loads reports it
};

/// Loads the model computes at one instant (filled on request by derivative()).
template <class T>
struct Loads {
    Kinematics<T> kinematics;             ///< with the solved accelerations (seat frame)
    Vec2<T> frame_acceleration;           ///< seat frame's acceleration in itself, m/s^2
    T lumbar_compression{}, lumbar_shear{}, lumbar_moment{};  ///< on the spine from the pelvis
    T lumbar_strain_energy{};             ///< flexible column: rubber and cable, J (bushing: 0)
    std::vector<T> belt_force;            ///< total of each element's strands, N
    std::vector<T> contact_force;         ///< normal force of each surface contact, N
    std::vector<T> head_leg_force;        ///< N
    T pan_stroke{};                       ///< the seat pan absorber's stroke, m (0 without one)
    std::array<Vec2<T>, segment_count> external;  ///< contact and belt forces on each segment
};

template <class T>
class Dynamics {
public:
    /// params: values in the order of parameter_set(spec); kept by pointer (must outlive this).
    /// With the flexible spine the column is built from the lumbar.column.* values (Error if they
    /// do not make a column) and LumbarThoracic is locked (the thorax is bolted to the top plate).
    Dynamics(const ModelDefinition& m, const T* params) : m_(m), p_(params) {
        contact_max_.assign(m.contacts.size(), T(0.0));
        head_leg_max_.assign(m.head_legs.size(), T(0.0));
        belt_max_.assign(m.belts.size(), T(0.0));
        rest_length_.assign(m.belts.size(), T(0.0));
        if (m.lumbar_model == LumbarModel::Flexible) {
            const auto& ix = m.column_param;
            const LumbarColumnProperties<T> p{params[ix[0]], params[ix[1]] * m.column_geometry.length, params[ix[2]],
                                              params[ix[3]], params[ix[4]], params[ix[5]], params[ix[6]]};
            column_.emplace(m.column_geometry, p);
            if constexpr (!std::is_same_v<T, double>) {
                using lumbar_detail::value_of;
                const LumbarColumnProperties<double> v{value_of(p.axial_rigidity), value_of(p.bending_rigidity),
                                                       value_of(p.shear_rigidity), value_of(p.mooney_ratio),
                                                       value_of(p.viscous_time),   value_of(p.cable_stiffness),
                                                       value_of(p.cable_pretension)};
                column_value_.emplace(m.column_geometry, v);
            }
            column_state_ = value_column().rest_state();
            locked_[LumbarThoracic] = true;
        }
    }

    /// Gravity-only settling with mass-proportional damping (no pulse, belts loose), or the test.
    void set_settling(bool settling) { settling_ = settling; }

    /// Holds a coordinate at its current value (its acceleration is zero; start it at rest): a
    /// fixed-base rig, e.g. a pelvis bolted down for a component test or a pendulum check.
    void lock(int dof) { locked_[static_cast<std::size_t>(dof)] = true; }

    /// Belts take their rest lengths from the current posture, slack and pretension.
    void fasten_belts(const State<T>& y) {
        Kinematics<T> k;
        compute_kinematics<T>(m_, y.data(), y.data() + dof_count, nullptr, k);
        for (std::size_t b = 0; b < m_.belts.size(); ++b) {
            const BeltElement& e = m_.belts[b];
            const T length = (k.point(e.segment, e.point) -
                              Vec2<T>(T(e.anchor[0]), T(e.anchor[1]))).norm();
            const T* bp = p_ + e.param;
            // Strain at which the scaled webbing carries the pretension.
            const T pre_strain = e.webbing.inverse(T(quotient(bp[2], bp[0])));
            rest_length_[b] = quotient(T(length + bp[1]), T(T(1.0) + pre_strain));
            belt_max_[b] = T(0.0);
        }
        belts_fastened_ = true;
    }

    /// Starts the unloading histories afresh from the current state (after settling).
    void reset_history(const State<T>& y) {
        std::fill(contact_max_.begin(), contact_max_.end(), T(0.0));
        std::fill(head_leg_max_.begin(), head_leg_max_.end(), T(0.0));
        overtravel_max_.fill(0.0);
        stroke_ = T(0.0);
        commit(y);
    }

    /// Accepts a step at time t: the largest penetrations and strains so far, and the flexible
    /// column's equilibrium at y (the next step's warm start). Error if the column has none.
    void commit(const State<T>& y, double t = std::numeric_limits<double>::quiet_NaN()) {
        Kinematics<T> k;
        compute_kinematics<T>(m_, y.data(), y.data() + dof_count, nullptr, k);
        if (!settling_) update_stroke(k);
        for (std::size_t c = 0; c < m_.contacts.size(); ++c) {
            Vec2<T> p;
            T d, s;
            ellipse_line(m_, k, m_.contacts[c], p, d, s);
            d -= stroke_of(c);
            if (d > contact_max_[c]) contact_max_[c] = d;
        }
        for (std::size_t c = 0; c < m_.head_legs.size(); ++c) {
            Vec2<T> h, a;
            T d;
            head_leg(m_, k, m_.head_legs[c], h, a, d);
            if (d > head_leg_max_[c]) head_leg_max_[c] = d;
        }
        if (belts_fastened_)
            for (std::size_t b = 0; b < m_.belts.size(); ++b) {
                const T strain = belt_strain(k, b);
                if (strain > belt_max_[b]) belt_max_[b] = strain;
            }
        if (!settling_) track_overtravel(y.data());
        if (column_) {
            using lumbar_detail::value_of;
            const LumbarEndPose<double> pose = column_pose(value_of(y[LumbarAxial]), value_of(y[LumbarShear]),
                                                           value_of(y[LumbarBend]));
            const LumbarColumnLoads<double> c =
                value_column().evaluate(pose, LumbarEndPose<double>{}, column_state_, &column_state_);
            if (!c.converged) column_failure(t, pose);
        }
    }

    /// dy/dt at time t (pulse time; t < 0 while settling). Fills loads when given.
    void derivative(double t, const State<T>& y, State<T>& dy, Loads<T>* loads = nullptr) const {
        solve(t, y, nullptr, dy, loads);
    }

    /// dy/dt with the flexible column's end loads given (the dynamic-column check); the
    /// kineto-static column is not evaluated.
    void derivative(double t, const State<T>& y, const LumbarEndLoads<T>& ends, State<T>& dy,
                    Loads<T>* loads = nullptr) const {
        solve(t, y, &ends, dy, loads);
    }

    const ModelDefinition& definition() const { return m_; }
    /// Damping rate of the settling phase, 1/s (mass-proportional: about critical for the
    /// seated modes near 10 rad/s; the stiff contact modes keep their own damping).
    static constexpr double settling_damping = 20.0;

    /// Flexible spine: the column (properties in T) and the state committed with the last step.
    const LumbarColumn<T>* column() const { return column_ ? &*column_ : nullptr; }
    const LumbarColumnState& column_state() const { return column_state_; }

    /// The largest penetrations, belt strains and joint travels past their stops of the accepted
    /// steps since the pulse began (values, for the run-quality checks).
    RunExtremes extremes() const {
        using lumbar_detail::value_of;
        RunExtremes e;
        for (const T& d : contact_max_) e.contact_depth.push_back(value_of(d));
        for (const T& d : head_leg_max_) e.head_leg_depth.push_back(value_of(d));
        for (const T& d : belt_max_) e.belt_strain.push_back(value_of(d));
        e.joint_overtravel = overtravel_max_;
        return e;
    }

private:
    void solve(double t, const State<T>& y, const LumbarEndLoads<T>* ends, State<T>& dy, Loads<T>* loads) const {
        const T* q = y.data();
        const T* qd = y.data() + dof_count;
        Kinematics<T> k;
        compute_kinematics<T>(m_, q, qd, nullptr, k);

        // Body force per unit mass in the seat frame: gravity minus the frame's acceleration.
        const double pitch = m_.pitch;
        const double a_sled = (!settling_ && t >= 0.0) ? m_.pulse(t) : 0.0;
        // The sled decelerates along its travel, which is (cos p, -sin p) in the pitched seat frame.
        const Vec2<double> frame_acc(-a_sled * std::cos(pitch), a_sled * std::sin(pitch));
        const Vec2<double> gravity(-m_.gravity * std::sin(pitch), -m_.gravity * std::cos(pitch));
        const Vec2<double> body_force = gravity - frame_acc;

        Eigen::Matrix<T, dof_count, dof_count> M;
        M.setZero();
        std::array<T, dof_count> Q;
        Q.fill(T(0.0));
        for (int i = 0; i < segment_count; ++i) assemble_segment(k, i, body_force, M, Q);

        std::array<Vec2<T>, segment_count> external;
        external.fill(Vec2<T>(T(0.0), T(0.0)));
        add_joint_loads(t, q, qd, Q, loads, ends != nullptr);
        if (ends) add_column_ends(k, *ends, Q, loads);
        add_contacts(k, Q, external, loads);
        add_belts(k, Q, external, loads);

        Eigen::Matrix<T, dof_count, 1> rhs;
        for (int j = 0; j < dof_count; ++j) rhs[j] = Q[static_cast<std::size_t>(j)];
        if (settling_) {  // rhs -= c M qd, from M's tree pattern (in one order for double and Jet)
            Eigen::Matrix<T, dof_count, 1> mv;
            for (int i = 0; i < dof_count; ++i) mv[i] = M(i, i) * qd[i];
            for (int i = 0; i < dof_count; ++i)
                for (int a = 0; a < dof_paths.depth[static_cast<std::size_t>(i)]; ++a) {
                    const int j = dof_paths.ancestor[static_cast<std::size_t>(i * dof_count + a)];
                    mv[i] += M(i, j) * qd[j];
                    mv[j] += M(i, j) * qd[i];
                }
            for (int i = 0; i < dof_count; ++i) rhs[i] -= T(settling_damping) * mv[i];
        }
        for (int j = 0; j < dof_count; ++j)
            if (locked_[static_cast<std::size_t>(j)]) {
                M.row(j).setZero();
                M.col(j).setZero();
                M(j, j) = T(1.0);
                rhs[j] = T(0.0);
            }
                const Eigen::Matrix<T, dof_count, 1> qdd = tree_cholesky_solve<T, dof_count, dof_paths>(M, rhs);
        for (int j = 0; j < dof_count; ++j) {
            dy[static_cast<std::size_t>(j)] = qd[j];
            dy[static_cast<std::size_t>(j + dof_count)] = qdd[j];
        }
        if (loads) {
            compute_kinematics<T>(m_, q, qd, qdd.data(), loads->kinematics);
            loads->frame_acceleration = Vec2<T>(T(frame_acc.x()), T(frame_acc.y()));
            loads->external = external;
        }
    }

    /// The column's top pose from the lumbar coordinates (relative to rest).
    template <class S>
    LumbarEndPose<S> column_pose(const S& axial, const S& shear, const S& bend) const {
        return {axial, shear, bend - m_.q0[LumbarBend]};
    }

    const LumbarColumn<double>& value_column() const {
        if constexpr (std::is_same_v<T, double>) return *column_;
        else return *column_value_;
    }

    [[noreturn]] static void column_failure(double t, const LumbarEndPose<double>& pose) {
        std::ostringstream s;
        s << "flexible lumbar column: no equilibrium found";
        if (std::isfinite(t)) s << " at t = " << t << " s";
        s << " for the top pose axial " << pose.axial << " m, shear " << pose.shear << " m, bend " << pose.bend
          << " rad (the state is not finite, or the column buckled beyond what its Newton continuation follows)";
        throw Error(s.str());
    }

    // The given end loads (LumbarEndLoads) as generalized forces: point forces and torques on the
    // top plate and on the pelvis.
    void add_column_ends(const Kinematics<T>& k, const LumbarEndLoads<T>& e, std::array<T, dof_count>& Q,
                         Loads<T>* loads) const {
        const Vec2<T>& x = k.lumbar_axis;
        const Vec2<T> z = perp(x);
        add_point_force(k, LumbarSpine, k.origin[LumbarSpine], Vec2<T>(e.on_top[0] * x + e.on_top[1] * z), Q.data());
        Q[LumbarBend] += e.on_top[2];
        Q[PelvisAngle] += e.on_top[2];
        add_point_force(k, Pelvis, k.point(Pelvis, m_.lumbar_base), Vec2<T>(e.on_pelvis[0] * x + e.on_pelvis[1] * z),
                        Q.data());
        Q[PelvisAngle] += e.on_pelvis[2];
        if (loads) {
            loads->lumbar_compression = e.compression;
            loads->lumbar_shear = e.shear;
            loads->lumbar_moment = e.moment;
        }
    }

    // Mass matrix and inertial/body forces of segment i.
    void assemble_segment(const Kinematics<T>& k, int i, const Vec2<double>& body_force,
                          Eigen::Matrix<T, dof_count, dof_count>& M, std::array<T, dof_count>& Q) const {
        const auto u = static_cast<std::size_t>(i);
        const Vec2<T> c = k.point(i, m_.com[u]);
        std::array<int, dof_count> idx{};
        std::array<Vec2<T>, dof_count> col;
        std::array<double, dof_count> rot{};
        int n = 0;
        idx[n] = PelvisX; col[n] = Vec2<T>(T(1.0), T(0.0)); rot[n++] = 0.0;
        idx[n] = PelvisZ; col[n] = Vec2<T>(T(0.0), T(1.0)); rot[n++] = 0.0;
        for (int s = i; s >= 0; s = segment_parent[static_cast<std::size_t>(s)]) {
            idx[n] = segment_rotation_dof[static_cast<std::size_t>(s)];
            col[n] = perp(Vec2<T>(c - k.origin[static_cast<std::size_t>(s)]));
            rot[n++] = 1.0;
        }
        if (in_lumbar_subtree[u]) {
            idx[n] = LumbarAxial; col[n] = k.lumbar_axis; rot[n++] = 0.0;
            idx[n] = LumbarShear; col[n] = k.lumbar_shear; rot[n++] = 0.0;
        }
        const double mass = m_.mass[u], inertia = m_.inertia[u];
        // Lower triangle only (the factorization reads no other part), each pair of the segment's
        // coordinates once; the pairs all lie on one path of dof_parent (tree_cholesky_solve).
        for (int a = 0; a < n; ++a)
            for (int b = 0; b <= a; ++b) {
                const int r = std::max(idx[a], idx[b]), c = std::min(idx[a], idx[b]);
                CRUSHPAD_ASSERT(detail::dof_on_path(c, r));
                M(r, c) += mass * col[a].dot(col[b]) + inertia * rot[a] * rot[b];
            }
        // Gravity and pulse, less the velocity-product (bias) acceleration of the centre of mass.
        const Vec2<T> bias = k.point_acceleration(i, m_.com[u]);
        const Vec2<T> f = mass * (Vec2<T>(T(body_force.x()), T(body_force.y())) - bias);
        for (int a = 0; a < n; ++a) Q[static_cast<std::size_t>(idx[a])] += col[a].dot(f);
    }

    // Rotational joints, and the lumbar bushing or the kineto-static column (none when the
    // column's end loads are given: ends_given).
    void add_joint_loads(double t, const T* q, const T* qd, std::array<T, dof_count>& Q, Loads<T>* loads,
                         bool ends_given) const {
        const bool flexible = column_.has_value();
        for (std::size_t j = 0; j < 9; ++j) {
            if (flexible && j == 0) continue;  // the column carries the bending at the pelvis
            const int dof = segment_rotation_dof[j + 1];
            const double sign = joint_flexion_sign[j];
            const T x = sign * (q[dof] - m_.q0[static_cast<std::size_t>(dof)]);
            const T tau = sign * joint_torque(p_, m_.joint_param[j], x, T(sign * qd[dof]));
            Q[static_cast<std::size_t>(dof)] += tau;
            if (loads && j == 0) loads->lumbar_moment = tau;
        }
        if (flexible) {
            if (ends_given) return;
            const LumbarColumnLoads<T> c = column_->evaluate(column_pose(q[LumbarAxial], q[LumbarShear], q[LumbarBend]),
                                                             {qd[LumbarAxial], qd[LumbarShear], qd[LumbarBend]},
                                                             column_state_);
            if (!c.converged) {
                using lumbar_detail::value_of;
                column_failure(t, column_pose(value_of(q[LumbarAxial]), value_of(q[LumbarShear]), value_of(q[LumbarBend])));
            }
            Q[LumbarAxial] += c.top[0];
            Q[LumbarShear] += c.top[1];
            Q[LumbarBend] += c.top[2];
            if (loads) {
                loads->lumbar_compression = c.compression;
                loads->lumbar_shear = c.shear;
                loads->lumbar_moment = c.moment;
                loads->lumbar_strain_energy = c.strain_energy;
            }
            return;
        }
        const auto& lp = m_.lumbar_param;
        const T axial = -p_[lp[0]] * q[LumbarAxial] - p_[lp[1]] * qd[LumbarAxial];
        const T shear = -p_[lp[2]] * q[LumbarShear] - p_[lp[3]] * qd[LumbarShear];
        Q[LumbarAxial] += axial;
        Q[LumbarShear] += shear;
        if (loads) {
            loads->lumbar_compression = axial;  // pushes the spine up its axis when compressed
            loads->lumbar_shear = shear;
        }
    }

    // The seat pan absorber's committed stroke under contact c (0 for every other contact).
    T stroke_of(std::size_t c) const { return m_.contacts[c].pan ? stroke_ : T(0.0); }

    // Normal force of surface contact c (0 when apart), with its point, normal and point velocity.
    T contact_normal_force(const Kinematics<T>& k, std::size_t c, Vec2<T>& p, Vec2<T>& n, Vec2<T>& v) const {
        const SurfaceContact& sc = m_.contacts[c];
        T d, s;
        ellipse_line(m_, k, sc, p, d, s, &n);
        d -= stroke_of(c);  // the pan has moved down by its stroke
        if (!(d > 0.0)) return T(0.0);
        const T* cp = p_ + sc.param;
        v = k.point_velocity(sc.segment, p);
        const T rate = -n.dot(v);
        const T dmax = (!settling_ && contact_max_[c] > d) ? contact_max_[c] : d;
        const T fn = hysteretic_force(sc.law, cp[0], cp[3], d, dmax) + cp[1] * rate;
        return fn > 0.0 ? fn : T(0.0);
    }

    // While the seat pan's absorber strokes (after settling, below its limit), the pan carries its
    // stroke load and no more: the factor on the pan contacts' forces (1 otherwise).
    T pan_share(const Kinematics<T>& k) const {
        if (settling_ || m_.pan_contacts.empty()) return T(1.0);
        const T load = p_[m_.stroke_param], limit = p_[m_.stroke_param + 1];
        if (!(load > 0.0) || !(stroke_ < limit)) return T(1.0);
        T total(0.0);
        for (std::size_t c : m_.pan_contacts) {
            Vec2<T> p, n, v;
            total += contact_normal_force(k, c, p, n, v);
        }
        return total > load ? T(quotient(load, total)) : T(1.0);
    }

    // The stroke after an accepted step: where the pan contacts' spring forces (at their loading
    // laws, the rate terms left out) come down to the stroke load, never less than before and at
    // most the limit. Bisection on the values, then one Newton step in T, so that with ceres::Jet
    // the stroke carries its derivatives.
    void update_stroke(const Kinematics<T>& k) {
        if (m_.pan_contacts.empty()) return;
        using lumbar_detail::value_of;
        const T load = p_[m_.stroke_param], limit = p_[m_.stroke_param + 1];
        if (!(load > 0.0) || !(stroke_ < limit)) return;
        std::vector<T> depth;
        for (std::size_t c : m_.pan_contacts) {
            Vec2<T> p;
            T d, s;
            ellipse_line(m_, k, m_.contacts[c], p, d, s);
            depth.push_back(d);
        }
        const auto spring = [&](const T& stroke) {
            T f(0.0);
            for (std::size_t i = 0; i < depth.size(); ++i) {
                const SurfaceContact& sc = m_.contacts[m_.pan_contacts[i]];
                const T x = depth[i] - stroke;
                if (x > 0.0) f += p_[sc.param] * sc.law(x);
            }
            return f;
        };
        if (!(spring(stroke_) > load)) return;
        if (spring(limit) > load) {
            stroke_ = limit;  // bottomed on its stop
            return;
        }
        double lo = value_of(stroke_), hi = value_of(limit);
        for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
            const double mid = 0.5 * (lo + hi);
            (value_of(spring(T(mid))) > value_of(load) ? lo : hi) = mid;
        }
        const double h = 1e-7;
        const T at(hi), slope = (spring(T(hi - h)) - spring(at)) / h;  // -d spring / d stroke
        stroke_ = slope > 0.0 ? T(at + quotient(T(spring(at) - load), slope)) : at;
        if (stroke_ > limit) stroke_ = limit;
    }

    void add_contacts(const Kinematics<T>& k, std::array<T, dof_count>& Q,
                      std::array<Vec2<T>, segment_count>& external, Loads<T>* loads) const {
        using std::tanh;
        constexpr double slip_rate = 0.05;  // m/s over which friction reaches its full value
        if (loads) loads->contact_force.assign(m_.contacts.size(), T(0.0));
        if (loads) loads->pan_stroke = stroke_;
        const T pan = pan_share(k);
        for (std::size_t c = 0; c < m_.contacts.size(); ++c) {
            const SurfaceContact& sc = m_.contacts[c];
            Vec2<T> p, n, v;
            T fn = contact_normal_force(k, c, p, n, v);
            if (!(fn > 0.0)) continue;
            if (pan < 1.0 && sc.pan) fn *= pan;
            const T* cp = p_ + sc.param;
            const Vec2<T> tg(-n.y(), n.x());
            const Vec2<T> f = fn * n - cp[2] * fn * tanh(quotient(T(tg.dot(v)), slip_rate)) * tg;
            add_point_force(k, sc.segment, p, f, Q.data());
            external[static_cast<std::size_t>(sc.segment)] += f;
            if (loads) loads->contact_force[c] = fn;
        }
        if (loads) loads->head_leg_force.assign(m_.head_legs.size(), T(0.0));
        for (std::size_t c = 0; c < m_.head_legs.size(); ++c) {
            const HeadLegContact& hl = m_.head_legs[c];
            Vec2<T> head, axis;
            T d;
            head_leg(m_, k, hl, head, axis, d);
            if (!(d > 0.0)) continue;
            const T* cp = p_ + hl.param;
            const Vec2<T> n = unit(Vec2<T>(head - axis));
            const T rate = -n.dot(k.point_velocity(Head, head) - k.point_velocity(hl.leg, axis));
            const T dmax = (!settling_ && head_leg_max_[c] > d) ? head_leg_max_[c] : d;
            const T fn = hysteretic_force(hl.law, cp[0], cp[2], d, dmax) + cp[1] * rate;
            if (!(fn > 0.0)) continue;
            add_point_force(k, Head, head, Vec2<T>(fn * n), Q.data());
            add_point_force(k, hl.leg, axis, Vec2<T>(-fn * n), Q.data());
            external[Head] += fn * n;
            external[static_cast<std::size_t>(hl.leg)] -= fn * n;
            if (loads) loads->head_leg_force[c] = fn;
        }
    }

    T belt_strain(const Kinematics<T>& k, std::size_t b) const {
        const BeltElement& e = m_.belts[b];
        const T length = (k.point(e.segment, e.point) - Vec2<T>(T(e.anchor[0]), T(e.anchor[1]))).norm();
        return quotient(T(length - rest_length_[b]), rest_length_[b]);
    }

    void add_belts(const Kinematics<T>& k, std::array<T, dof_count>& Q,
                   std::array<Vec2<T>, segment_count>& external, Loads<T>* loads) const {
        if (loads) loads->belt_force.assign(m_.belts.size(), T(0.0));
        if (!belts_fastened_) return;
        for (std::size_t b = 0; b < m_.belts.size(); ++b) {
            const BeltElement& e = m_.belts[b];
            const Vec2<T> p = k.point(e.segment, e.point);
            const Vec2<T> span = p - Vec2<T>(T(e.anchor[0]), T(e.anchor[1]));
            const T length = span.norm();
            const T strain = quotient(T(length - rest_length_[b]), rest_length_[b]);
            if (!(strain > 0.0)) continue;
            const T* bp = p_ + e.param;
            const Vec2<T> dir = span * quotient(T(1.0), length);
            const T rate = dir.dot(k.point_velocity(e.segment, p));
            const T smax = belt_max_[b] > strain ? belt_max_[b] : strain;
            T tension = hysteretic_force(e.webbing, bp[0], bp[4], strain, smax) + bp[3] * rate;
            if (!(tension > 0.0)) continue;
            tension *= e.strands;
            const Vec2<T> f = -tension * dir;
            add_point_force(k, e.segment, p, f, Q.data());
            external[static_cast<std::size_t>(e.segment)] += f;
            if (loads) loads->belt_force[b] = tension;
        }
    }

    // How far each joint has gone past its flexion or extension stop (rad, values).
    void track_overtravel(const T* q) {
        using lumbar_detail::value_of;
        for (std::size_t j = 0; j < 9; ++j) {
            if (column_ && j == 0) continue;  // the column carries the bending at the pelvis
            const int dof = segment_rotation_dof[j + 1];
            const double x = joint_flexion_sign[j] * (value_of(q[dof]) - m_.q0[static_cast<std::size_t>(dof)]);
            const auto& ix = m_.joint_param[j];
            const double over = std::max({0.0, x - value_of(p_[ix[6]]), -x - value_of(p_[ix[7]])});
            overtravel_max_[j] = std::max(overtravel_max_[j], over);
        }
    }

    const ModelDefinition& m_;
    const T* p_;
    std::vector<T> contact_max_, head_leg_max_, belt_max_, rest_length_;
    std::array<double, 9> overtravel_max_{};
    bool settling_ = false;
    T stroke_{0.0};  ///< the seat pan absorber's stroke, committed with the last accepted step, m
    bool belts_fastened_ = false;
    std::array<bool, dof_count> locked_{};
    std::optional<LumbarColumn<T>> column_;           ///< flexible spine: properties in T
    std::optional<LumbarColumn<double>> column_value_;  ///< its values (T != double), for commit()
    LumbarColumnState column_state_;                  ///< committed with the last accepted step
};

}  // namespace crushpad::occupant
