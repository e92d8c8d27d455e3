#pragma once
// Element properties measured through the solver itself, for the element tests
// (test_selective_reduced.cpp, test_fully_integrated.cpp): a distorted single element, the
// stiffness matrix assembled column by column from one cycle's corner forces, its eigenvalues and
// zero modes, and a plane-strain cantilever's tip deflection against Timoshenko beam theory.
#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <vector>

#include "fe_head/solver.hpp"
#include "fe_test_util.hpp"

namespace crushpad::fe::test {

// One element, its nodes moved off the cube: no face is planar, no edge parallel to another.
inline Model distorted_element(const Material& m) {
    Model model = block_model(0.01, 0.01, 0.01, 1, 1, 1, m);
    const double d[8][3] = {{0.4, -0.3, 0.2}, {-0.2, 0.5, -0.1}, {0.3, 0.2, 0.4}, {-0.1, -0.4, 0.3},
                            {0.2, 0.1, -0.5}, {-0.3, -0.2, 0.1}, {0.5, -0.1, -0.2}, {-0.4, 0.3, 0.2}};
    for (std::size_t i = 0; i < 8; ++i) {
        model.mesh.x[i] += 1e-3 * d[i][0];
        model.mesh.y[i] += 1e-3 * d[i][1];
        model.mesh.z[i] += 1e-3 * d[i][2];
    }
    return model;
}

struct Assembled {
    Eigen::MatrixXd stiffness;  ///< 3 n x 3 n, dof 3 i + axis (N/m)
    Eigen::VectorXd mass;       ///< lumped, per dof (kg)
    double element_time_step;   ///< the solver's stable step of element 0 (no safety factor)
};

// K column by column: from rest and zero stress, dof k moves at v0 for one cycle; the next
// cycle's corner forces, gathered per node, are -K e_k v0 dt. v0 dt is 1e-10 of the element
// size, so the geometry change (the only nonlinearity) is far below the tolerances used.
inline Assembled assemble(Model model, ElementFormulation element, double hourglass = 0.0) {
    model.controls.element = element;
    model.controls.hourglass_form = HourglassForm::Stiffness;
    model.controls.hourglass_coefficient = hourglass;
    model.controls.bulk_viscosity_linear = 0.0;
    model.controls.bulk_viscosity_quadratic = 0.0;
    const std::size_t nn = model.mesh.num_nodes(), ndof = 3 * nn;
    Assembled out;
    out.stiffness.setZero(static_cast<Eigen::Index>(ndof), static_cast<Eigen::Index>(ndof));
    out.mass.resize(static_cast<Eigen::Index>(ndof));
    const double v0 = 1e-6;
    for (std::size_t k = 0; k < ndof; ++k) {
        Model probe = model;
        probe.vx0.assign(nn, 0.0);
        probe.vy0.assign(nn, 0.0);
        probe.vz0.assign(nn, 0.0);
        std::vector<double>* v[3] = {&probe.vx0, &probe.vy0, &probe.vz0};
        (*v[k % 3])[k / 3] = v0;
        probe.fixed.assign(nn, 0);
        Solver solver(probe);
        solver.step();
        const double dt = solver.time_step();
        solver.step();
        const ElementState& el = solver.elements();
        Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(ndof));
        for (std::size_t c = 0; c < el.connectivity.size(); ++c) {
            const auto n = static_cast<Eigen::Index>(el.connectivity[c]);
            f(3 * n) += el.fx[c];
            f(3 * n + 1) += el.fy[c];
            f(3 * n + 2) += el.fz[c];
        }
        out.stiffness.col(static_cast<Eigen::Index>(k)) = -f / (v0 * dt);
        if (k == 0) {
            for (std::size_t i = 0; i < nn; ++i)
                for (Eigen::Index a = 0; a < 3; ++a)
                    out.mass(3 * static_cast<Eigen::Index>(i) + a) = solver.nodes().mass[i];
            out.element_time_step = el.time_step[0];
        }
    }
    return out;
}

// Ascending eigenvalues of the symmetric part; *asymmetry gets ||K - K^T|| / ||K||.
inline Eigen::VectorXd eigenvalues(const Eigen::MatrixXd& k, double* asymmetry = nullptr) {
    if (asymmetry) *asymmetry = (k - k.transpose()).norm() / k.norm();
    const Eigen::MatrixXd sym = 0.5 * (k + k.transpose());
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym, Eigen::EigenvaluesOnly).eigenvalues();
}

inline int zero_modes(const Eigen::VectorXd& lambda) {
    int n = 0;
    const double scale = lambda.cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < lambda.size(); ++i) n += std::abs(lambda(i)) < 1e-7 * scale;
    return n;
}

// Cantilever in plane strain (y held), clamped at x = 0, a tip load P shared by the tip nodes
// in proportion to their height: static tip deflection from the assembled stiffness, against
// Timoshenko beam theory delta = P L^3 / (3 E' I) + P L / (kappa G A), E' = E / (1 - nu^2),
// kappa = 5/6. Returns delta_FE / delta_beam.
inline double cantilever_ratio(int nx, int nz, double nu, ElementFormulation element, double hourglass) {
    const double length = 0.2, height = 0.02, width = 0.02, e = 1e6, load = 0.01;
    Model model = block_model(length, width, height, nx, 1, nz, elastic(e, nu, 1000.0));
    const Assembled a = assemble(model, element, hourglass);
    const std::size_t nn = model.mesh.num_nodes();
    std::vector<Eigen::Index> free_dof(3 * nn, -1);
    Eigen::Index nf = 0;
    for (std::size_t i = 0; i < nn; ++i)
        for (std::size_t d = 0; d < 3; ++d)
            if (model.mesh.x[i] > 0.0 && d != 1) free_dof[3 * i + d] = nf++;
    Eigen::MatrixXd k(nf, nf);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(nf);
    for (std::size_t r = 0; r < 3 * nn; ++r) {
        if (free_dof[r] < 0) continue;
        for (std::size_t c = 0; c < 3 * nn; ++c)
            if (free_dof[c] >= 0)
                k(free_dof[r], free_dof[c]) = a.stiffness(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c));
    }
    const double dz = height / nz;
    std::vector<std::size_t> tip;
    for (std::size_t i = 0; i < nn; ++i)
        if (std::abs(model.mesh.x[i] - length) < 1e-12) {
            const bool edge = model.mesh.z[i] < 1e-12 || model.mesh.z[i] > height - 1e-12;
            f(free_dof[3 * i + 2]) = -load * (edge ? 0.5 : 1.0) * dz / height / 2.0;  // 2 nodes across y
            tip.push_back(i);
        }
    const Eigen::VectorXd u = (0.5 * (k + k.transpose())).ldlt().solve(f);
    double delta = 0.0;
    for (std::size_t i : tip) delta -= u(free_dof[3 * i + 2]) * (-f(free_dof[3 * i + 2])) / load;
    const double ep = e / (1 - nu * nu), g = e / (2 * (1 + nu));
    const double inertia = width * height * height * height / 12.0, area = width * height;
    const double beam = load * length * length * length / (3 * ep * inertia) + load * length / (5.0 / 6.0 * g * area);
    return delta / beam;
}

}  // namespace crushpad::fe::test
