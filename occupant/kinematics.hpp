#pragma once
// The sled model's kinematics for any scalar type (double, ceres::Jet): the segment frames'
// positions, velocities and accelerations from the coordinates, and the generalized force of a
// point force. dynamics.hpp assembles the equations of motion from them.
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "occupant/definition.hpp"
#include "occupant/jet_arithmetic.hpp"

namespace crushpad::occupant {

template <class T> using Vec2 = Eigen::Matrix<T, 2, 1>;
template <class T> using State = std::array<T, 2 * dof_count>;

/// Positions, velocities and accelerations of every segment frame's origin, angles and rates.
template <class T>
struct Kinematics {
    std::array<T, segment_count> angle, omega, alpha, cos, sin;
    std::array<Vec2<T>, segment_count> origin, velocity, acceleration;
    Vec2<T> lumbar_axis, lumbar_shear;  ///< world directions of the lumbar bushing axes

    /// World offset of a segment-frame vector.
    Vec2<T> rotate(int segment, const std::array<double, 2>& r) const {
        const auto i = static_cast<std::size_t>(segment);
        return Vec2<T>(cos[i] * r[0] - sin[i] * r[1], sin[i] * r[0] + cos[i] * r[1]);
    }
    Vec2<T> point(int segment, const std::array<double, 2>& r) const {
        return origin[static_cast<std::size_t>(segment)] + rotate(segment, r);
    }
    /// Velocity of the material point of `segment` at world position p.
    Vec2<T> point_velocity(int segment, const Vec2<T>& p) const {
        const auto i = static_cast<std::size_t>(segment);
        const Vec2<T> rho = p - origin[i];
        return velocity[i] + omega[i] * Vec2<T>(-rho.y(), rho.x());
    }
    Vec2<T> point_acceleration(int segment, const std::array<double, 2>& r) const {
        const auto i = static_cast<std::size_t>(segment);
        const Vec2<T> rho = rotate(segment, r);
        return acceleration[i] + alpha[i] * Vec2<T>(-rho.y(), rho.x()) - omega[i] * omega[i] * rho;
    }
};

/// Segment i and its ancestors carry the lumbar translations when i is in the lumbar subtree.
inline constexpr std::array<bool, segment_count> in_lumbar_subtree = {
    false, true, true, true, true, true, true, false, false, false};

template <class T>
Vec2<T> perp(const Vec2<T>& v) { return Vec2<T>(-v.y(), v.x()); }

template <class T>
T cross(const Vec2<T>& a, const Vec2<T>& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Forward kinematics; qdd = nullptr gives the velocity-product (bias) accelerations.
template <class T>
void compute_kinematics(const ModelDefinition& m, const T* q, const T* qd, const T* qdd,
                        Kinematics<T>& k) {
    const T zero(0.0);
    auto acc = [&](int dof) { return qdd ? qdd[dof] : zero; };
    for (int i = 0; i < segment_count; ++i) {
        const auto u = static_cast<std::size_t>(i);
        const int dof = segment_rotation_dof[u];
        if (i == Pelvis) {
            k.angle[u] = q[PelvisAngle];
            k.omega[u] = qd[PelvisAngle];
            k.alpha[u] = acc(PelvisAngle);
            k.origin[u] = Vec2<T>(q[PelvisX], q[PelvisZ]);
            k.velocity[u] = Vec2<T>(qd[PelvisX], qd[PelvisZ]);
            k.acceleration[u] = Vec2<T>(acc(PelvisX), acc(PelvisZ));
        } else {
            const auto p = static_cast<std::size_t>(segment_parent[u]);
            k.angle[u] = k.angle[p] + q[dof];
            k.omega[u] = k.omega[p] + qd[dof];
            k.alpha[u] = k.alpha[p] + acc(dof);
            const Vec2<T> r = k.rotate(static_cast<int>(p), m.joint[u]);
            const T w2 = k.omega[p] * k.omega[p];
            k.origin[u] = k.origin[p] + r;
            k.velocity[u] = k.velocity[p] + k.omega[p] * perp(r);
            k.acceleration[u] = k.acceleration[p] + k.alpha[p] * perp(r) - w2 * r;
            if (i == LumbarSpine) {
                k.lumbar_axis = k.rotate(Pelvis, m.lumbar_axis);
                k.lumbar_shear = k.rotate(Pelvis, m.lumbar_shear);
                const Vec2<T> d = k.lumbar_axis * q[LumbarAxial] + k.lumbar_shear * q[LumbarShear];
                const Vec2<T> dv = k.lumbar_axis * qd[LumbarAxial] + k.lumbar_shear * qd[LumbarShear];
                const Vec2<T> da = k.lumbar_axis * acc(LumbarAxial) + k.lumbar_shear * acc(LumbarShear);
                k.origin[u] += d;
                k.velocity[u] += dv + k.omega[p] * perp(d);
                k.acceleration[u] +=
                    da + T(2.0) * k.omega[p] * perp(dv) + k.alpha[p] * perp(d) - w2 * d;
            }
        }
        using std::cos;
        using std::sin;
        k.cos[u] = cos(k.angle[u]);
        k.sin[u] = sin(k.angle[u]);
    }
}

/// Adds the generalized force of a world force F at world point p of a segment.
template <class T>
void add_point_force(const Kinematics<T>& k, int segment, const Vec2<T>& p, const Vec2<T>& f,
                     T* Q) {
    Q[PelvisX] += f.x();
    Q[PelvisZ] += f.y();
    for (int s = segment; s >= 0; s = segment_parent[static_cast<std::size_t>(s)])
        Q[segment_rotation_dof[static_cast<std::size_t>(s)]] +=
            cross(Vec2<T>(p - k.origin[static_cast<std::size_t>(s)]), f);
    if (in_lumbar_subtree[static_cast<std::size_t>(segment)]) {
        Q[LumbarAxial] += k.lumbar_axis.dot(f);
        Q[LumbarShear] += k.lumbar_shear.dot(f);
    }
}

}  // namespace crushpad::occupant
