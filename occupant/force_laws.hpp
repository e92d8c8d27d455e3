#pragma once
// The sled model's force laws for any scalar type: joint torque with its stops, the hysteretic
// contact law, and the two contact geometries (a segment's ellipse against a surface, the head
// against a leg). dynamics.hpp applies them.
#include <array>
#include <cmath>
#include <cstddef>

#include "occupant/definition.hpp"
#include "occupant/kinematics.hpp"
#include "occupant/table.hpp"

namespace crushpad::occupant {

/// Torque of a rotational joint. x is the flexion (sign times the coordinate's change from the
/// seated posture): piecewise-linear plus cubic stiffness, direction-dependent viscous damping,
/// smoothed Coulomb friction and range-of-motion stops.
template <class T>
T joint_torque(const T* p, const std::array<std::size_t, 10>& ix, const T& x, const T& xd) {
    using std::tanh;
    // Joint rate over which friction reaches its full value, rad/s: small enough to hold a pose,
    // large enough that the smoothed friction is not the stiffest term of the ODE.
    constexpr double friction_rate = 0.5;
    const bool flexed = x > 0.0;
    T tau = -(flexed ? p[ix[0]] : p[ix[1]]) * x - p[ix[2]] * x * x * x -
            (flexed ? p[ix[3]] : p[ix[4]]) * xd - p[ix[5]] * tanh(quotient(xd, friction_rate));
    if (x > p[ix[6]]) tau -= p[ix[8]] * (x - p[ix[6]]) + p[ix[9]] * xd;
    if (x < -p[ix[7]]) tau -= p[ix[8]] * (x + p[ix[7]]) + p[ix[9]] * xd;
    return tau;
}

/// Loading law while at the largest deformation so far, and linear unloading to a permanent set
/// of unload_set times that deformation below it, capped by the loading law (energy lost = the
/// hysteresis loop, never negative).
template <class T>
T hysteretic_force(const Table& law, const T& scale, const T& unload_set, const T& d,
                   const T& d_max) {
    if (!(d > 0.0)) return T(0.0);
    if (!(d < d_max)) return scale * law(d);
    const T d_set = unload_set * d_max;
    if (!(d > d_set)) return T(0.0);
    // Never above the loading curve: for a stiffening law the straight unloading line would
    // return more energy than loading stored.
    const T line = quotient(T(scale * law(d_max) * (d - d_set)), T(d_max - d_set));
    const T loading = scale * law(d);
    return line < loading ? line : loading;
}

/// Deepest point of a segment's ellipse below a surface, and its penetration. Beyond the ends of
/// the surface the end point is the contact (a rounded edge): its penetration is measured along
/// the ellipse's outward normal, (1 - r) times the local radius, r the end point's ellipse radius.
/// `along` is clamped into [0, length] so callers need no gate; penetration <= 0 means no contact.
template <class T>
void ellipse_line(const ModelDefinition& m, const Kinematics<T>& k, const SurfaceContact& c,
                  Vec2<T>& deepest, T& penetration, T& along, Vec2<T>* normal = nullptr) {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const auto i = static_cast<std::size_t>(c.segment);
    const Ellipse& e = m.ellipse[i];
    const Vec2<T> center = k.point(c.segment, e.center);
    // Ellipse axes: the segment's rotation then the ellipse's own (constant) angle.
    const double ce = std::cos(e.angle), se = std::sin(e.angle);
    const T cp = k.cos[i] * ce - k.sin[i] * se, sp = k.sin[i] * ce + k.cos[i] * se;
    const Vec2<double> n(c.normal[0], c.normal[1]);
    const double a = e.semi_axes[0], b = e.semi_axes[1];
    const T nl_x = cp * n.x() + sp * n.y(), nl_z = -sp * n.x() + cp * n.y();
    const T an_x = a * a * nl_x;
    const T an_z = b * b * nl_z;
    const Vec2<T> an(cp * an_x - sp * an_z, sp * an_x + cp * an_z);
    const T h = sqrt(n.x() * an.x() + n.y() * an.y());
    deepest = center - an * quotient(T(1.0), h);
    const Vec2<T> p0(T(c.p0[0]), T(c.p0[1]));
    const Vec2<T> rel = deepest - p0;
    along = c.tangent[0] * rel.x() + c.tangent[1] * rel.y();
    if (normal) *normal = Vec2<T>(T(n.x()), T(n.y()));
    if (!(along < 0.0) && !(along > c.length)) {
        penetration = -(n.x() * rel.x() + n.y() * rel.y());
        return;
    }
    // Rounded edge: the end point nearest to the deepest point.
    along = along < 0.0 ? T(0.0) : T(c.length);
    const Vec2<T> edge = p0 + along * Vec2<T>(T(c.tangent[0]), T(c.tangent[1]));
    const Vec2<T> d = edge - center;
    const T u = quotient(T(cp * d.x() + sp * d.y()), a), v = quotient(T(-sp * d.x() + cp * d.y()), b);
    const T r2 = u * u + v * v;
    if (!(r2 < 1.0) || !(r2 > 1e-12)) {
        penetration = T(-1.0);
        return;
    }
    const T r = sqrt(r2);
    // Outward ellipse normal at the edge's direction (gradient of (u, v) in world axes).
    const T gx = quotient(u, a), gz = quotient(v, b);
    const Vec2<T> g = unit(Vec2<T>(cp * gx - sp * gz, sp * gx + cp * gz));
    const T radius = quotient(T(sqrt(d.squaredNorm())), r);  // centre to the ellipse along the edge direction
    penetration = (T(1.0) - r) * radius;
    deepest = edge;
    if (normal) *normal = -g;  // pushes the segment away from the edge
}

/// Head centre, closest point of a leg's axis, and the penetration of head sphere and capsule.
template <class T>
void head_leg(const ModelDefinition& m, const Kinematics<T>& k, const HeadLegContact& c,
              Vec2<T>& head, Vec2<T>& on_axis, T& penetration) {
    using std::sqrt;
    head = k.point(Head, m.ellipse[Head].center);
    const Vec2<T>& a = k.origin[static_cast<std::size_t>(c.leg)];
    const Vec2<T>& b = k.origin[static_cast<std::size_t>(c.leg + 1)];
    const Vec2<T> ab = b - a;
    T s = quotient(T((head - a).dot(ab)), T(ab.dot(ab)));
    if (s < 0.0) s = T(0.0);
    if (s > 1.0) s = T(1.0);
    on_axis = a + s * ab;
    penetration = c.radius_sum - sqrt((head - on_axis).squaredNorm());
}

}  // namespace crushpad::occupant
