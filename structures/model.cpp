// The evaluation of a discrete model: internal forces, constraints and loads (the model is built
// from a Frame in model_build.cpp). See model.hpp.
#include "structures/model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>

#include <Eigen/QR>

#include "core/enum_names.hpp"
#include "core/error.hpp"
#include "structures/checks.hpp"

namespace crushpad::structures {

namespace {
constexpr core::EnumName<Formulation> formulation_names[] = {
    {Formulation::PlasticHinge, "plastic_hinge"}, {Formulation::RigidFlexible, "rigid_flexible"}, {Formulation::BeamFE, "beam_fe"}};
}  // namespace

std::string_view formulation_name(Formulation f) { return core::enum_name(formulation_names, f); }

void Model::body_acceleration(double t, double& ax, double& ay) const {
    ax = gravity_x - (base_acceleration_x.empty() ? 0.0 : base_acceleration_x.at(t));
    ay = gravity_y - (base_acceleration_y.empty() ? 0.0 : base_acceleration_y.at(t));
}

namespace {

// ---- angle kinematics -----------------------------------------------------------------------

struct AngleKinematics {
    double value = 0.0;
    int n = 0;                   // entries in dof / grad (0, 1 or 4)
    int dof[4] = {-1, -1, -1, -1};
    double grad[4] = {0, 0, 0, 0};
    double hess[4][4] = {};
};

AngleKinematics kinematics(const Model& m, const AngleRef& ref, const Eigen::VectorXd& q) {
    AngleKinematics k;
    if (ref.kind == AngleRef::Kind::Ground) return k;
    if (ref.kind == AngleRef::Kind::Rotation) {
        k.value = q[ref.index];
        k.n = 1;
        k.dof[0] = ref.index;
        k.grad[0] = 1.0;
        return k;
    }
    const RigidLink& L = m.links[ref.index];
    const int i = L.node_i, j = L.node_j;
    const double dx = (m.x0[j] + node_ux(m, q, j)) - (m.x0[i] + node_ux(m, q, i));
    const double dy = (m.y0[j] + node_uy(m, q, j)) - (m.y0[i] + node_uy(m, q, i));
    const double l2 = dx * dx + dy * dy, l4 = l2 * l2;
    k.value = wrap_angle(std::atan2(dy, dx) - L.angle);
    k.n = 4;
    k.dof[0] = m.dof_x[i];
    k.dof[1] = m.dof_y[i];
    k.dof[2] = m.dof_x[j];
    k.dof[3] = m.dof_y[j];
    const double gx = -dy / l2, gy = dx / l2;
    const double g[4] = {-gx, -gy, gx, gy};
    const double hxx = 2.0 * dx * dy / l4, hxy = (dy * dy - dx * dx) / l4, hyy = -hxx;
    const double H[2][2] = {{hxx, hxy}, {hxy, hyy}};
    for (int a = 0; a < 4; ++a) {
        k.grad[a] = g[a];
        for (int b = 0; b < 4; ++b) {
            const double sign = ((a < 2) == (b < 2)) ? 1.0 : -1.0;
            k.hess[a][b] = sign * H[a % 2][b % 2];
        }
    }
    return k;
}

// Relative angle a - b with its gradient and Hessian scattered through callbacks.
struct Relative {
    AngleKinematics a, b;
    double value() const { return a.value - b.value; }
    template <class F>
    void for_grad(F f) const {
        for (int i = 0; i < a.n; ++i) if (a.dof[i] >= 0) f(a.dof[i], a.grad[i]);
        for (int i = 0; i < b.n; ++i) if (b.dof[i] >= 0) f(b.dof[i], -b.grad[i]);
    }
    void add_grad(Eigen::Ref<Eigen::VectorXd> v, double s) const {
        for_grad([&](int d, double g) { v[d] += s * g; });
    }
    void add_outer(Eigen::MatrixXd& K, double s) const {
        for_grad([&](int d1, double g1) { for_grad([&](int d2, double g2) { K(d1, d2) += s * g1 * g2; }); });
    }
    void add_hessian(Eigen::MatrixXd& K, double s) const {
        auto one = [&](const AngleKinematics& k, double sign) {
            for (int i = 0; i < k.n; ++i)
                for (int j = 0; j < k.n; ++j)
                    if (k.dof[i] >= 0 && k.dof[j] >= 0) K(k.dof[i], k.dof[j]) += sign * s * k.hess[i][j];
        };
        one(a, 1.0);
        one(b, -1.0);
    }
};

Relative relative(const Model& m, const AngleRef& a, const AngleRef& b, const Eigen::VectorXd& q) {
    return {kinematics(m, a, q), kinematics(m, b, q)};
}

}  // namespace

State initial_state(const Model& m) {
    State s;
    s.q = Eigen::VectorXd::Zero(m.dof_count);
    s.v = m.initial_velocity;
    s.fibres.assign(m.fibre_state_count, PlasticState1D{});
    s.fibres_trial = s.fibres;
    s.springs.assign(m.springs.size(), PlasticState1D{});
    s.springs_trial = s.springs;
    return s;
}

RestLinearisation linearise_at_rest(const Model& m) {
    const int n = m.dof_count;
    State st = initial_state(m);
    Evaluation ev;
    evaluate_internal(m, st.q, st, true, ev);
    Eigen::VectorXd g;
    Eigen::MatrixXd G;
    evaluate_constraints(m, st.q, g, &G);
    RestLinearisation r;
    if (G.rows() == 0) {
        r.null_space = Eigen::MatrixXd::Identity(n, n);
    } else {
        Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(G.transpose());
        const int rank = static_cast<int>(qr.rank());
        const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
        r.null_space = Q.rightCols(n - rank);
    }
    const Eigen::MatrixXd& N = r.null_space;
    r.stiffness = N.transpose() * (0.5 * (ev.tangent + ev.tangent.transpose())) * N;
    return r;
}

double angle_of(const Model& m, const AngleRef& ref, const Eigen::VectorXd& q) {
    return kinematics(m, ref, q).value;
}

void evaluate_internal(const Model& m, const Eigen::VectorXd& q, State& st, bool with_tangent,
                       Evaluation& out) {
    const int n = m.dof_count;
    out.internal.setZero(n);
    if (with_tangent) out.tangent.setZero(n, n);
    const std::size_t ne = m.beams.size();
    out.beam_axial.resize(3 * ne);
    out.beam_moment.resize(3 * ne);
    BeamResponse r;
    for (std::size_t e = 0; e < ne; ++e) {
        const int a = m.beams.node_i[e], b = m.beams.node_j[e];
        const int dofs[6] = {m.dof_x[a], m.dof_y[a], m.beams.rot_i[e], m.dof_x[b], m.dof_y[b], m.beams.rot_j[e]};
        Eigen::Matrix<double, 6, 1> u;
        for (int k = 0; k < 6; ++k) u[k] = dofs[k] >= 0 ? q[dofs[k]] : 0.0;
        const SectionData& sec = m.sections[m.beams.section[e]];
        const std::size_t off = static_cast<std::size_t>(m.beams.fibre_offset[e]);
        corotational_beam(sec.view(), m.beams.geometry[e], u, st.fibres.data() + off, st.fibres_trial.data() + off,
                          with_tangent, r);
        for (int k = 0; k < 3; ++k) {
            out.beam_axial[3 * e + k] = r.axial[k];
            out.beam_moment[3 * e + k] = r.moment[k];
        }
        for (int i = 0; i < 6; ++i) {
            if (dofs[i] < 0) continue;
            out.internal[dofs[i]] += r.force[i];
            if (with_tangent)
                for (int j = 0; j < 6; ++j)
                    if (dofs[j] >= 0) out.tangent(dofs[i], dofs[j]) += r.tangent(i, j);
        }
    }
    out.spring_rotation.resize(m.springs.size());
    out.spring_moment.resize(m.springs.size());
    for (std::size_t s = 0; s < m.springs.size(); ++s) {
        const Relative rel = relative(m, m.springs[s].a, m.springs[s].b, q);
        const double theta = rel.value();
        const Response1D resp = bilinear_response(m.springs[s].law, st.springs[s], theta);
        st.springs_trial[s] = resp.trial;
        out.spring_rotation[s] = theta;
        out.spring_moment[s] = resp.value;
        rel.add_grad(out.internal, resp.value);
        if (with_tangent) {
            rel.add_outer(out.tangent, resp.tangent);
            rel.add_hessian(out.tangent, resp.value);
        }
    }
}

void evaluate_constraints(const Model& m, const Eigen::VectorXd& q, Eigen::VectorXd& g,
                          Eigen::MatrixXd* G, const Eigen::VectorXd* lambda, Eigen::MatrixXd* H) {
    const int nc = m.constraint_count();
    g.setZero(nc);
    if (G) G->setZero(nc, m.dof_count);
    int row = 0;
    for (const RigidLink& L : m.links) {
        const int i = L.node_i, j = L.node_j;
        const double dx = (m.x0[j] + node_ux(m, q, j)) - (m.x0[i] + node_ux(m, q, i));
        const double dy = (m.y0[j] + node_uy(m, q, j)) - (m.y0[i] + node_uy(m, q, i));
        const double l = std::hypot(dx, dy);
        g[row] = l - L.length;
        const int dofs[4] = {m.dof_x[i], m.dof_y[i], m.dof_x[j], m.dof_y[j]};
        const double e[4] = {-dx / l, -dy / l, dx / l, dy / l};
        if (G)
            for (int k = 0; k < 4; ++k) if (dofs[k] >= 0) (*G)(row, dofs[k]) = e[k];
        if (lambda && H) {
            const double lam = (*lambda)[row];
            const double ex = dx / l, ey = dy / l;
            const double P[2][2] = {{(1 - ex * ex) / l, -ex * ey / l}, {-ex * ey / l, (1 - ey * ey) / l}};
            for (int a = 0; a < 4; ++a)
                for (int b = 0; b < 4; ++b) {
                    if (dofs[a] < 0 || dofs[b] < 0) continue;
                    const double sign = ((a < 2) == (b < 2)) ? 1.0 : -1.0;
                    (*H)(dofs[a], dofs[b]) += lam * sign * P[a % 2][b % 2];
                }
        }
        ++row;
    }
    for (const AngleConstraint& c : m.angle_constraints) {
        const Relative rel = relative(m, c.a, c.b, q);
        g[row] = rel.value();
        if (G) rel.for_grad([&](int d, double v) { (*G)(row, d) += v; });
        if (lambda && H) rel.add_hessian(*H, (*lambda)[row]);
        ++row;
    }
}

void applied_loads(const Model& m, const Eigen::VectorXd& q, const std::vector<double>& factors,
                   Eigen::VectorXd& force, Eigen::MatrixXd* tangent) {
    for (std::size_t i = 0; i < m.loads.size(); ++i) {
        const ModelLoad& l = m.loads[i];
        const double k = factors[i];
        if (k == 0.0) continue;
        if (l.dof_x >= 0) force[l.dof_x] += k * l.fx;
        if (l.dof_y >= 0) force[l.dof_y] += k * l.fy;
        if (l.moment != 0.0) {
            const Relative rel = relative(m, l.moment_on, AngleRef{}, q);
            rel.add_grad(force, k * l.moment);
            // f_ext = M dphi/dq depends on q for a chord: d f_ext / dq = M d2phi/dq2, which enters
            // the residual r = f_int - f_ext with a minus sign.
            if (tangent) rel.add_hessian(*tangent, -k * l.moment);
        }
    }
}

}  // namespace crushpad::structures
