// The Solver's cycle (solver.hpp): one function per physical step. The set-up is in
// solver_setup.cpp, the element loops in element_forces_one_point.cpp and
// element_forces_selective.cpp.
#include "fe_head/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "fe_head/element_forces_one_point.hpp"
#include "fe_head/element_forces_selective.hpp"
#include "fe_head/solver_internal.hpp"

namespace crushpad::fe {

std::string message_number(double v) {
    std::ostringstream out;
    out.precision(4);
    out << v;
    return out.str();
}

std::string element_location(const ElementState& el, const NodeState& nd, std::size_t e) {
    double c[3] = {0, 0, 0};
    for (int k = 0; k < 8; ++k) {
        const auto n = static_cast<std::size_t>(el.connectivity[8 * e + k]);
        c[0] += nd.x[n] / 8;
        c[1] += nd.y[n] / 8;
        c[2] += nd.z[n] / 8;
    }
    return "element " + std::to_string(e) + " (centre x " + message_number(c[0]) + " m, y " +
           message_number(c[1]) + " m, z " + message_number(c[2]) + " m)";
}

HeadSums head_sums(const NodeState& nd, const HeadState& head) {
    HeadSums s;
    s.bottom = std::numeric_limits<double>::infinity();
    for (auto i = static_cast<std::size_t>(head.first_node); i < static_cast<std::size_t>(head.end_node); ++i) {
        const double m = nd.mass[i];
        s.mass += m;
        s.moment[0] += m * nd.x[i];
        s.moment[1] += m * nd.y[i];
        s.moment[2] += m * nd.z[i];
        s.momentum[0] += m * nd.vx[i];
        s.momentum[1] += m * nd.vy[i];
        s.momentum[2] += m * nd.vz[i];
        s.force[0] += nd.fcx[i];
        s.force[1] += nd.fcy[i];
        s.force[2] += nd.fcz[i];
        s.bottom = std::min(s.bottom, nd.z[i]);
    }
    return s;
}

// Stress update to t^n (strain increment over dt_strain = dt^(n-1/2) with the velocities
// v^(n-1/2) on the geometry x^n), corner forces f^n and each element's stable step.
ElementLoopSummary Solver::compute_element_forces(double dt_strain) {
    if (controls_.element == ElementFormulation::SelectiveReduced)
        return selective_reduced_element_forces(controls_, materials_.data(), nodes_, dt_strain, elements_,
                                                points_);
    if (controls_.element == ElementFormulation::FullyIntegrated)
        return fully_integrated_element_forces(controls_, materials_.data(), nodes_, dt_strain, elements_, points_);
    return one_point_element_forces(controls_, materials_.data(), nodes_, dt_strain, elements_);
}

// Penalty contact of the impactor with the contact nodes at x^n, with Coulomb friction that at
// most stops the tangential slip within one step. Serial over the (few) contact nodes, in index
// order: the impactor's force is a fixed-order sum.
void Solver::compute_contact_forces(bool compute_energies, double dt_strain) {
    if (!has_impactor_) return;
    NodeState& nd = nodes_;
    ContactState& ct = contact_;
    const double reach = impactor_reach(impactor_shape_);
    const double mu = contact_controls_.friction;
    double fsum[3] = {0, 0, 0};
    double penalty_energy = 0.0;
    for (std::size_t j = 0; j < ct.node.size(); ++j) {
        const auto i = static_cast<std::size_t>(ct.node[j]);
        nd.fcx[i] = nd.fcy[i] = nd.fcz[i] = 0.0;
        const double p[3] = {nd.x[i], nd.y[i], nd.z[i]};
        if (std::isfinite(reach)) {
            const double dx = p[0] - impactor_.x[0], dy = p[1] - impactor_.x[1],
                         dz = p[2] - impactor_.x[2];
            if (dx * dx + dy * dy + dz * dz > reach * reach) continue;
        }
        double n[3];
        const double gap = impactor_gap(impactor_shape_, impactor_.x, p, n);
        if (gap >= 0.0) continue;
        const double k = ct.stiffness[j];
        const double fn = -k * gap;
        double f[3] = {fn * n[0], fn * n[1], fn * n[2]};
        if (mu > 0.0) {
            const double vr[3] = {nd.vx[i] - impactor_.v[0], nd.vy[i] - impactor_.v[1],
                                  nd.vz[i] - impactor_.v[2]};
            const double dt = dt_strain > 0.0 ? dt_strain : ct.time_step;
            ct.friction_work += coulomb_friction(vr, n, fn, mu, nd.mass[i], dt, f) * dt_strain;
        }
        nd.fcx[i] = f[0];
        nd.fcy[i] = f[1];
        nd.fcz[i] = f[2];
        for (int d = 0; d < 3; ++d) fsum[d] -= f[d];
        penalty_energy += 0.5 * k * gap * gap;
    }
    if (ct.has_backing) {
        const double low = impactor_shape_.shape == ImpactorShape::FlatPlate
                               ? impactor_.x[2]
                               : impactor_.x[2] - impactor_shape_.semi_axes[2];
        const double gap = low - ct.backing_z;
        if (gap < 0.0) {
            fsum[2] += -ct.backing_stiffness * gap;
            penalty_energy += 0.5 * ct.backing_stiffness * gap * gap;
        }
    }
    for (int d = 0; d < 3; ++d) impactor_.force[d] = fsum[d];
    if (compute_energies) ct.energy = penalty_energy + ct.friction_work;
}

// Nodes of the elements whose added mass grew take an eighth of it each. Momentum is kept: the
// added mass joins the node at rest, so v becomes m_old v / m_new and the kinetic energy this
// removes is booked (scaling_loss) in the balance.
void Solver::apply_added_mass() {
    ElementState& el = elements_;
    NodeState& nd = nodes_;
    const auto nn = static_cast<std::ptrdiff_t>(nd.x.size());
#pragma omp parallel for schedule(static) if (nn > parallel_threshold)
    for (std::ptrdiff_t ii = 0; ii < nn; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        double m = nd.mass0[i];
        for (auto c = nd.corner_begin[i]; c < nd.corner_begin[i + 1]; ++c)
            m += el.added_mass[static_cast<std::size_t>(nd.corner[static_cast<std::size_t>(c)] / 8)] / 8.0;
        if (!(m > nd.mass[i])) continue;
        const double keep = nd.mass[i] / m;
        const std::uint8_t fixed = nd.fixed[i];
        double* v[3] = {&nd.vx[i], &nd.vy[i], &nd.vz[i]};
        double loss = 0.0;
        for (int d = 0; d < 3; ++d) {
            if (fixed & (1u << d)) continue;
            loss += 0.5 * (nd.mass[i] - m * keep * keep) * (*v[d]) * (*v[d]);
            *v[d] *= keep;
        }
        nd.scaling_loss[i] += loss;
        nd.mass[i] = m;
        nd.inv_mass[i] = 1.0 / m;
    }
}

double Solver::added_mass() const {
    double sum = 0.0;
    for (double m : elements_.added_mass) sum += m;
    return sum;
}

// Zeroed before the rigid impactor's contact, which assigns its nodes' forces: the passes below
// then add to whatever the impactor put there.
void Solver::clear_surface_contact_forces() {
    NodeState& nd = nodes_;
    for (auto n : contact_.surface_force_nodes) {
        const auto i = static_cast<std::size_t>(n);
        nd.fcx[i] = nd.fcy[i] = nd.fcz[i] = 0.0;
    }
}

void Solver::compute_surface_contact_forces(bool compute_energies, double dt_strain) {
    if (contact_.surface_force_nodes.empty()) return;
    double penalty = 0.0, friction = 0.0;
    for (auto& pass : surface_passes_) {
        penalty += pass.add_forces(nodes_, dt_strain);
        friction += pass.friction_work();
    }
    if (backing_plane_) penalty += backing_plane_->add_forces(nodes_);
    if (compute_energies) contact_.surface_energy = penalty + friction;
}

// element_step: the smallest element step, reduced in the element loop.
double Solver::stable_time_step(double element_step) const {
    double dt_min = element_step;
    if (has_impactor_ && std::isfinite(contact_.time_step)) {
        // A contact node vibrates on its elements and its penalty spring together:
        // 2 / sqrt(w_e^2 + w_c^2) with w = 2 / dt of each alone.
        dt_min = 1.0 / std::sqrt(1.0 / (dt_min * dt_min) +
                                 1.0 / (contact_.time_step * contact_.time_step));
    }
    for (double dc : {contact_.surface_time_step,
                      backing_plane_ ? backing_plane_->time_step() : std::numeric_limits<double>::infinity()})
        if (std::isfinite(dc)) dt_min = 1.0 / std::sqrt(1.0 / (dt_min * dt_min) + 1.0 / (dc * dc));
    return controls_.time_step_safety * dt_min;
}

void Solver::check_elements(const ElementLoopSummary& loop, double dt_next) const {
    const ElementState& el = elements_;
    const std::string at = " at t = " + message_number(time_ * 1e3) + " ms";
    if (loop.first_inverted >= 0) {
        const auto e = static_cast<std::size_t>(loop.first_inverted);
        bool finite = true;
        for (int k = 0; k < 8; ++k) {
            const auto n = static_cast<std::size_t>(el.connectivity[8 * e + k]);
            finite = finite && std::isfinite(nodes_.x[n] + nodes_.y[n] + nodes_.z[n]);
        }
        if (!finite)
            throw Error("NaN in the nodes of element " + std::to_string(e) + at +
                        ": the run went unstable; lower solver.time_step_safety, raise the "
                        "hourglass coefficient or check the material parameters");
        if (controls_.element != ElementFormulation::OnePoint)
            throw Error(element_location(el, nodes_, e) + " inverted at an integration point (negative "
                        "Jacobian)" + at + ": the padding is distorted further than the "
                        "eight-point (selective_reduced or fully_integrated) element can follow; use a finer mesh, a crushable foam "
                        "with a densification branch, or the one-point element (solver.element)");
        throw Error(element_location(el, nodes_, e) + " inverted (negative Jacobian)" + at +
                    ": the padding is crushed further than the mesh can follow; use a crushable "
                    "foam with a densification branch, a thicker padding, a finer mesh, or a "
                    "larger hourglass coefficient");
    }
    if (!(dt_next >= controls_.min_time_step)) {
        std::size_t worst = 0;
        for (std::size_t e = 1; e < el.time_step.size(); ++e)
            if (el.time_step[e] < el.time_step[worst]) worst = e;
        if (!std::isfinite(dt_next))
            throw Error("NaN time step" + at + " (smallest in " + element_location(el, nodes_, worst) +
                        "): the run went unstable; lower solver.time_step_safety");
        throw Error("time step " + message_number(dt_next) + " s fell below solver.min_time_step " +
                    message_number(controls_.min_time_step) + " s" + at + " in " +
                    element_location(el, nodes_, worst) +
                    ": the element is crushed nearly flat; set solver.mass_scaling_time_step "
                    "(a step to keep, with the added mass reported), use a crushable foam with a "
                    "densification branch, a thicker padding or a coarser mesh through the "
                    "thickness");
    }
}

// Gather: node i sums its corners in ascending order (no atomics), adds its contact force and
// advances v^(n-1/2) -> v^(n+1/2). A fixed dof keeps its velocity.
void Solver::update_velocities(double dt_mid, bool compute_energies) {
    NodeState& nd = nodes_;
    const ElementState& el = elements_;
    const auto nn = static_cast<std::ptrdiff_t>(nd.x.size());
#pragma omp parallel for schedule(static) if (nn > parallel_threshold)
    for (std::ptrdiff_t ii = 0; ii < nn; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        double fx = nd.fcx[i], fy = nd.fcy[i], fz = nd.fcz[i];
        for (auto c = nd.corner_begin[i]; c < nd.corner_begin[i + 1]; ++c) {
            const auto k = static_cast<std::size_t>(nd.corner[static_cast<std::size_t>(c)]);
            fx += el.fx[k];
            fy += el.fy[k];
            fz += el.fz[k];
        }
        const double s = dt_mid * nd.inv_mass[i];
        const std::uint8_t fixed = nd.fixed[i];
        const double vx = nd.vx[i], vy = nd.vy[i], vz = nd.vz[i];
        const double nx = (fixed & fix_x) ? vx : vx + s * fx;
        const double ny = (fixed & fix_y) ? vy : vy + s * fy;
        const double nz = (fixed & fix_z) ? vz : vz + s * fz;
        if (compute_energies) nd.kinetic[i] = 0.5 * nd.mass[i] * (vx * nx + vy * ny + vz * nz);
        nd.vx[i] = nx;
        nd.vy[i] = ny;
        nd.vz[i] = nz;
    }
}

void Solver::update_impactor_velocity(double dt_mid) {
    if (!has_impactor_) return;
    double v_old[3];
    impactor_.kinetic = 0.0;
    for (int d = 0; d < 3; ++d) {
        v_old[d] = impactor_.v[d];
        const bool held = (impactor_shape_.fixed >> d) & 1u;
        const double a = held ? 0.0 : impactor_.force[d] / impactor_.mass;
        impactor_.v[d] += dt_mid * a;
        impactor_.kinetic += 0.5 * impactor_.mass * v_old[d] * impactor_.v[d];
        sample_.position[d] = impactor_.x[d];
        sample_.velocity[d] = 0.5 * (v_old[d] + impactor_.v[d]);
        sample_.acceleration[d] = a;
        sample_.force[d] = held ? 0.0 : impactor_.force[d];
    }
    sample_.bottom = impactor_shape_.shape == ImpactorShape::FlatPlate
                         ? impactor_.x[2]
                         : impactor_.x[2] - impactor_shape_.semi_axes[2];
    sample_.time = time_;
}

// The deformable head's motion at t^n as a rigid body's: mass-weighted mean position, mean of the
// half-step mean velocities, acceleration = total contact force / mass (the element forces of a
// free body sum to zero, so this is also the mass-weighted mean of its nodes' accelerations).
// A serial pass in node order over the head's nodes.
void Solver::sample_deformable_head() {
    if (!head_) return;
    HeadState& head = *head_;
    const HeadSums s = head_sums(nodes_, head);
    head.mass = s.mass;
    for (int d = 0; d < 3; ++d) {
        const bool sym = (head.symmetric >> d) & 1u;
        const double v_new = s.momentum[d] / head.mass;
        sample_.position[d] = sym ? 0.0 : s.moment[d] / head.mass;
        sample_.velocity[d] = sym ? 0.0 : 0.5 * (head.v_prev[d] + v_new);
        sample_.acceleration[d] = sym ? 0.0 : s.force[d] / head.mass;
        sample_.force[d] = sym ? 0.0 : s.force[d];
        head.v_prev[d] = v_new;
    }
    sample_.bottom = s.bottom;
    sample_.time = time_;
}

void Solver::update_positions(double dt_next) {
    NodeState& nd = nodes_;
    const auto nn = static_cast<std::ptrdiff_t>(nd.x.size());
#pragma omp parallel for schedule(static) if (nn > parallel_threshold)
    for (std::ptrdiff_t ii = 0; ii < nn; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        nd.x[i] += dt_next * nd.vx[i];
        nd.y[i] += dt_next * nd.vy[i];
        nd.z[i] += dt_next * nd.vz[i];
    }
    if (has_impactor_)
        for (int d = 0; d < 3; ++d) impactor_.x[d] += dt_next * impactor_.v[d];
}

// Sums in index order: the same bits at any thread count.
void Solver::sum_energies() {
    Energies e;
    for (double k : nodes_.kinetic) e.kinetic += k;
    e.kinetic += impactor_.kinetic;
    const ElementState& el = elements_;
    for (std::size_t i = 0; i < el.internal_energy.size(); ++i) {
        e.internal += el.internal_energy[i];
        e.hourglass += el.hourglass_energy[i];
        e.plastic_work += el.plastic_work[i];
    }
    if (head_)
        for (auto i = static_cast<std::size_t>(head_->first_element); i < static_cast<std::size_t>(head_->end_element); ++i)
            e.head_internal += el.internal_energy[i];
    e.contact = contact_.energy + contact_.surface_energy;
    for (double l : nodes_.scaling_loss) e.mass_scaling += l;
    energies_ = e;
}

void Solver::set_velocity(std::size_t node, int axis, double velocity) {
    std::vector<double>* v[3] = {&nodes_.vx, &nodes_.vy, &nodes_.vz};
    v[axis]->at(node) = velocity;
}

void Solver::step(bool compute_energies) {
    const double dt_strain = dt_;  // dt^(n-1/2): moved x^(n-1) to x^n (0 on the first cycle)
    const ElementLoopSummary loop = compute_element_forces(dt_strain);
    if (loop.mass_grew) apply_added_mass();
    clear_surface_contact_forces();
    compute_contact_forces(compute_energies, dt_strain);
    compute_surface_contact_forces(compute_energies, dt_strain);
    const double dt_next = stable_time_step(loop.min_time_step);
    check_elements(loop, dt_next);
    const double dt_mid = cycles_ == 0 ? 0.5 * dt_next : 0.5 * (dt_strain + dt_next);
    update_velocities(dt_mid, compute_energies);
    update_impactor_velocity(dt_mid);
    sample_deformable_head();
    if (compute_energies) sum_energies();
    update_positions(dt_next);
    time_ += dt_next;
    dt_ = dt_next;
    ++cycles_;
}

}  // namespace crushpad::fe
