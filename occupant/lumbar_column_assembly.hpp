#pragma once
// LumbarColumn members: derived constants (constructor), the co-rotational element assembly
// (forces, consistent tangent, cable), the block-tridiagonal factorization and solve with the taut
// cable's Sherman-Morrison correction, and the Kelvin-Voigt element forces.
// Part of occupant/lumbar_column.hpp, which includes it after declaring LumbarColumn; include that
// header, not this one.
#include "occupant/lumbar_column.hpp"

namespace crushpad::occupant {

namespace lumbar_detail {
// Adds an element's end forces to the (x, z, rotation) slots f[0..5] of its two nodes: -(fx, fz)
// and m1 at its first node, +(fx, fz) and m2 at its second.
template <class S>
void add_end_forces(S* f, const S& fx, const S& fz, const S& m1, const S& m2) {
    f[0] -= fx;
    f[1] -= fz;
    f[2] += m1;
    f[3] += fx;
    f[4] += fz;
    f[5] += m2;
}
}  // namespace lumbar_detail

template <class T>
LumbarColumn<T>::LumbarColumn(const LumbarColumnGeometry& geometry,
                              const LumbarColumnProperties<T>& p, const LumbarColumnOptions& options)
    : geometry_(geometry), options_(options) {
    using lumbar_detail::value_of;
    geometry_.validate();
    reference_ = reference_shape(geometry_);
    auto check = [](bool ok, const char* what) {
        if (!ok) throw Error(std::string("lumbar column: ") + what);
    };
    const double ea = value_of(p.axial_rigidity), ei = value_of(p.bending_rigidity);
    const double kga = value_of(p.shear_rigidity), m = value_of(p.mooney_ratio);
    const double kc = value_of(p.cable_stiffness), t0 = value_of(p.cable_pretension);
    check(ea > 0.0 && std::isfinite(ea), "axial_rigidity (EA) must be > 0 N");
    check(ei > 0.0 && std::isfinite(ei), "bending_rigidity (EI) must be > 0 N m^2");
    check(kga > 0.0 && std::isfinite(kga), "shear_rigidity (kGA) must be > 0 N");
    check(m >= 0.0 && m < 1.0, "mooney_ratio must be in [0, 1)");
    check(value_of(p.viscous_time) >= 0.0 && value_of(p.viscous_time) < 1.0,
          "viscous_time must be in [0, 1) s");
    check(kc >= 0.0 && std::isfinite(kc), "cable_stiffness must be >= 0 N/m");
    check(t0 >= 0.0 && t0 < 0.25 * ea, "cable_pretension must be in [0, EA/4) N");
    check(t0 == 0.0 || kc > 0.0, "a cable_pretension needs a cable_stiffness > 0");

    gyration_sq_ = ei / ea;
    lumbar_detail::Derived<T>& d = derived_;
    d.ea3 = p.axial_rigidity * (1.0 / 3.0);
    d.hard = p.mooney_ratio;
    d.soft = T(1.0) - p.mooney_ratio;
    // Pre-compression: the stretch at which the rubber carries -T0 (Newton, monotone law).
    T lambda(1.0);
    if (t0 > 0.0) {
        for (int it = 0; it < 60; ++it) {
            T f, df, e;
            lumbar_detail::rubber(d, lambda, f, df, e);
            const T step = lumbar_detail::quotient(T(f + p.cable_pretension), df);
            lambda = lambda - step;
            if (!(std::abs(value_of(step)) > 1e-15)) break;
        }
    }
    pre_stretch_ = lambda;
    const double chord = reference_.chord[0];  // uniform discretization of an arc
    d.rest_length = chord / lambda;
    const T phi = lumbar_detail::quotient(T(12.0 * p.bending_rigidity), T(p.shear_rigidity * (chord * chord)));
    const T scale = lumbar_detail::quotient(p.bending_rigidity, T(chord * (T(1.0) + phi)));
    d.kb11 = scale * (4.0 + phi);
    d.kb12 = scale * (2.0 - phi);
    d.cable = kc > 0.0;
    d.cable_k = p.cable_stiffness;
    d.cable_rest = d.cable ? T(reference_.polygon_length) - lumbar_detail::quotient(p.cable_pretension, p.cable_stiffness)
                           : T(reference_.polygon_length);
    d.time = p.viscous_time;
    d.viscous_axial = lumbar_detail::quotient(T(p.viscous_time * p.axial_rigidity), d.rest_length);

    lumbar_detail::Derived<double>& v = derived_value_;
    v.ea3 = value_of(d.ea3);
    v.soft = value_of(d.soft);
    v.hard = value_of(d.hard);
    v.rest_length = value_of(d.rest_length);
    v.kb11 = value_of(d.kb11);
    v.kb12 = value_of(d.kb12);
    v.cable = d.cable;
    v.cable_k = value_of(d.cable_k);
    v.cable_rest = value_of(d.cable_rest);
    v.time = value_of(d.time);
    v.viscous_axial = value_of(d.viscous_axial);
}

template <class T>
template <class S>
void LumbarColumn<T>::assemble(const lumbar_detail::Derived<S>& d, lumbar_detail::Work<S>& w,
                               bool tangent) const {
    using std::atan2;
    using std::sqrt;
    using lumbar_detail::Block;
    constexpr double two_pi = 6.283185307179586476925287;
    const int ne = geometry_.elements;
    const auto nd = static_cast<std::size_t>(3 * (ne + 1));
    for (std::size_t i = 0; i < nd; ++i) {
        w.force[i] = S(0.0);
        w.grad[i] = S(0.0);
    }
    // Pass 1: element chords, the cable's length and tension.
    S cable_length(0.0);
    for (int e = 0; e < ne; ++e) {
        const auto u = static_cast<std::size_t>(e);
        const S* a = w.dofs + 3 * e;
        const S* b = a + 3;
        const auto& x0 = reference_.nodes[u];
        const auto& x1 = reference_.nodes[u + 1];
        const S dx = (x1[0] - x0[0]) + (b[0] - a[0]);
        const S dz = (x1[1] - x0[1]) + (b[1] - a[1]);
        const S length = sqrt(dx * dx + dz * dz);
        lumbar_detail::ElementKinematics<S>& k = w.kin[u];
        k.length = length;
        const S inv_length = S(1.0) / length;
        k.c = dx * inv_length;
        k.s = dz * inv_length;
        // Chord rotation from the reference chord, on the branch nearest the nodes' mean rotation.
        const auto& d0 = reference_.direction[u];
        S alpha = atan2(d0[0] * k.s - d0[1] * k.c, d0[0] * k.c + d0[1] * k.s);
        const double turns = std::nearbyint(lumbar_detail::value_of(alpha - 0.5 * (a[2] + b[2])) / two_pi);
        if (std::isfinite(turns) && turns != 0.0) alpha = alpha - turns * two_pi;
        k.theta1 = a[2] - alpha;
        k.theta2 = b[2] - alpha;
        cable_length += length;
    }
    w.taut = d.cable && cable_length > d.cable_rest;
    w.tension = w.taut ? d.cable_k * (cable_length - d.cable_rest) : S(0.0);
    w.energy = w.taut ? 0.5 * w.tension * (cable_length - d.cable_rest) : S(0.0);
    // Pass 2: element forces and tangents. With rho = (c, s), zeta = (s, -c) and the local
    // forces (N, M1, M2): f = N r - V z + M1 e3 + M2 e6, r = (-rho, 0, rho, 0), z = (zeta, 0,
    // -zeta, 0), V = (M1 + M2) / l. The consistent tangent B' K_l B + N z z' / l + V (r z' + z r')
    // / l has translational blocks +-A, A = ka rho rho' + (2 (kb11 + kb12) / l^2 + N / l) zeta
    // zeta' - (V / l)(rho zeta' + zeta rho'), rotation-translation blocks -+ (kb11 + kb12) zeta / l
    // and the rotation block [[kb11, kb12], [kb12, kb11]].
    const S kbsum = d.kb11 + d.kb12;
    for (int e = 0; e < ne; ++e) {
        const auto u = static_cast<std::size_t>(e);
        const lumbar_detail::ElementKinematics<S>& k = w.kin[u];
        S n, dn, energy_per_length;
        lumbar_detail::rubber(d, lumbar_detail::quotient(k.length, d.rest_length), n, dn, energy_per_length);
        const S m1 = d.kb11 * k.theta1 + d.kb12 * k.theta2;
        const S m2 = d.kb12 * k.theta1 + d.kb11 * k.theta2;
        w.energy += d.rest_length * energy_per_length + 0.5 * (m1 * k.theta1 + m2 * k.theta2);
        const S axial = n + w.tension;
        const S inv_l = S(1.0) / k.length;
        const S shear = (m1 + m2) * inv_l;
        const S zx = k.s, zz = -k.c;
        const S fx = axial * k.c + shear * zx, fz = axial * k.s + shear * zz;
        lumbar_detail::add_end_forces(w.force + 3 * e, fx, fz, m1, m2);
        S* g = w.grad + 3 * e;
        g[0] -= k.c;
        g[1] -= k.s;
        g[3] += k.c;
        g[4] += k.s;
        if (!tangent) continue;
        const S ka = lumbar_detail::quotient(dn, d.rest_length);
        const S kzz = 2.0 * kbsum * inv_l * inv_l + axial * inv_l;
        const S krz = shear * inv_l;
        const S a00 = ka * k.c * k.c + kzz * zx * zx - 2.0 * krz * k.c * zx;
        const S a01 = ka * k.c * k.s + kzz * zx * zz - krz * (k.c * zz + zx * k.s);
        const S a11 = ka * k.s * k.s + kzz * zz * zz - 2.0 * krz * k.s * zz;
        const S w0 = kbsum * inv_l * zx, w1 = kbsum * inv_l * zz;
        if (e >= 1) {
            Block<S>& b = w.diag[u - 1];
            b[0] += a00; b[1] += a01; b[2] -= w0;
            b[3] += a01; b[4] += a11; b[5] -= w1;
            b[6] -= w0;  b[7] -= w1;  b[8] += d.kb11;
            Block<S>& c = w.couple[u - 1];
            c[0] = -a00; c[1] = -a01; c[2] = -w0;
            c[3] = -a01; c[4] = -a11; c[5] = -w1;
            c[6] = w0;   c[7] = w1;   c[8] = d.kb12;
        }
        Block<S>& b = e + 1 <= ne - 1 ? w.diag[u] : w.top;
        b[0] = a00; b[1] = a01; b[2] = w0;
        b[3] = a01; b[4] = a11; b[5] = w1;
        b[6] = w0;  b[7] = w1;  b[8] = d.kb11;
    }
}

template <class T>
template <class S>
void LumbarColumn<T>::factor(const lumbar_detail::Derived<S>& d, lumbar_detail::Work<S>& w) const {
    using namespace lumbar_detail;
    const int n = w.internal;
    if (n == 0) return;
    w.pivot_inv[0] = inverse(w.diag[0]);
    for (int j = 1; j < n; ++j) {
        const auto u = static_cast<std::size_t>(j);
        // L_j = E_{j-1}' P_{j-1}^-1; P_j = D_j - L_j E_{j-1}
        w.lower[u] = multiply_transposed(w.couple[u - 1], w.pivot_inv[u - 1]);
        const Block<S> le = multiply(w.lower[u], w.couple[u - 1]);
        Block<S> p = w.diag[u];
        for (int i = 0; i < 9; ++i) p[i] = p[i] - le[i];
        w.pivot_inv[u] = inverse(p);
    }
    if (w.taut) {
        // Sherman-Morrison for K = K_B + k g g': K_B^-1 g and 1 + k g' K_B^-1 g.
        const S* g = w.grad + 3;  // internal nodes start at node 1
        for (int i = 0; i < 3 * n; ++i) w.cable_solve[i] = g[i];
        w.taut = false;  // solve with K_B only
        solve(d, w, w.cable_solve);
        w.taut = true;
        S dot(0.0);
        for (int i = 0; i < 3 * n; ++i) dot += g[i] * w.cable_solve[i];
        w.cable_denominator = S(1.0) + d.cable_k * dot;
    }
}

template <class T>
template <class S>
void LumbarColumn<T>::solve(const lumbar_detail::Derived<S>& d, const lumbar_detail::Work<S>& w,
                            S* x) const {
    using namespace lumbar_detail;
    const int n = w.internal;
    if (n == 0) return;
    // Forward: y_j = r_j - L_j y_{j-1}; backward: x_j = P_j^-1 (y_j - E_j x_{j+1}).
    S tmp[3];
    for (int j = 1; j < n; ++j) {
        apply(w.lower[j], x + 3 * (j - 1), tmp);
        for (int i = 0; i < 3; ++i) x[3 * j + i] = x[3 * j + i] - tmp[i];
    }
    for (int j = n - 1; j >= 0; --j) {
        S y[3] = {x[3 * j], x[3 * j + 1], x[3 * j + 2]};
        if (j < n - 1) {
            apply(w.couple[j], x + 3 * (j + 1), tmp);
            for (int i = 0; i < 3; ++i) y[i] = y[i] - tmp[i];
        }
        apply(w.pivot_inv[j], y, x + 3 * j);
    }
    if (w.taut) {
        const S* g = w.grad + 3;
        S dot(0.0);
        for (int i = 0; i < 3 * n; ++i) dot += g[i] * x[i];
        const S factor = lumbar_detail::quotient(S(d.cable_k * dot), w.cable_denominator);
        for (int i = 0; i < 3 * n; ++i) x[i] = x[i] - factor * w.cable_solve[i];
    }
}

template <class T>
template <class S>
void LumbarColumn<T>::viscous_forces(const lumbar_detail::Derived<S>& d, lumbar_detail::Work<S>& w) const {
    // Kelvin-Voigt: N_v = time EA l' / L_r, M_v = time K_b theta' from the node rates.
    const int ne = geometry_.elements;
    for (int i = 0; i < 3 * (ne + 1); ++i) w.viscous[i] = S(0.0);
    for (int e = 0; e < ne; ++e) {
        const auto& k = w.kin[static_cast<std::size_t>(e)];
        const S* p = w.rates + 3 * e;
        const S inv_l = S(1.0) / k.length;
        const S dvx = p[3] - p[0], dvz = p[4] - p[1];
        const S ldot = k.c * dvx + k.s * dvz;
        const S bdot = (k.c * dvz - k.s * dvx) * inv_l;  // chord rotation rate
        const S th1 = p[2] - bdot, th2 = p[5] - bdot;
        const S nv = d.viscous_axial * ldot;
        const S m1 = d.time * (d.kb11 * th1 + d.kb12 * th2);
        const S m2 = d.time * (d.kb12 * th1 + d.kb11 * th2);
        const S shear = (m1 + m2) * inv_l;
        const S fx = nv * k.c + shear * k.s, fz = nv * k.s - shear * k.c;
        lumbar_detail::add_end_forces(w.viscous + 3 * e, fx, fz, m1, m2);
    }
}


}  // namespace crushpad::occupant
