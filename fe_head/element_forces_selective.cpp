#include "fe_head/element_forces_selective.hpp"

#include <algorithm>
#include <cmath>

#include "fe_head/hex8_selective.hpp"

namespace crushpad::fe {

namespace {

// As in solver.cpp: below this many elements the loop runs on one thread (forking costs more).
constexpr std::ptrdiff_t parallel_threshold = 2048;

}  // namespace

double selective_reduced_volume(const double x[8], const double y[8], const double z[8]) {
    double b[hex8_sr::points][3][8], w[hex8_sr::points];
    if (!(hex8_sr::gauss_gradients(x, y, z, b, w) > 0.0)) return 0.0;
    double v = 0.0;
    for (double wg : w) v += wg;
    return v;
}

PointState selective_reduced_points(std::size_t elements) {
    PointState p;
    for (auto* a : {&p.sxx, &p.syy, &p.szz, &p.sxy, &p.syz, &p.szx, &p.plastic_strain})
        a->assign(hex8_sr::points * elements, 0.0);
    return p;
}

void selective_reduced_element_forces(const SolverControls& controls,
                                      const MaterialModel* materials, const NodeState& nd,
                                      double dt_strain, ElementState& el, PointState& pt,
                                      const ScaleElementMass& scale_mass) {
    constexpr int np = hex8_sr::points;
    const auto ne = static_cast<std::ptrdiff_t>(el.material.size());
    const double c0 = controls.bulk_viscosity_quadratic;
    const double c1 = controls.bulk_viscosity_linear;
    const double dt_scaled = controls.mass_scaling_time_step;
    const double safety = controls.time_step_safety;

#pragma omp parallel for schedule(static) if (ne > parallel_threshold)
    for (std::ptrdiff_t ei = 0; ei < ne; ++ei) {
        const auto e = static_cast<std::size_t>(ei);
        const std::int32_t* conn = &el.connectivity[8 * e];
        double x[8], y[8], z[8], vx[8], vy[8], vz[8];
        for (int k = 0; k < 8; ++k) {
            const auto n = static_cast<std::size_t>(conn[k]);
            x[k] = nd.x[n]; y[k] = nd.y[n]; z[k] = nd.z[n];
            vx[k] = nd.vx[n]; vy[k] = nd.vy[n]; vz[k] = nd.vz[n];
        }
        double b[np][3][8], w[np], bbar[3][8];
        if (!(hex8_sr::gauss_gradients(x, y, z, b, w) > 0.0)) {  // reported after the loop
            el.inverted[e] = 1;
            el.time_step[e] = 0.0;
            continue;
        }
        const double vol = hex8_sr::mean_dilatation_gradient(b, w, bbar);
        el.volume[e] = vol;
        const double trd = hex8_sr::mean_dilatation_rate(vx, vy, vz, bbar);

        const MaterialModel& m = materials[el.material[e]];
        const double rho = m.rho0 * el.volume0[e] / vol;
        double modulus = m.constrained;
        // The crushable foam's volumetric strain is the element's: one volume, all 8 points.
        const double ev = 1.0 - vol / el.volume0[e];
        if (m.kind == MaterialKind::CrushableFoam) {
            double y_stress, slope;
            foam_yield(m, ev, y_stress, slope);
            modulus = std::max(modulus, slope);
        }

        double s[np][6];
        double power = 0.0, work_plastic = 0.0, eps_mean = 0.0;  // volume-weighted sums
        double s_mean[6] = {0, 0, 0, 0, 0, 0};
        for (int g = 0; g < np; ++g) {
            const std::size_t p = np * e + static_cast<std::size_t>(g);
            double l[3][3], d[6];
            hex8::velocity_gradient(vx, vy, vz, b[g], l);
            hex8_sr::bbar_rate_of_deformation(l, trd, d);
            double* sg = s[g];
            sg[0] = pt.sxx[p]; sg[1] = pt.syy[p]; sg[2] = pt.szz[p];
            sg[3] = pt.sxy[p]; sg[4] = pt.syz[p]; sg[5] = pt.szx[p];
            hex8::jaumann_rotate(l, dt_strain, sg);
            const double s_old[6] = {sg[0], sg[1], sg[2], sg[3], sg[4], sg[5]};
            double de[6];
            for (int k = 0; k < 6; ++k) de[k] = d[k] * dt_strain;
            add_elastic_increment(m, de, sg);
            double wp = 0.0;
            switch (m.kind) {
                case MaterialKind::J2Plastic: wp = j2_return(m, sg, pt.plastic_strain[p]); break;
                case MaterialKind::CrushableFoam:
                    if (foam_limit(m, ev, sg)) wp = plastic_work(m, s_old, sg, de);
                    break;
                default: break;
            }
            pt.sxx[p] = sg[0]; pt.syy[p] = sg[1]; pt.szz[p] = sg[2];
            pt.sxy[p] = sg[3]; pt.syz[p] = sg[4]; pt.szx[p] = sg[5];
            double pw = 0.0;  // sigma_mid : de
            for (int k = 0; k < 3; ++k) pw += 0.5 * (s_old[k] + sg[k]) * de[k];
            for (int k = 3; k < 6; ++k) pw += (s_old[k] + sg[k]) * de[k];
            power += w[g] * pw;
            work_plastic += w[g] * wp;
            eps_mean += w[g] * pt.plastic_strain[p];
            for (int k = 0; k < 6; ++k) s_mean[k] += w[g] * sg[k];
        }
        el.sxx[e] = s_mean[0] / vol; el.syy[e] = s_mean[1] / vol; el.szz[e] = s_mean[2] / vol;
        el.sxy[e] = s_mean[3] / vol; el.syz[e] = s_mean[4] / vol; el.szx[e] = s_mean[5] / vol;
        el.plastic_strain[e] = eps_mean / vol;

        // Bulk viscosity (compression only) and the stable step l / (Q + sqrt(Q^2 + c^2)), the
        // one-point element's rule: with the volumetric part at one point the element's highest
        // frequency stays that of the dilatational mode (test_selective_reduced.cpp checks it).
        const double lch = vol / std::sqrt(hex8::max_face_area_squared(x, y, z));
        const double c = std::sqrt(modulus / rho);
        double qv = 0.0, qs = 0.0;
        if (trd < 0.0) {
            qs = c1 * c + c0 * lch * (-trd);
            qv = rho * lch * qs * (-trd);
        }
        el.time_step[e] = lch / (qs + std::sqrt(qs * qs + c * c));
        if (dt_scaled > 0.0 && safety * el.time_step[e] < dt_scaled)
            scale_mass(e, rho, modulus, lch, trd < 0.0 ? c1 : 0.0,
                       trd < 0.0 ? c0 * lch * (-trd) : 0.0);
        el.internal_energy[e] += power - vol * qv * trd * dt_strain;
        el.plastic_work[e] += work_plastic;

        double fx[8], fy[8], fz[8];
        hex8_sr::stress_forces(s, w, b, bbar, vol, qv, fx, fy, fz);
        for (int k = 0; k < 8; ++k) {
            el.fx[8 * e + k] = fx[k];
            el.fy[8 * e + k] = fy[k];
            el.fz[8 * e + k] = fz[k];
        }
    }
}

}  // namespace crushpad::fe
