// Linearised natural frequencies; see modal.hpp.
#include "structures/modal.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/error.hpp"
#include "core/units.hpp"
#include "structures/checks.hpp"

namespace crushpad::structures {

Eigen::MatrixXd mass_matrix(const Model& m, MassKind kind) {
    if (kind == MassKind::Lumped) return m.mass_matrix;
    Eigen::MatrixXd M = m.mass_matrix;
    // Replace each beam's lumped contribution by its consistent matrix, rotated to global axes.
    for (std::size_t e = 0; e < m.beams.size(); ++e) {
        const BeamGeometry& g = m.beams.geometry[e];
        const int a = m.beams.node_i[e], b = m.beams.node_j[e];
        const int dofs[6] = {m.dof_x[a], m.dof_y[a], m.beams.rot_i[e], m.dof_x[b], m.dof_y[b], m.beams.rot_j[e]};
        const double L = g.length;
        const double me = m.beam_mass[e];
        Eigen::Matrix<double, 6, 6> lumped = Eigen::Matrix<double, 6, 6>::Zero();
        lumped(0, 0) = lumped(1, 1) = lumped(3, 3) = lumped(4, 4) = 0.5 * me;
        lumped(2, 2) = lumped(5, 5) = me * L * L / 78.0;
        Eigen::Matrix<double, 6, 6> local = Eigen::Matrix<double, 6, 6>::Zero();
        const double c = me / 420.0;
        // local order: u1, v1, th1, u2, v2, th2
        local(0, 0) = local(3, 3) = me / 3.0;
        local(0, 3) = local(3, 0) = me / 6.0;
        local(1, 1) = local(4, 4) = 156 * c;
        local(1, 2) = local(2, 1) = 22 * L * c;
        local(1, 4) = local(4, 1) = 54 * c;
        local(1, 5) = local(5, 1) = -13 * L * c;
        local(2, 2) = local(5, 5) = 4 * L * L * c;
        local(2, 4) = local(4, 2) = 13 * L * c;
        local(2, 5) = local(5, 2) = -3 * L * L * c;
        local(4, 5) = local(5, 4) = -22 * L * c;
        const double cs = std::cos(g.angle), sn = std::sin(g.angle);
        Eigen::Matrix<double, 6, 6> T = Eigen::Matrix<double, 6, 6>::Zero();
        for (int k = 0; k < 2; ++k) {
            T(3 * k, 3 * k) = cs;
            T(3 * k, 3 * k + 1) = sn;
            T(3 * k + 1, 3 * k) = -sn;
            T(3 * k + 1, 3 * k + 1) = cs;
            T(3 * k + 2, 3 * k + 2) = 1.0;
        }
        const Eigen::Matrix<double, 6, 6> consistent = T.transpose() * local * T;
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
                if (dofs[i] >= 0 && dofs[j] >= 0) M(dofs[i], dofs[j]) += consistent(i, j) - lumped(i, j);
    }
    return M;
}

ModalResult natural_frequencies(const Model& m, int count, MassKind kind) {
    if (count < 1) detail::refuse("natural_frequencies.count", count, "", ">= 1");
    const RestLinearisation rest = linearise_at_rest(m);
    const Eigen::MatrixXd& N = rest.null_space;
    const Eigen::MatrixXd& K = rest.stiffness;
    const Eigen::MatrixXd M = N.transpose() * mass_matrix(m, kind) * N;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, Eigen::EigenvaluesOnly);
    if (es.info() != Eigen::Success) throw Error("natural_frequencies: the mass is singular on a free dof (a node without mass?)");
    ModalResult r;
    for (int i = 0; i < std::min<int>(count, static_cast<int>(es.eigenvalues().size())); ++i)
        r.frequencies.push_back(std::sqrt(std::max(0.0, es.eigenvalues()[i])) / (2.0 * core::pi));
    return r;
}

}  // namespace crushpad::structures
