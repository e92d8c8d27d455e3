// Velocity-Verlet central differences with RATTLE projections; see explicit_solver.hpp.
#include "structures/explicit_solver.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "core/error.hpp"
#include "structures/checks.hpp"

namespace crushpad::structures {
namespace {

constexpr double lobatto_weight[3] = {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0};

std::string dof_owner(const Model& m, int dof) {
    for (std::size_t n = 0; n < m.x0.size(); ++n) {
        if (m.dof_x[n] == dof) return "x of node " + std::to_string(n);
        if (m.dof_y[n] == dof) return "y of node " + std::to_string(n);
    }
    return "a rotation (dof " + std::to_string(dof) + ")";
}

void check_mass(const Model& m) {
    for (int d = 0; d < m.dof_count; ++d)
        if (!(m.mass_matrix(d, d) > 0.0)) {
            std::ostringstream os;
            os << "explicit dynamics needs mass on every free dof, but " << dof_owner(m, d)
               << " (model node indices: frame nodes first) has none: give its members a density or add a LumpedMass there";
            throw Error(os.str());
        }
}

// Work sigma d eps_p of the fibres and hinges whose plastic state moved between two states.
double plastic_work(const Model& m, const std::vector<PlasticState1D>& f0, const std::vector<PlasticState1D>& f1,
                    const std::vector<PlasticState1D>& s0, const std::vector<PlasticState1D>& s1) {
    assert(f0.size() == f1.size() && s0.size() == s1.size());
    auto point_work = [](const Bilinear1D& law, const PlasticState1D& a, const PlasticState1D& b) {
        const double dp = b.plastic - a.plastic;
        if (dp == 0.0) return 0.0;
        const double sign = dp > 0.0 ? 1.0 : -1.0;
        const double radius = law.yield + (law.hardening == Hardening::Isotropic ? law.plastic_modulus * b.accumulated : 0.0);
        return std::abs(dp) * (radius + sign * b.back);
    };
    double w = 0.0;
    for (std::size_t e = 0; e < m.beams.size(); ++e) {
        const SectionData& sec = m.sections[m.beams.section[e]];
        const std::size_t nf = sec.y.size();
        const std::size_t off = static_cast<std::size_t>(m.beams.fibre_offset[e]);
        const double L0 = m.beams.geometry[e].length;
        for (int p = 0; p < beam_point_count; ++p)
            for (std::size_t k = 0; k < nf; ++k) {
                const std::size_t i = off + p * nf + k;
                w += point_work(sec.law, f0[i], f1[i]) * sec.area[k] * lobatto_weight[p] * L0;
            }
    }
    for (std::size_t s = 0; s < m.springs.size(); ++s) w += point_work(m.springs[s].law, s0[s], s1[s]);
    return w;
}

}  // namespace

double stable_time_step(const Model& m) {
    check_mass(m);
    const int n = m.dof_count;
    if (n == 0) return std::numeric_limits<double>::infinity();
    const RestLinearisation rest = linearise_at_rest(m);
    const Eigen::MatrixXd& N = rest.null_space;
    if (N.cols() == 0) return std::numeric_limits<double>::infinity();
    const Eigen::MatrixXd& K = rest.stiffness;
    const Eigen::MatrixXd M = N.transpose() * m.mass_matrix * N;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, Eigen::EigenvaluesOnly);
    if (es.info() != Eigen::Success) throw Error("stable_time_step: the mass matrix restricted to the constraints is not positive definite");
    const double lmax = es.eigenvalues().maxCoeff();
    double dt = lmax > 0.0 ? 2.0 / std::sqrt(lmax) : std::numeric_limits<double>::infinity();
    for (const ModelDamper& d : m.dampers) {
        const double mx = d.dof_x >= 0 ? m.mass_matrix(d.dof_x, d.dof_x) : 0.0;
        const double my = d.dof_y >= 0 ? m.mass_matrix(d.dof_y, d.dof_y) : 0.0;
        const double md = mx * d.ex * d.ex + my * d.ey * d.ey;
        const double c = d.count * d.law.max_coefficient();
        if (md > 0.0) dt = std::min(dt, 2.0 * md / c);
    }
    return dt;
}

ExplicitSolver::ExplicitSolver(const Model& m, const ExplicitOptions& o) : m_(m), o_(o), st_(initial_state(m)) {
    if (!(o.duration > 0.0 && o.duration <= 1000.0)) detail::refuse("explicit.duration", o.duration, "s", "in (0, 1000]");
    if (!(o.safety > 0.0 && o.safety <= 1.0)) detail::refuse("explicit.safety", o.safety, "", "in (0, 1]");
    if (!(o.output_interval > 0.0)) detail::refuse("explicit.output_interval", o.output_interval, "s", "> 0");
    if (!(o.time_step >= 0.0)) detail::refuse("explicit.time_step", o.time_step, "s", ">= 0 (0: automatic)");
    dt_stable_ = stable_time_step(m);
    if (o.time_step > 0.0) {
        if (o.time_step > dt_stable_) {
            std::ostringstream valid;
            valid << "<= the stable step " << dt_stable_ << " s (2 / omega_max of the model, and 2 m / c of its dampers)";
            detail::refuse("explicit.time_step", o.time_step, "s", valid.str());
        }
        dt_ = o.time_step;
    } else {
        if (!std::isfinite(dt_stable_)) detail::refuse("explicit.time_step", o.time_step, "s", "> 0 for a model with no stiffness (no stable step to derive it from)");
        dt_ = o.safety * dt_stable_;
    }
    dt_ = std::min(dt_, o.output_interval);
    const int n = m.dof_count;
    if (m.diagonal_mass) {
        inv_mass_ = m.mass_diagonal.cwiseInverse();
    } else {
        mass_llt_.compute(m.mass_matrix);
        if (mass_llt_.info() != Eigen::Success) throw Error("explicit dynamics: the mass matrix is not positive definite (a node with no mass?)");
    }
    for (const auto& L : m.links) length_scale_ = std::max(length_scale_, L.length);
    extra_.assign(2 * static_cast<std::size_t>(m.frame_node_count), 0.0);
    damper_force_.assign(m.dampers.size(), 0.0);
    load_factors_.assign(m.loads.size(), 0.0);
    a_ = Eigen::VectorXd::Zero(n);
    // Initial velocity onto the constraints (mass-weighted), then the forces at t = 0.
    if (m.constraint_count() > 0) {
        const Eigen::VectorXd v0 = st_.v;
        project_velocities();
        projection_ = (st_.v - v0).lpNorm<Eigen::Infinity>();
    }
    e_.initial_kinetic = kinetic_energy();
    e_.kinetic = e_.initial_kinetic;
    forces(st_.v);
    st_.commit();
    // The unconstrained acceleration: RATTLE's first drift adds the constraint part by projection.
    a_ = solve_mass(f_total_);
}

double ExplicitSolver::kinetic_energy() const {
    if (m_.diagonal_mass) return 0.5 * st_.v.cwiseProduct(m_.mass_diagonal).dot(st_.v);
    return 0.5 * st_.v.dot(m_.mass_matrix * st_.v);
}

Eigen::VectorXd ExplicitSolver::solve_mass(const Eigen::VectorXd& f) const {
    if (m_.diagonal_mass) return f.cwiseProduct(inv_mass_);
    return mass_llt_.solve(f);
}

void ExplicitSolver::set_extra_force(int node, double fx, double fy) {
    if (node < 0 || node >= m_.frame_node_count) detail::refuse("set_extra_force.node", node, "", "a frame node index");
    detail::require_finite("set_extra_force.fx", fx, "N");
    detail::require_finite("set_extra_force.fy", fy, "N");
    extra_[2 * node] = fx;
    extra_[2 * node + 1] = fy;
}

void ExplicitSolver::forces(const Eigen::VectorXd& vhalf) {
    const int n = m_.dof_count;
    evaluate_internal(m_, st_.q, st_, false, ev_);
    f_int_ = ev_.internal;
    f_load_.setZero(n);
    for (std::size_t i = 0; i < m_.loads.size(); ++i) load_factors_[i] = m_.loads[i].history.factor(t_);
    applied_loads(m_, st_.q, load_factors_, f_load_);
    for (int nd = 0; nd < m_.frame_node_count; ++nd) {
        if (m_.dof_x[nd] >= 0) f_load_[m_.dof_x[nd]] += extra_[2 * nd];
        if (m_.dof_y[nd] >= 0) f_load_[m_.dof_y[nd]] += extra_[2 * nd + 1];
    }
    double ax = 0.0, ay = 0.0;
    m_.body_acceleration(t_, ax, ay);
    f_body_ = m_.mass_x * ax + m_.mass_y * ay;
    f_damp_.setZero(n);
    for (std::size_t d = 0; d < m_.dampers.size(); ++d) {
        const ModelDamper& md = m_.dampers[d];
        const double rate = md.ex * dof_value(vhalf, md.dof_x) + md.ey * dof_value(vhalf, md.dof_y);
        const double F = md.count * md.law.force(rate);  // opposes the rate
        damper_force_[d] = -F;                           // reported as the shock's resisting force
        if (md.dof_x >= 0) f_damp_[md.dof_x] += F * md.ex;
        if (md.dof_y >= 0) f_damp_[md.dof_y] += F * md.ey;
    }
    f_total_ = f_load_ + f_body_ - f_int_ + f_damp_;
}

void ExplicitSolver::project_positions(const Eigen::MatrixXd& G0) {
    Eigen::VectorXd g;
    Eigen::MatrixXd G;
    Eigen::MatrixXd MinvG0t(m_.dof_count, G0.rows());
    for (int k = 0; k < G0.rows(); ++k) MinvG0t.col(k) = solve_mass(G0.row(k).transpose());
    for (int it = 0; it < 50; ++it) {
        evaluate_constraints(m_, st_.q, g, &G);
        if (g.lpNorm<Eigen::Infinity>() <= 1e-13 * length_scale_) return;
        const Eigen::MatrixXd J = G * MinvG0t;
        const Eigen::VectorXd dl = J.partialPivLu().solve(-g);
        st_.q += MinvG0t * dl;
    }
    std::ostringstream os;
    os << "explicit dynamics: the rigid-link constraints could not be satisfied at t = " << t_
       << " s (residual " << g.lpNorm<Eigen::Infinity>() << "); the step " << dt_ << " s may be too large for the motion";
    throw Error(os.str());
}

void ExplicitSolver::project_velocities() {
    Eigen::VectorXd g;
    Eigen::MatrixXd G;
    evaluate_constraints(m_, st_.q, g, &G);
    Eigen::MatrixXd MinvGt(m_.dof_count, G.rows());
    for (int k = 0; k < G.rows(); ++k) MinvGt.col(k) = solve_mass(G.row(k).transpose());
    const Eigen::MatrixXd J = G * MinvGt;
    const Eigen::VectorXd mu = J.partialPivLu().solve(-(G * st_.v));
    st_.v += MinvGt * mu;
}

void ExplicitSolver::step() {
    const bool constrained = m_.constraint_count() > 0;
    const Eigen::VectorXd q0 = st_.q;
    const Eigen::VectorXd f_int0 = f_int_, f_load0 = f_load_, f_body0 = f_body_, f_damp0 = f_damp_;
    Eigen::MatrixXd G0;
    if (constrained) {
        Eigen::VectorXd g;
        evaluate_constraints(m_, st_.q, g, &G0);
    }
    Eigen::VectorXd vhalf = st_.v + 0.5 * dt_ * a_;
    st_.q += dt_ * vhalf;
    if (constrained) {
        project_positions(G0);
        vhalf = (st_.q - q0) / dt_;
    }
    t_ += dt_;
    forces(vhalf);
    const Eigen::VectorXd dq = st_.q - q0;
    e_.internal += 0.5 * (f_int0 + f_int_).dot(dq);
    e_.external += 0.5 * (f_load0 + f_load_).dot(dq);
    e_.body += 0.5 * (f_body0 + f_body_).dot(dq);
    e_.damper -= 0.5 * (f_damp0 + f_damp_).dot(dq);
    st_.v = vhalf + 0.5 * dt_ * solve_mass(f_total_);
    if (constrained) project_velocities();
    a_ = 2.0 * (st_.v - vhalf) / dt_;
    e_.plastic += plastic_work(m_, st_.fibres, st_.fibres_trial, st_.springs, st_.springs_trial);
    st_.commit();
    e_.kinetic = kinetic_energy();
    ++steps_;
    if (!st_.q.allFinite()) {
        std::ostringstream os;
        os << "explicit dynamics diverged at t = " << t_ << " s (step " << steps_ << ", dt " << dt_ << " s)";
        throw Error(os.str());
    }
}

double ExplicitSolver::damper_stroke(int d) const {
    const ModelDamper& md = m_.dampers[d];
    return md.ex * dof_value(st_.q, md.dof_x) + md.ey * dof_value(st_.q, md.dof_y);
}
double ExplicitSolver::damper_rate(int d) const {
    const ModelDamper& md = m_.dampers[d];
    return md.ex * dof_value(st_.v, md.dof_x) + md.ey * dof_value(st_.v, md.dof_y);
}
double ExplicitSolver::node_ux(int n) const { return dof_value(st_.q, m_.dof_x[n]); }
double ExplicitSolver::node_uy(int n) const { return dof_value(st_.q, m_.dof_y[n]); }
double ExplicitSolver::node_vx(int n) const { return dof_value(st_.v, m_.dof_x[n]); }
double ExplicitSolver::node_vy(int n) const { return dof_value(st_.v, m_.dof_y[n]); }
double ExplicitSolver::node_ax(int n) const { return dof_value(a_, m_.dof_x[n]); }
double ExplicitSolver::node_ay(int n) const { return dof_value(a_, m_.dof_y[n]); }
double ExplicitSolver::node_rotation(int n) const { return angle_of(m_, m_.node_angle[n], st_.q); }

DynamicResult run_dynamic(const Model& m, const ExplicitOptions& o) {
    ExplicitSolver s(m, o);
    DynamicResult r;
    r.formulation = m.formulation;
    r.time_step = s.time_step();
    r.stable_time_step = s.stable_step();
    r.initial_velocity_mismatch = m.initial_velocity_mismatch;
    r.initial_velocity_projection = s.initial_velocity_projection();
    // Samples every `every` steps, and the run ends on a sample, so the histories are uniform.
    const long every = std::max<long>(1, std::lround(o.output_interval / s.time_step()));
    const long total = every * static_cast<long>(std::ceil(o.duration / (every * s.time_step()) - 1e-9));
    const int nn = m.frame_node_count;
    const std::size_t nj = m.joint_spring.size(), nd = m.dampers.size();
    std::vector<double> t;
    std::vector<std::vector<double>> ux(nn), uy(nn), ax(nn), ay(nn), rot(nn), jr(nj), jm(nj), df(nd), ds(nd);
    std::vector<double> ek, ei, ep, ed, ee, eb, err;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto record = [&]() {
        t.push_back(s.time());
        for (int n = 0; n < nn; ++n) {
            ux[n].push_back(s.node_ux(n));
            uy[n].push_back(s.node_uy(n));
            ax[n].push_back(s.node_ax(n));
            ay[n].push_back(s.node_ay(n));
            rot[n].push_back(s.node_rotation(n));
        }
        const Evaluation& ev = s.evaluation();
        for (std::size_t j = 0; j < nj; ++j) {
            const int sp = m.joint_spring[j];
            if (sp >= 0) {
                jr[j].push_back(ev.spring_rotation[sp]);
                jm[j].push_back(ev.spring_moment[sp]);
            } else {
                jr[j].push_back(nan);
                const int e = m.joint_element[j];
                jm[j].push_back(e >= 0 ? ev.beam_moment[3 * e + m.joint_point[j]] : nan);
            }
        }
        for (std::size_t d = 0; d < nd; ++d) {
            df[d].push_back(s.damper_force(static_cast<int>(d)));
            ds[d].push_back(s.damper_stroke(static_cast<int>(d)));
        }
        const Energies& e = s.energies();
        ek.push_back(e.kinetic);
        ei.push_back(e.internal);
        ep.push_back(e.plastic);
        ed.push_back(e.damper);
        ee.push_back(e.external);
        eb.push_back(e.body);
        err.push_back(e.error());
        r.max_energy_error = std::max(r.max_energy_error, std::abs(e.error()));
        r.energy_scale = std::max({r.energy_scale, e.initial_kinetic, std::abs(e.kinetic), std::abs(e.internal),
                                   std::abs(e.external), std::abs(e.body), std::abs(e.damper)});
    };
    record();
    for (long k = 1; k <= total; ++k) {
        s.step();
        if (k % every == 0) record();
    }
    auto name = [&](int n) { return m.node_names[n]; };
    for (int n = 0; n < nn; ++n) {
        r.ux.emplace_back("ux_" + name(n), "m", t, ux[n]);
        r.uy.emplace_back("uy_" + name(n), "m", t, uy[n]);
        r.ax.emplace_back("ax_" + name(n), "m/s^2", t, ax[n]);
        r.ay.emplace_back("ay_" + name(n), "m/s^2", t, ay[n]);
        r.rotation.emplace_back("rotation_" + name(n), "rad", t, rot[n]);
    }
    for (std::size_t j = 0; j < nj; ++j) {
        r.joint_rotation.emplace_back("rotation_" + m.joint_names[j], "rad", t, jr[j]);
        r.joint_moment.emplace_back("moment_" + m.joint_names[j], "N m", t, jm[j]);
    }
    for (std::size_t d = 0; d < nd; ++d) {
        r.damper_force.emplace_back("damper_force_" + std::to_string(d), "N", t, df[d]);
        r.damper_stroke.emplace_back("damper_stroke_" + std::to_string(d), "m", t, ds[d]);
    }
    r.kinetic = core::TimeSeries("kinetic_energy", "J", t, ek);
    r.internal = core::TimeSeries("internal_work", "J", t, ei);
    r.plastic = core::TimeSeries("plastic_work", "J", t, ep);
    r.damper = core::TimeSeries("damper_dissipation", "J", t, ed);
    r.external = core::TimeSeries("external_work", "J", t, ee);
    r.body = core::TimeSeries("body_force_work", "J", t, eb);
    r.energy_error = core::TimeSeries("energy_error", "J", t, err);
    r.steps = s.steps();
    for (std::size_t j = 0; j < nj; ++j) {
        const int sp = m.joint_spring[j];
        r.final_joint_plastic_rotation.push_back(sp >= 0 ? s.state().springs[sp].plastic : nan);
    }
    for (const auto& f : s.state().fibres) r.final_max_plastic_strain = std::max(r.final_max_plastic_strain, std::abs(f.plastic));
    r.final_q = s.state().q;
    return r;
}

}  // namespace crushpad::structures
