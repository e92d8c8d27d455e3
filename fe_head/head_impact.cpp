// The head-impact model: mesh and constraints from a HeadImpactSpec, the run, and its outputs.
#include "fe_head/head_impact.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include <omp.h>

#include "core/assert.hpp"
#include "core/cfc_filter.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "fe_head/hex8.hpp"
#include "fe_head/run_quality.hpp"
#include "fe_head/solver.hpp"
#include "fe_head/sphere_mesh.hpp"
#include "fe_head/thread_tuner.hpp"

namespace crushpad::fe {

namespace {

int count_for(int given, double length, double size) {
    return given > 0 ? given
                     : std::max(1, static_cast<int>(std::lround(std::ceil(length / size - 1e-9))));
}

// Grid line from a to b with n elements, graded toward the impact coordinate c (a <= c < b).
std::vector<double> line_toward(double a, double c, double b, int n, double grading) {
    if (c <= a) return graded_line(a, b, n, grading, true);
    const int left = std::clamp(static_cast<int>(std::lround(n * (c - a) / (b - a))), 1,
                                std::max(1, n - 1));
    const int right = std::max(1, n - left);
    std::vector<double> coords = graded_line(a, c, left, grading, false);
    const std::vector<double> r = graded_line(c, b, right, grading, true);
    coords.insert(coords.end(), r.begin() + 1, r.end());
    return coords;
}

double thickness_of(const PaddingSpec& p) {
    double t = 0.0;
    for (const auto& layer : p.layers) t += layer.thickness;
    return t;
}

std::string num(double v, int precision = 3) {
    std::ostringstream out;
    out.precision(precision);
    out << v;
    return out.str();
}

struct Sample {
    double t = 0.0;
    double x[3] = {0, 0, 0}, v[3] = {0, 0, 0}, f[3] = {0, 0, 0};
    double bottom = 0.0;  // z of the head's lowest point
};

Sample interpolate(const Sample& a, const Sample& b, double t) {
    Sample s;
    s.t = t;
    const double w = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
    for (int d = 0; d < 3; ++d) {
        s.x[d] = a.x[d] + w * (b.x[d] - a.x[d]);
        s.v[d] = a.v[d] + w * (b.v[d] - a.v[d]);
        s.f[d] = a.f[d] + w * (b.f[d] - a.f[d]);
    }
    s.bottom = a.bottom + w * (b.bottom - a.bottom);
    return s;
}

// The rigid headform resting on the face at the impact point.
RigidImpactor rigid_impactor(const HeadformSpec& h, bool quarter, double thickness) {
    RigidImpactor imp;
    imp.mass = quarter ? 0.25 * h.mass : h.mass;
    imp.velocity = h.velocity;
    switch (h.kind) {
        case HeadformKind::RigidSphere:
            imp.shape = ImpactorShape::Sphere;
            imp.semi_axes = {h.radius, h.radius, h.radius};
            break;
        case HeadformKind::RigidEllipsoid:
            imp.shape = ImpactorShape::Ellipsoid;
            imp.semi_axes = h.semi_axes;
            break;
        case HeadformKind::FlatPlate: imp.shape = ImpactorShape::FlatPlate; break;
        case HeadformKind::DeformableSphere: break;  // not rigid: add_deformable_head
    }
    const double lift = h.kind == HeadformKind::FlatPlate ? 0.0 : imp.semi_axes[2];
    imp.position = {h.impact_point[0], h.impact_point[1], thickness + lift};
    if (quarter) imp.fixed = fix_x | fix_y;
    return imp;
}

// The deformable head: a meshed ball resting on the face at the impact point, appended to the
// padding's mesh, its density set so that it weighs the (modelled part of the) head mass, in
// two-pass node-to-surface contact with the impact face and in contact with the backing plane.
void add_deformable_head(const HeadImpactSpec& spec, double thickness, Model& model) {
    const HeadformSpec& h = spec.headform;
    const bool quarter = spec.padding.quarter_symmetry;
    SphereMesh ball = sphere_mesh(h.radius, h.elements_radius, quarter);
    Mesh& mesh = model.mesh;
    const auto node0 = static_cast<std::int32_t>(mesh.num_nodes());
    const auto elem0 = static_cast<std::int32_t>(mesh.num_elements());
    const auto material = static_cast<std::int32_t>(model.materials.size());
    const double centre[3] = {h.impact_point[0], h.impact_point[1], thickness + h.radius};
    const std::size_t nn = ball.mesh.num_nodes();
    model.vx0.assign(mesh.num_nodes(), 0.0);
    model.vy0.assign(mesh.num_nodes(), 0.0);
    model.vz0.assign(mesh.num_nodes(), 0.0);
    for (std::size_t i = 0; i < nn; ++i) {
        mesh.x.push_back(centre[0] + ball.mesh.x[i]);
        mesh.y.push_back(centre[1] + ball.mesh.y[i]);
        mesh.z.push_back(centre[2] + ball.mesh.z[i]);
        std::uint8_t f = 0;
        if (quarter && ball.mesh.x[i] == 0.0) f |= fix_x;  // exactly 0: sphere_mesh.hpp
        if (quarter && ball.mesh.y[i] == 0.0) f |= fix_y;
        model.fixed.push_back(f);
        model.vx0.push_back(h.velocity[0]);
        model.vy0.push_back(h.velocity[1]);
        model.vz0.push_back(h.velocity[2]);
    }
    double volume = 0.0;  // as the solver lumps the mass: 8 det J at the centre of each element
    for (std::size_t e = 0; e < ball.mesh.num_elements(); ++e) {
        double x[8], y[8], z[8], b[3][8], v;
        for (int k = 0; k < 8; ++k) {
            const auto n = static_cast<std::size_t>(ball.mesh.connectivity[8 * e + static_cast<std::size_t>(k)]);
            x[k] = ball.mesh.x[n];
            y[k] = ball.mesh.y[n];
            z[k] = ball.mesh.z[n];
        }
        hex8::centre_gradient(x, y, z, b, v);
        volume += v;
        mesh.element_material.push_back(material);
    }
    for (auto n : ball.mesh.connectivity) mesh.connectivity.push_back(node0 + n);
    Material head = h.material;
    head.density = (quarter ? 0.25 * h.mass : h.mass) / volume;
    model.materials.push_back(head);

    std::vector<Face> surface;
    for (const auto& f : ball.surface_faces) surface.push_back({node0 + f[0], node0 + f[1], node0 + f[2], node0 + f[3]});
    // One pass, the padding's nodes against the head's faces: the padding is the finer and softer
    // surface (10-12 mm elements against head faces of pi R / (2 n), 20 mm for the defaults), the
    // head the convex master, as the rigid headform's contact is. The second pass (head nodes
    // against the crater the head leaves in the padding) was tried: across the crater's concave
    // edges the closest face switches with a jump in the gap, and on a crushable foam it made
    // 5% of the impact energy (tests/fe_head/test_deformable_head.cpp keeps the one-pass figure).
    model.surface_contacts.push_back({model.contact_faces, surface, false});
    if (spec.padding.rigid_backing) model.backing_faces = surface;
    DeformableHead body;
    body.first_node = node0;
    body.end_node = static_cast<std::int32_t>(mesh.num_nodes());
    body.first_element = elem0;
    body.end_element = static_cast<std::int32_t>(mesh.num_elements());
    body.symmetric = quarter ? fix_x | fix_y : 0;
    model.deformable_head = body;
}

}  // namespace

Model build_head_impact_model(const HeadImpactSpec& spec) {
    const PaddingSpec& p = spec.padding;
    const HeadformSpec& h = spec.headform;
    const bool quarter = p.quarter_symmetry;
    const int nx_full = count_for(p.elements_length, p.length, p.element_size);
    const int ny_full = count_for(p.elements_width, p.width, p.element_size);
    std::vector<double> xs, ys;
    if (quarter) {
        xs = graded_line(0.0, 0.5 * p.length, std::max(1, (nx_full + 1) / 2), p.grading, true);
        ys = graded_line(0.0, 0.5 * p.width, std::max(1, (ny_full + 1) / 2), p.grading, true);
    } else {
        xs = line_toward(-0.5 * p.length, h.impact_point[0], 0.5 * p.length, nx_full, p.grading);
        ys = line_toward(-0.5 * p.width, h.impact_point[1], 0.5 * p.width, ny_full, p.grading);
    }
    std::vector<double> zs{0.0};
    std::vector<std::int32_t> layer_of_cell;
    Model model;
    for (std::size_t l = 0; l < p.layers.size(); ++l) {
        const PaddingLayer& layer = p.layers[l];
        const int n = count_for(layer.elements, layer.thickness, p.element_size);
        const double z0 = zs.back();
        for (int k = 1; k <= n; ++k) {
            zs.push_back(z0 + layer.thickness * k / n);
            layer_of_cell.push_back(static_cast<std::int32_t>(l));
        }
        model.materials.push_back(layer.material);
    }
    model.mesh = structured_block(xs, ys, zs, layer_of_cell);

    const std::size_t nx1 = xs.size(), ny1 = ys.size(), nz1 = zs.size();
    model.fixed.assign(model.mesh.num_nodes(), 0);
    for (std::size_t k = 0; k < nz1; ++k)
        for (std::size_t j = 0; j < ny1; ++j)
            for (std::size_t i = 0; i < nx1; ++i) {
                std::uint8_t f = 0;
                if (k == 0 && p.rigid_backing) f |= fix_all;
                const bool x_edge = i == nx1 - 1 || (!quarter && i == 0);
                const bool y_edge = j == ny1 - 1 || (!quarter && j == 0);
                if (p.edges == EdgeCondition::Fixed && (x_edge || y_edge)) f |= fix_all;
                if (quarter && i == 0) f |= fix_x;
                if (quarter && j == 0) f |= fix_y;
                model.fixed[i + nx1 * (j + ny1 * k)] = f;
            }

    const std::size_t nx = nx1 - 1, ny = ny1 - 1, nz = nz1 - 1;
    for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < nx; ++i) {
            const std::size_t e = i + nx * (j + ny * (nz - 1));
            const auto* c = &model.mesh.connectivity[8 * e];
            model.contact_faces.push_back({c[4], c[5], c[6], c[7]});
        }

    const double thickness = zs.back();
    if (p.rigid_backing) model.backing_z = 0.0;
    if (h.kind == HeadformKind::DeformableSphere) {
        add_deformable_head(spec, thickness, model);
    } else {
        model.impactor = rigid_impactor(h, quarter, thickness);
    }

    model.controls = spec.solver;
    model.contact = spec.contact;
    return model;
}

HeadImpactResult run_head_impact(const HeadImpactSpec& spec) {
    validate(spec);
    return run_validated_head_impact(spec);
}

HeadImpactResult run_validated_head_impact(const HeadImpactSpec& spec) {
    CRUSHPAD_ASSERT_NO_THROW(validate(spec));
    const auto wall_start = std::chrono::steady_clock::now();
    const Model model = build_head_impact_model(spec);
    Solver solver(model);
    const double sym = spec.padding.quarter_symmetry ? 4.0 : 1.0;
    const double thickness = thickness_of(spec.padding);
    const double dt_out = 1.0 / spec.output.rate;
    const auto& h = spec.headform;
    const double v0_abs = std::sqrt(h.velocity[0] * h.velocity[0] + h.velocity[1] * h.velocity[1] +
                                    h.velocity[2] * h.velocity[2]);

    // The face node nearest the impact point, for the permanent set.
    std::size_t face_node = 0;
    {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& f : model.contact_faces)
            for (auto n : f) {
                const auto i = static_cast<std::size_t>(n);
                const double dx = model.mesh.x[i] - h.impact_point[0];
                const double dy = model.mesh.y[i] - h.impact_point[1];
                if (dx * dx + dy * dy < best) {
                    best = dx * dx + dy * dy;
                    face_node = i;
                }
            }
    }

    std::vector<Sample> samples;       // at k dt_out
    std::vector<double> half_v[3];     // head velocity at (k + 1/2) dt_out
    std::vector<double> e_kin, e_int, e_hg, e_con, e_pl, e_ms, e_head, steps;
    auto sample_of = [&](const ImpactorSample& is) {
        Sample out;
        out.t = is.time;
        for (int d = 0; d < 3; ++d) {
            out.x[d] = is.position[d];
            out.v[d] = is.velocity[d];
            out.f[d] = is.force[d] * sym;
        }
        out.bottom = is.bottom;
        return out;
    };
    Sample prev = sample_of(solver.impactor_sample());  // the initial state
    const Sample start = prev;
    double next_sample = 0.0, next_half = 0.5 * dt_out;
    bool touched = false;
    double separated_at = -1.0;
    const double end_time = spec.solver.end_time;

    // Inside a sweep's parallel region the loops run on this thread alone (no nesting).
    ThreadTuner tuner(omp_in_parallel() ? 1 : spec.solver.threads > 0 ? spec.solver.threads : omp_get_max_threads(),
                      spec.solver.adaptive_threads);
    ScopedTeam team;
    while (solver.time() <= end_time) {
        const double tn = solver.time();
        const bool out = tn >= next_sample;
        team.set(tuner.threads());
        solver.step(out);
        tuner.cycle_done();
        // The solver reports 0 for a component the symmetry planes hold: it cancels between the
        // quarters of the full model (ImpactorSample).
        const Sample cur = sample_of(solver.impactor_sample());
        while (next_sample <= cur.t && next_sample <= end_time) {
            samples.push_back(interpolate(prev, cur, next_sample));
            const Energies& e = solver.energies();
            e_kin.push_back(sym * e.kinetic);
            e_int.push_back(sym * e.internal);
            e_hg.push_back(sym * e.hourglass);
            e_con.push_back(sym * e.contact);
            e_pl.push_back(sym * e.plastic_work);
            e_ms.push_back(sym * e.mass_scaling);
            e_head.push_back(sym * e.head_internal);
            steps.push_back(solver.time_step());
            next_sample = static_cast<double>(samples.size()) * dt_out;
        }
        while (next_half <= cur.t) {
            const Sample s = interpolate(prev, cur, next_half);
            for (int d = 0; d < 3; ++d) half_v[d].push_back(s.v[d]);
            next_half = (static_cast<double>(half_v[0].size()) + 0.5) * dt_out;
        }
        prev = cur;
        const double fmag = std::abs(cur.f[0]) + std::abs(cur.f[1]) + std::abs(cur.f[2]);
        const double v_along = cur.v[0] * h.velocity[0] + cur.v[1] * h.velocity[1] + cur.v[2] * h.velocity[2];
        if (fmag > 0.0) {
            touched = true;
            separated_at = -1.0;
        } else if (touched && v_along < 0.0) {
            // The separation is recorded whether or not the run stops after it.
            if (separated_at < 0.0) separated_at = cur.t;
            if (spec.stop_after_separation > 0.0 && cur.t - separated_at >= spec.stop_after_separation) break;
        }
    }

    HeadImpactResult r;
    const std::size_t n = std::min(samples.size(), half_v[0].size());
    if (n < 3)
        throw Error("solver.end_time: the run produced " + std::to_string(n) +
                    " output samples; at least 3 are needed: raise end_time or output.rate");
    auto series = [&](const char* name, const char* unit, auto value) {
        std::vector<double> y(n);
        for (std::size_t k = 0; k < n; ++k) y[k] = value(k);
        return core::TimeSeries::uniform(name, unit, 0.0, dt_out, std::move(y));
    };
    const double g = core::standard_gravity;
    r.head_dx = series("head_dx", "m", [&](std::size_t k) { return samples[k].x[0] - start.x[0]; });
    r.head_dy = series("head_dy", "m", [&](std::size_t k) { return samples[k].x[1] - start.x[1]; });
    r.head_dz = series("head_dz", "m", [&](std::size_t k) { return samples[k].x[2] - start.x[2]; });
    r.head_vx = series("head_vx", "m/s", [&](std::size_t k) { return samples[k].v[0]; });
    r.head_vy = series("head_vy", "m/s", [&](std::size_t k) { return samples[k].v[1]; });
    r.head_vz = series("head_vz", "m/s", [&](std::size_t k) { return samples[k].v[2]; });
    r.head_v = core::resultant(r.head_vx, r.head_vy, r.head_vz, "head_v");
    // Mean acceleration over [t_k - dt/2, t_k + dt/2] from the velocity at the half samples.
    core::TimeSeries a[3];
    const char* names[3] = {"head_ax", "head_ay", "head_az"};
    for (int d = 0; d < 3; ++d) {
        a[d] = series(names[d], "g", [&](std::size_t k) {
            const double lo = k == 0 ? start.v[d] : half_v[d][k - 1];
            const double span = k == 0 ? 0.5 * dt_out : dt_out;
            return (half_v[d][k] - lo) / span / g;
        });
    }
    r.head_a_unfiltered = core::resultant(a[0], a[1], a[2], "head_a_unfiltered");
    if (spec.output.cfc > 0.0)
        for (auto& c : a) c = core::cfc_filter(c, spec.output.cfc);
    r.head_ax = a[0];
    r.head_ay = a[1];
    r.head_az = a[2];
    r.head_a = core::resultant(r.head_ax, r.head_ay, r.head_az, "head_a");
    r.contact_force = series("contact_force", "N", [&](std::size_t k) {
        const auto& f = samples[k].f;
        return std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    });
    r.crush = series("crush", "m", [&](std::size_t k) { return std::max(0.0, thickness - samples[k].bottom); });
    r.energy_kinetic = series("energy_kinetic", "J", [&](std::size_t k) { return e_kin[k]; });
    r.energy_internal = series("energy_internal", "J", [&](std::size_t k) { return e_int[k]; });
    r.energy_hourglass = series("energy_hourglass", "J", [&](std::size_t k) { return e_hg[k]; });
    r.energy_contact = series("energy_contact", "J", [&](std::size_t k) { return e_con[k]; });
    r.energy_plastic = series("energy_plastic", "J", [&](std::size_t k) { return e_pl[k]; });
    r.energy_mass_scaling = series("energy_mass_scaling", "J", [&](std::size_t k) { return e_ms[k]; });
    r.energy_head_internal = series("energy_head_internal", "J", [&](std::size_t k) { return e_head[k]; });
    const double e0 = e_kin[0];
    r.energy_error = series("energy_error", "1", [&](std::size_t k) {
        return std::abs(e_kin[k] + e_int[k] + e_hg[k] + e_con[k] + e_ms[k] - e0) / e0;
    });
    r.time_step = series("time_step", "s", [&](std::size_t k) { return steps[k]; });

    r.hic = core::hic(r.head_a);
    r.hic36 = core::hic(r.head_a, 0.036);
    r.hic15 = core::hic(r.head_a, 0.015);
    r.peak_g = r.head_a.max();
    r.max_crush = r.crush.max();
    const Sample& last = samples[n - 1];
    r.rebound_velocity = -(last.v[0] * h.velocity[0] + last.v[1] * h.velocity[1] +
                           last.v[2] * h.velocity[2]) / v0_abs;
    double dv2 = 0.0;
    for (int d = 0; d < 3; ++d) dv2 += (last.v[d] - start.v[d]) * (last.v[d] - start.v[d]);
    r.velocity_change = std::sqrt(dv2);
    r.permanent_set = thickness - solver.nodes().z[face_node];
    r.max_energy_error = r.energy_error.max();
    r.hourglass_share = e_int[n - 1] > 0.0 ? e_hg[n - 1] / e_int[n - 1] : 0.0;
    r.added_mass = sym * solver.added_mass();
    r.cycles = solver.cycles();
    r.threads = tuner.team();
    r.cycles_one_thread = tuner.cycles_single();
    r.end_time = solver.time();
    r.elements = model.mesh.num_elements();
    r.nodes = model.mesh.num_nodes();
    if (model.deformable_head) r.head_density = model.materials.back().density;
    r.force_crush.crush = r.crush.y;
    r.force_crush.force = r.contact_force.y;

    r.bottomed_out = r.max_crush >= 0.9 * thickness;
    if (r.bottomed_out)
        r.warnings.push_back("the head crushed " + num(r.max_crush) + " m of the " +
                             num(thickness) + " m padding (>= 90%): it bottoms out on the "
                             "backing; use a thicker or stiffer padding");
    if (r.hourglass_share > 0.10)
        r.warnings.push_back("hourglass energy is " + num(100 * r.hourglass_share, 2) +
                             "% of the internal energy (> 10%): refine the mesh under the head "
                             "or raise solver.hourglass_coefficient");
    if (r.max_energy_error > 0.05)
        r.warnings.push_back("the energy balance is off by up to " +
                             num(100 * r.max_energy_error, 2) +
                             "% (> 5%): lower solver.time_step_safety or refine the mesh");
    // The added mass rides mostly in the crushed foam under the head, moving with it: beyond a few
    // per cent of the head's mass it changes the head's deceleration.
    if (r.added_mass > 0.02 * h.mass)
        r.warnings.push_back("mass scaling added " + num(r.added_mass) + " kg (" +
                             num(100 * r.added_mass / h.mass, 2) + "% of the head mass, > 2%): "
                             "lower solver.mass_scaling_time_step or coarsen the mesh through the "
                             "thickness");
    if (!touched)
        r.warnings.push_back("the head never touched the padding before the end time");
    else if (separated_at < 0.0)
        r.warnings.push_back("the head was still in contact at the end time " +
                             num(r.end_time) + " s: rebound velocity and permanent set are not "
                             "final; raise solver.end_time");
    r.quality = head_impact_quality(r, spec);
    r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return r;
}

std::vector<const core::TimeSeries*> HeadImpactResult::histories() const {
    return {&head_dx,        &head_dy,         &head_dz,          &head_vx,       &head_vy,
            &head_vz,        &head_v,          &head_ax,          &head_ay,       &head_az,
            &head_a,         &head_a_unfiltered, &contact_force,  &crush,         &energy_kinetic,
            &energy_internal, &energy_hourglass, &energy_contact, &energy_plastic, &energy_mass_scaling,
            &energy_head_internal, &energy_error, &time_step};
}

}  // namespace crushpad::fe
