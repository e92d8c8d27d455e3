// The Solver's set-up: the state from the Model, reference volumes and lumped masses, the
// node -> corner lists of the gather, the rigid impactor's contact nodes and penalties, the
// node-to-surface passes with the backing plane, and the deformable head.
#include "fe_head/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/assert.hpp"
#include "core/error.hpp"
#include "fe_head/element_forces_selective.hpp"
#include "fe_head/hex8.hpp"
#include "fe_head/solver_internal.hpp"

namespace crushpad::fe {

namespace {

// Node -> corner lists (CSR), ascending corner index: the fixed summation order of the gather.
void node_corners(const std::vector<std::int32_t>& connectivity, std::size_t nodes, NodeState& nd) {
    nd.corner_begin.assign(nodes + 1, 0);
    for (auto n : connectivity) ++nd.corner_begin[static_cast<std::size_t>(n) + 1];
    for (std::size_t i = 0; i < nodes; ++i) nd.corner_begin[i + 1] += nd.corner_begin[i];
    nd.corner.assign(connectivity.size(), 0);
    std::vector<std::int32_t> fill(nd.corner_begin.begin(), nd.corner_begin.end() - 1);
    for (std::size_t c = 0; c < connectivity.size(); ++c)
        nd.corner[static_cast<std::size_t>(fill[static_cast<std::size_t>(connectivity[c])]++)] =
            static_cast<std::int32_t>(c);
}

}  // namespace

void validate(const Model& model) {
    model.controls.validate();
    model.contact.validate();
    for (std::size_t i = 0; i < model.materials.size(); ++i)
        validate(model.materials[i], "materials[" + std::to_string(i + 1) + "].");
}

Solver::Solver(const Model& model) : controls_(model.controls), contact_controls_(model.contact) {
    // Checked where the model was made (validate(HeadImpactSpec), or validate(Model) by a caller
    // that builds one by hand); here only asserted.
    CRUSHPAD_ASSERT_NO_THROW(validate(model));
    for (const Material& m : model.materials) materials_.push_back(compile(m));
    const Mesh& mesh = model.mesh;
    const std::size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
    for (std::size_t e = 0; e < ne; ++e) {
        const auto m = mesh.element_material[e];
        if (m < 0 || static_cast<std::size_t>(m) >= materials_.size())
            throw Error("element " + std::to_string(e) + " names material " + std::to_string(m) +
                        " but the model has " + std::to_string(materials_.size()));
    }

    NodeState& nd = nodes_;
    nd.x = mesh.x;
    nd.y = mesh.y;
    nd.z = mesh.z;
    auto init_v = [nn](const std::vector<double>& v0) {
        return v0.empty() ? std::vector<double>(nn, 0.0) : v0;
    };
    nd.vx = init_v(model.vx0);
    nd.vy = init_v(model.vy0);
    nd.vz = init_v(model.vz0);
    nd.fcx.assign(nn, 0.0);
    nd.fcy.assign(nn, 0.0);
    nd.fcz.assign(nn, 0.0);
    nd.mass.assign(nn, 0.0);
    nd.kinetic.assign(nn, 0.0);
    nd.fixed = model.fixed.empty() ? std::vector<std::uint8_t>(nn, 0) : model.fixed;

    ElementState& el = elements_;
    el.connectivity = mesh.connectivity;
    el.material = mesh.element_material;
    for (auto* a : {&el.sxx, &el.syy, &el.szz, &el.sxy, &el.syz, &el.szx, &el.plastic_strain,
                    &el.volume0, &el.volume, &el.internal_energy, &el.hourglass_energy,
                    &el.plastic_work, &el.time_step})
        a->assign(ne, 0.0);
    el.hourglass.assign(12 * ne, 0.0);
    el.fx.assign(8 * ne, 0.0);
    el.fy.assign(8 * ne, 0.0);
    el.fz.assign(8 * ne, 0.0);

    // Reference volumes and lumped masses (an eighth of each element to each corner).
    const bool selective = controls_.element != ElementFormulation::OnePoint;  // 8 points per element
    if (selective) points_ = selective_reduced_points(ne);
    std::vector<double> modulus_over_volume(ne);
    for (std::size_t e = 0; e < ne; ++e) {
        double x[8], y[8], z[8], b[3][8], vol;
        for (int k = 0; k < 8; ++k) {
            const auto n = static_cast<std::size_t>(el.connectivity[8 * e + k]);
            x[k] = nd.x[n];
            y[k] = nd.y[n];
            z[k] = nd.z[n];
        }
        const double det = hex8::centre_gradient(x, y, z, b, vol);
        if (selective) vol = selective_reduced_volume(x, y, z);  // 0 if inverted at a point
        if (!(det > 0.0 && vol > 0.0))
            throw Error("the mesh's " + element_location(el, nd, e) +
                        " is inverted or degenerate (Jacobian <= 0): check the node order "
                        "(hex8.hpp) and the block dimensions");
        el.volume0[e] = vol;
        el.volume[e] = vol;
        const MaterialModel& m = materials_[static_cast<std::size_t>(el.material[e])];
        for (int k = 0; k < 8; ++k)
            nd.mass[static_cast<std::size_t>(el.connectivity[8 * e + k])] += m.rho0 * vol / 8.0;
        modulus_over_volume[e] = m.constrained / vol;
    }
    nd.inv_mass.resize(nn);
    for (std::size_t i = 0; i < nn; ++i) nd.inv_mass[i] = nd.mass[i] > 0.0 ? 1.0 / nd.mass[i] : 0.0;
    nd.mass0 = nd.mass;
    if (controls_.mass_scaling_time_step > 0.0) {
        el.added_mass.assign(ne, 0.0);
        nd.scaling_loss.assign(nn, 0.0);
    }
    node_corners(el.connectivity, nn, nd);

    setup_impactor_contact(model, modulus_over_volume);
    setup_surface_contacts(model, modulus_over_volume);
    if (model.deformable_head) setup_deformable_head(*model.deformable_head);
}

// Contact nodes: tributary area A from the contact faces; penalty k = s (M / V) A a with M / V
// of the stiffest element under the node and a the largest face around it, i.e. the element's
// stiffness per unit area M / l times the node's area. A uniform gap then gives a uniform
// pressure: with A^2 an edge node of a flat face would carry half the pressure of an interior
// one, and the uneven load drives hourglass modes under a flat impactor.
void Solver::setup_impactor_contact(const Model& model, const std::vector<double>& modulus_over_volume) {
    if (!model.impactor) return;
    NodeState& nd = nodes_;
    const std::size_t nn = nd.x.size();
    has_impactor_ = true;
    impactor_shape_ = *model.impactor;
    impactor_.mass = impactor_shape_.mass;
    for (int i = 0; i < 3; ++i) {
        impactor_.x[i] = impactor_shape_.position[i];
        impactor_.v[i] = impactor_shape_.velocity[i];
    }
    std::vector<double> area(nn, 0.0), largest_face(nn, 0.0);
    for (const Face& f : model.contact_faces) {
        const double a = face_area(nd, f);
        for (int k = 0; k < 4; ++k) {
            const auto p = static_cast<std::size_t>(f[static_cast<std::size_t>(k)]);
            area[p] += a / 4.0;
            largest_face[p] = std::max(largest_face[p], a);
        }
    }
    ContactState& ct = contact_;
    double k_sum = 0.0;
    for (std::size_t i = 0; i < nn; ++i) {
        if (area[i] <= 0.0) continue;
        double mv = 0.0;
        for (auto c = nd.corner_begin[i]; c < nd.corner_begin[i + 1]; ++c)
            mv = std::max(mv, modulus_over_volume[static_cast<std::size_t>(nd.corner[static_cast<std::size_t>(c)] / 8)]);
        const double k = contact_controls_.penalty_scale * mv * area[i] * largest_face[i];
        ct.node.push_back(static_cast<std::int32_t>(i));
        ct.stiffness.push_back(k);
        k_sum += k;
        ct.time_step = std::min(ct.time_step, 2.0 * std::sqrt(nd.mass[i] / k));
    }
    if (k_sum > 0.0) ct.time_step = std::min(ct.time_step, 2.0 * std::sqrt(impactor_.mass / k_sum));
    if (!std::isnan(model.backing_z)) {
        // Bottoming out: the head meets the backing about as stiffly as the whole face, whose
        // stiffness already bounds the impactor's step above.
        ct.has_backing = true;
        ct.backing_z = model.backing_z;
        ct.backing_stiffness = k_sum;
    }
    sample_.bottom = impactor_shape_.shape == ImpactorShape::FlatPlate
                         ? impactor_.x[2]
                         : impactor_.x[2] - impactor_shape_.semi_axes[2];
    for (int d = 0; d < 3; ++d) {
        sample_.position[d] = impactor_.x[d];
        sample_.velocity[d] = impactor_.v[d];
    }
}

// Node-to-surface passes and the backing plane, and their stable step.
void Solver::setup_surface_contacts(const Model& model, const std::vector<double>& modulus_over_volume) {
    NodeState& nd = nodes_;
    ContactState& ct = contact_;
    const double scale = contact_controls_.penalty_scale;
    double inv_dt2 = 0.0;  // the passes' springs act on the same nodes together: 1/dt^2 add up
    auto add_pass = [&](const std::vector<Face>& slaves, const std::vector<Face>& masters) {
        if (slaves.empty() || masters.empty()) return;
        surface_passes_.emplace_back(penalty_surface(nd, elements_.connectivity, slaves, modulus_over_volume),
                                     penalty_surface(nd, elements_.connectivity, masters, modulus_over_volume),
                                     scale, contact_controls_.friction);
        const double dt = surface_passes_.back().time_step(nd);
        if (std::isfinite(dt)) inv_dt2 += 1.0 / (dt * dt);
    };
    for (const SurfaceContact& sc : model.surface_contacts) {
        add_pass(sc.a, sc.b);
        if (sc.two_pass) add_pass(sc.b, sc.a);
    }
    ct.surface_time_step = inv_dt2 > 0.0 ? 1.0 / std::sqrt(inv_dt2) : std::numeric_limits<double>::infinity();
    if (!std::isnan(model.backing_z) && !model.backing_faces.empty())
        backing_plane_.emplace(penalty_surface(nd, elements_.connectivity, model.backing_faces, modulus_over_volume),
                               model.backing_z, scale, nd);
    auto& touched = ct.surface_force_nodes;
    for (const auto& pass : surface_passes_)
        touched.insert(touched.end(), pass.touched_nodes().begin(), pass.touched_nodes().end());
    if (backing_plane_) touched.insert(touched.end(), backing_plane_->nodes().begin(), backing_plane_->nodes().end());
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
}

// The deformable head's ranges, mass and initial mean motion.
void Solver::setup_deformable_head(const DeformableHead& h) {
    const NodeState& nd = nodes_;
    if (h.first_node < 0 || h.end_node > static_cast<std::int32_t>(nd.x.size()) || h.first_node >= h.end_node ||
        h.first_element < 0 || h.end_element > static_cast<std::int32_t>(elements_.material.size()) ||
        h.first_element > h.end_element)
        throw Error("the deformable head's node range [" + std::to_string(h.first_node) + ", " +
                    std::to_string(h.end_node) + ") or element range [" + std::to_string(h.first_element) + ", " +
                    std::to_string(h.end_element) + ") is not inside the mesh");
    HeadState& head = head_.emplace();
    head.first_node = h.first_node;
    head.end_node = h.end_node;
    head.first_element = h.first_element;
    head.end_element = h.end_element;
    head.symmetric = h.symmetric;
    const HeadSums sums = head_sums(nd, head);
    head.mass = sums.mass;
    for (int d = 0; d < 3; ++d) {
        const bool sym = (h.symmetric >> d) & 1u;
        head.v_prev[d] = sums.momentum[d] / head.mass;
        sample_.position[d] = sym ? 0.0 : sums.moment[d] / head.mass;
        sample_.velocity[d] = sym ? 0.0 : head.v_prev[d];
    }
    sample_.bottom = sums.bottom;
}

}  // namespace crushpad::fe
