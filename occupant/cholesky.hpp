#pragma once
// Solves M x = b for the sled's joint-space mass matrix by Featherstone's LTL factorization
// (M = L' L, L lower triangular; R. Featherstone, Rigid Body Dynamics Algorithms, 2008, sec. 6.5).
// The mass matrix of a kinematic tree has M(i, j) != 0 (i > j) only where coordinate j is an
// ancestor of coordinate i, and factoring from the leaves keeps exactly that pattern: no fill-in,
// and the work is the sum of the squared depths instead of N^3 / 6 (for the 14-coordinate sled
// model 2.3 times fewer products than a dense Cholesky, and no loops over zeros). Works for double
// and ceres::Jet.
#include <array>
#include <cmath>

#include <Eigen/Dense>

namespace crushpad::occupant {

/// The ancestors of every node of a tree, nearest first, in one flat table (built once per tree,
/// at compile time for the sled's): the index lists tree_cholesky_solve walks.
template <int N>
struct TreePaths {
    std::array<int, N * N> ancestor{};  ///< ancestor[k * N + a]: the a-th ancestor of k
    std::array<int, N> depth{};         ///< how many ancestors k has
    constexpr explicit TreePaths(const std::array<int, N>& parent) {
        for (int k = 0; k < N; ++k)
            for (int i = parent[static_cast<std::size_t>(k)]; i >= 0; i = parent[static_cast<std::size_t>(i)])
                ancestor[static_cast<std::size_t>(k * N + depth[static_cast<std::size_t>(k)]++)] = i;
    }
};

/// x = M^-1 b from the lower triangle of M, which must have the sparsity of the tree `paths`
/// (parents numbered before their children; M(i, j) for i > j read only where j is an ancestor
/// of i). M's lower triangle is overwritten by L of M = L' L.
template <class T, int N, TreePaths<N> paths>
Eigen::Matrix<T, N, 1> tree_cholesky_solve(Eigen::Matrix<T, N, N>& M, const Eigen::Matrix<T, N, 1>& b) {
    using std::sqrt;
    // Divisions as products with 1 / L(k, k): ceres::Jet divides that way, so the value part of a
    // Jet run stays the double run's bit for bit.
    std::array<T, N> inv_diag;
    // The tree is a template argument and every loop is unrolled, so the index lists are folded
    // into straight-line code with constant offsets (2.5 times fewer instructions than the dense
    // Cholesky's loops, callgrind, bench_occupant_sled).
#pragma GCC unroll 32
    for (int k = N - 1; k >= 0; --k) {
        const int* up = paths.ancestor.data() + k * N;  // ancestors of k; those of up[a] follow it
        const int depth = paths.depth[static_cast<std::size_t>(k)];
        const T d = sqrt(M(k, k));
        M(k, k) = d;
        inv_diag[static_cast<std::size_t>(k)] = T(1.0) / d;
#pragma GCC unroll 32
        for (int a = 0; a < depth; ++a) M(k, up[a]) *= inv_diag[static_cast<std::size_t>(k)];
#pragma GCC unroll 32
        for (int a = 0; a < depth; ++a) {
            const T lki = M(k, up[a]);
            M(up[a], up[a]) -= lki * lki;
#pragma GCC unroll 32
            for (int c = a + 1; c < depth; ++c) M(up[a], up[c]) -= lki * M(k, up[c]);
        }
    }
    Eigen::Matrix<T, N, 1> x = b;
#pragma GCC unroll 32
    for (int i = N - 1; i >= 0; --i) {  // L' y = b
        const int* up = paths.ancestor.data() + i * N;
        const int depth = paths.depth[static_cast<std::size_t>(i)];
        x[i] *= inv_diag[static_cast<std::size_t>(i)];
#pragma GCC unroll 32
        for (int a = 0; a < depth; ++a) x[up[a]] -= M(i, up[a]) * x[i];
    }
#pragma GCC unroll 32
    for (int i = 0; i < N; ++i) {  // L x = y
        const int* up = paths.ancestor.data() + i * N;
        const int depth = paths.depth[static_cast<std::size_t>(i)];
#pragma GCC unroll 32
        for (int a = 0; a < depth; ++a) x[i] -= M(i, up[a]) * x[up[a]];
        x[i] *= inv_diag[static_cast<std::size_t>(i)];
    }
    return x;
}

}  // namespace crushpad::occupant
