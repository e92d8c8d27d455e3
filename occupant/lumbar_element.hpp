#pragma once
// The lumbar column's element kernel (part of occupant/lumbar_column.hpp): scalar helpers that
// keep a Jet's value part bit-identical to the double computation, 3x3 block algebra, the
// constants derived from the properties, the Mooney-Rivlin rubber law, and the scratch of one
// assembly (Work). Templated on the scalar S (double or ceres::Jet); no ceres header here.
#include <array>
#include <cstddef>
#include <vector>

#include "occupant/jet_arithmetic.hpp"

namespace crushpad::occupant {

namespace lumbar_detail {

using occupant::quotient;  // occupant/jet_arithmetic.hpp
using occupant::value_of;

/// 3x3 blocks, row-major.
template <class S> using Block = std::array<S, 9>;

template <class S>
Block<S> inverse(const Block<S>& m) {
    const S c00 = m[4] * m[8] - m[5] * m[7];
    const S c01 = m[5] * m[6] - m[3] * m[8];
    const S c02 = m[3] * m[7] - m[4] * m[6];
    const S det = m[0] * c00 + m[1] * c01 + m[2] * c02;
    const S inv_det = S(1.0) / det;
    Block<S> r;
    r[0] = c00 * inv_det;
    r[1] = (m[2] * m[7] - m[1] * m[8]) * inv_det;
    r[2] = (m[1] * m[5] - m[2] * m[4]) * inv_det;
    r[3] = c01 * inv_det;
    r[4] = (m[0] * m[8] - m[2] * m[6]) * inv_det;
    r[5] = (m[2] * m[3] - m[0] * m[5]) * inv_det;
    r[6] = c02 * inv_det;
    r[7] = (m[1] * m[6] - m[0] * m[7]) * inv_det;
    r[8] = (m[0] * m[4] - m[1] * m[3]) * inv_det;
    return r;
}

/// op(a) b, where op(a)(i, k) = a[Row * i + Col * k]: (Row, Col) = (3, 1) reads a, (1, 3) its
/// transpose. One kernel for both products (the same sums in the same order as written out).
template <int Row, int Col, class S>
Block<S> strided_product(const Block<S>& a, const Block<S>& b) {
    Block<S> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            r[3 * i + j] = a[Row * i] * b[j] + a[Row * i + Col] * b[3 + j] + a[Row * i + 2 * Col] * b[6 + j];
    return r;
}

/// a b
template <class S>
Block<S> multiply(const Block<S>& a, const Block<S>& b) {
    return strided_product<3, 1>(a, b);
}

/// a' b
template <class S>
Block<S> multiply_transposed(const Block<S>& a, const Block<S>& b) {
    return strided_product<1, 3>(a, b);
}

template <class S>
void apply(const Block<S>& a, const S* x, S* y) {
    for (int i = 0; i < 3; ++i) y[i] = a[3 * i] * x[0] + a[3 * i + 1] * x[1] + a[3 * i + 2] * x[2];
}

template <class S>
void apply_transposed(const Block<S>& a, const S* x, S* y) {
    for (int i = 0; i < 3; ++i) y[i] = a[i] * x[0] + a[3 + i] * x[1] + a[6 + i] * x[2];
}

/// Constants derived once from the properties.
template <class S>
struct Derived {
    S ea3;            ///< EA / 3
    S soft, hard;     ///< (1 - m), m of the Mooney-Rivlin law
    S rest_length;    ///< rubber's unstressed element length L_r = L0 / lambda_pre (per element)
    S kb11, kb12;     ///< local bending stiffness (uniform elements)
    S cable_k;        ///< N/m
    S cable_rest;     ///< unstretched cable length, m
    bool cable = false;
    S viscous_axial;  ///< time EA / L_r, N s/m
    S time;           ///< retardation time, s
};

/// Rubber axial force (N), its derivative in stretch and the energy per unit rest length.
template <class S>
void rubber(const Derived<S>& d, const S& lambda, S& force, S& dforce, S& energy_per_length) {
    const S inv = S(1.0) / lambda;
    const S inv2 = inv * inv;
    force = d.ea3 * (lambda - inv2) * (d.soft + d.hard * inv);
    dforce = d.ea3 * (d.soft * (S(1.0) + 2.0 * inv2 * inv) + 3.0 * d.hard * inv2 * inv2);
    energy_per_length = 0.5 * d.ea3 *
        (d.soft * (lambda * lambda + 2.0 * inv - 3.0) + d.hard * (2.0 * lambda + inv2 - 3.0));
}

/// Per-element kinematics kept for the rate pass.
template <class S>
struct ElementKinematics {
    S c, s, length;  ///< chord direction and length (current)
    S theta1, theta2;
};

/// Scratch of one assembly and factorization, and of the outputs (one per scalar type per
/// evaluation; two allocations).
template <class S>
struct Work {
    int elements = 0, internal = 0;
    // Per node (3 (elements + 1)): (u_x, u_z, phi); the internal force (what the outside applies
    // to each node); the gradient of the cable length; node rates; viscous forces.
    S *dofs = nullptr, *force = nullptr, *grad = nullptr, *rates = nullptr, *viscous = nullptr;
    // Per internal dof (3 internal): Newton step, cable solve K_B^-1 g_i, a work column.
    S *step = nullptr, *cable_solve = nullptr, *column = nullptr;
    S* sens = nullptr;  ///< S = -K_ii^-1 K_ie, row-major (3 internal x 3)
    // K_ii blocks (diag[j] = node j+1, couple[j] = K(node j+1, node j+2), the last one the
    // coupling to the top), their factorization, and K_ee without the cable term.
    Block<S> *diag = nullptr, *couple = nullptr, *pivot_inv = nullptr, *lower = nullptr;
    Block<S> top{};
    std::vector<ElementKinematics<S>> kin;
    S tension{}, energy{}, cable_denominator{};
    bool taut = false;

    explicit Work(int n_elements) : elements(n_elements), internal(n_elements - 1) {
        const auto nd = static_cast<std::size_t>(3 * (n_elements + 1));
        const auto ni = static_cast<std::size_t>(3 * internal);
        buffer_.assign(5 * nd + 3 * ni + 3 * ni, S(0.0));
        S* p = buffer_.data();
        for (S** f : {&dofs, &force, &grad, &rates, &viscous}) { *f = p; p += nd; }
        for (S** f : {&step, &cable_solve, &column}) { *f = p; p += ni; }
        sens = p;
        const auto nb = static_cast<std::size_t>(internal);
        blocks_.assign(4 * nb, Block<S>{});
        Block<S>* b = blocks_.data();
        for (Block<S>** f : {&diag, &couple, &pivot_inv, &lower}) { *f = b; b += nb; }
        kin.resize(static_cast<std::size_t>(n_elements));
    }
    Work(const Work&) = delete;
    Work& operator=(const Work&) = delete;

private:
    std::vector<S> buffer_;
    std::vector<Block<S>> blocks_;
};

}  // namespace lumbar_detail

}  // namespace crushpad::occupant
