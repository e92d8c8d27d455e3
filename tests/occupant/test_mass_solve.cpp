// The mass-matrix solve (occupant/cholesky.hpp): Featherstone's LTL factorization over the
// coordinate tree against Eigen's dense LLT on random symmetric positive-definite matrices with
// the tree's sparsity, and the tree (dof_parent) against the segments it stands for.
#include <gtest/gtest.h>

#include <random>

#include "occupant/definition.hpp"

namespace occ = crushpad::occupant;

TEST(OccupantMassSolve, TreeFactorizationMatchesDenseCholesky) {
    constexpr int n = occ::dof_count;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
        // M = sum over "segments" of J' J: each random segment moves a root-to-node path of the
        // tree, exactly how the sled's mass matrix gets its pattern.
        Eigen::Matrix<double, n, n> M = Eigen::Matrix<double, n, n>::Zero();
        for (int node = 0; node < n; ++node)
            for (int copy = 0; copy < 2; ++copy) {
                Eigen::Matrix<double, n, 1> j = Eigen::Matrix<double, n, 1>::Zero();
                for (int d = node; d >= 0; d = occ::dof_parent[static_cast<std::size_t>(d)]) j[d] = u(rng);
                M += j * j.transpose();
            }
        M += 1e-3 * Eigen::Matrix<double, n, n>::Identity();
        for (int r = 0; r < n; ++r)
            for (int c = 0; c < r; ++c)
                if (!occ::detail::dof_on_path(c, r)) {
                    EXPECT_EQ(M(r, c), 0.0) << "pattern (" << r << ", " << c << ")";
                }
        Eigen::Matrix<double, n, 1> b;
        for (int i = 0; i < n; ++i) b[i] = u(rng);
        const Eigen::Matrix<double, n, 1> dense = M.llt().solve(b);
        Eigen::Matrix<double, n, n> factor = M;
        const Eigen::Matrix<double, n, 1> tree = occ::tree_cholesky_solve<double, n, occ::dof_paths>(factor, b);
        EXPECT_LT((tree - dense).norm(), 1e-10 * dense.norm()) << "trial " << trial;
        EXPECT_LT((M * tree - b).norm(), 1e-10 * b.norm()) << "trial " << trial;
    }
}

TEST(OccupantMassSolve, CoordinateTreeIsTheSegmentTree) {
    // Each segment's rotation has its parent segment's on its path; the legs are off the lumbar
    // path, the arm off the neck's.
    for (std::size_t s = 1; s < occ::segment_parent.size(); ++s)
        EXPECT_TRUE(occ::detail::dof_on_path(occ::segment_rotation_dof[static_cast<std::size_t>(occ::segment_parent[s])],
                                             occ::segment_rotation_dof[s]));
    EXPECT_FALSE(occ::detail::dof_on_path(occ::LumbarAxial, occ::Knee));
    EXPECT_FALSE(occ::detail::dof_on_path(occ::NeckLower, occ::Elbow));
    EXPECT_TRUE(occ::detail::dof_on_path(occ::PelvisX, occ::HeadNeck));
}
