#include "fe_head/element_forces_selective.hpp"

#include <cmath>

#include "fe_head/hex8_selective.hpp"
#include "fe_head/stable_step.hpp"

namespace crushpad::fe {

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

namespace {

// The eight-point loop of both elements: MeanDilatation (B-bar) replaces every point's volumetric
// rate by the element's mean and integrates the pressure as the element's mean; without it each
// point keeps its own (C3D8).
template <bool MeanDilatation>
ElementLoopSummary eight_point_element_forces(const SolverControls& controls, const MaterialModel* materials,
                                              const NodeState& nd, double dt_strain, ElementState& el,
                                              PointState& pt) {
    constexpr int np = hex8_sr::points;
    const StepControls step = StepControls::of(controls);
    return element_loop(nd, el, [&](std::size_t e, const double x[8], const double y[8],
                                    const double z[8], const double vx[8], const double vy[8],
                                    const double vz[8]) {
        double b[np][3][8], w[np], bbar[3][8];
        if (!(hex8_sr::gauss_gradients(x, y, z, b, w) > 0.0)) return inverted_element();
        const double vol = hex8_sr::mean_dilatation_gradient(b, w, bbar);
        el.volume[e] = vol;
        const double trd = hex8_sr::mean_dilatation_rate(vx, vy, vz, bbar);

        const MaterialModel& m = materials[el.material[e]];
        const double rho = m.rho0 * el.volume0[e] / vol;
        // The crushable foam's volumetric strain is the element's: one volume, all 8 points.
        const double ev = 1.0 - vol / el.volume0[e];
        const double modulus = wave_modulus(m, ev);

        double s[np][6];
        double power = 0.0, work_plastic = 0.0, eps_mean = 0.0;  // volume-weighted sums
        double s_mean[6] = {0, 0, 0, 0, 0, 0};
        for (int g = 0; g < np; ++g) {
            const std::size_t p = np * e + static_cast<std::size_t>(g);
            double l[3][3], d[6];
            hex8::velocity_gradient(vx, vy, vz, b[g], l);
            // Without B-bar the point's own trace stays (the shift below is then zero).
            hex8_sr::bbar_rate_of_deformation(l, MeanDilatation ? trd : l[0][0] + l[1][1] + l[2][2], d);
            double* sg = s[g];
            sg[0] = pt.sxx[p]; sg[1] = pt.syy[p]; sg[2] = pt.szz[p];
            sg[3] = pt.sxy[p]; sg[4] = pt.syz[p]; sg[5] = pt.szx[p];
            hex8::jaumann_rotate(l, dt_strain, sg);
            double de[6];
            for (int k = 0; k < 6; ++k) de[k] = d[k] * dt_strain;
            const PointWork pw = update_material_point(m, de, ev, sg, pt.plastic_strain[p]);
            pt.sxx[p] = sg[0]; pt.syy[p] = sg[1]; pt.szz[p] = sg[2];
            pt.sxy[p] = sg[3]; pt.syz[p] = sg[4]; pt.szx[p] = sg[5];
            power += w[g] * pw.power;
            work_plastic += w[g] * pw.plastic;
            eps_mean += w[g] * pt.plastic_strain[p];
            for (int k = 0; k < 6; ++k) s_mean[k] += w[g] * sg[k];
        }
        el.sxx[e] = s_mean[0] / vol; el.syy[e] = s_mean[1] / vol; el.szz[e] = s_mean[2] / vol;
        el.sxy[e] = s_mean[3] / vol; el.syz[e] = s_mean[4] / vol; el.szx[e] = s_mean[5] / vol;
        el.plastic_strain[e] = eps_mean / vol;

        // The frequency bound of stable_step.hpp: for B-bar the mean-dilatation volumetric term,
        // without it the points' lambda terms volume-averaged; the eight points' deviatoric terms
        // volume-averaged (test_selective_reduced.cpp, test_fully_integrated.cpp).
        const double lch = vol / std::sqrt(hex8::max_face_area_squared(x, y, z));
        double deviatoric = 0.0, point_gns = 0.0;
        for (int g = 0; g < np; ++g) {
            deviatoric += w[g] * gradient_outer_max_eigenvalue(b[g]);
            if (!MeanDilatation) point_gns += w[g] * hex8::gradient_norm_squared(b[g]);
        }
        const double volumetric = MeanDilatation
                                      ? (modulus - 4.0 * m.mu / 3.0) * hex8::gradient_norm_squared(bbar)
                                      : (modulus - 2.0 * m.mu) * point_gns / vol;
        const double ls = stable_length(modulus, volumetric, 2.0 * m.mu * deviatoric / vol, 0.0);
        const ElementStep st = viscosity_and_step(step, lch, ls, modulus, rho, rho * vol, trd, added_mass_of(el, e));
        el.internal_energy[e] += power - vol * st.qv * trd * dt_strain;
        el.plastic_work[e] += work_plastic;

        double fx[8], fy[8], fz[8];
        if (MeanDilatation)
            hex8_sr::stress_forces(s, w, b, bbar, vol, st.qv, fx, fy, fz);
        else
            hex8_sr::full_stress_forces(s, w, b, st.qv, fx, fy, fz);
        store_corner_forces(el, e, fx, fy, fz);
        return ElementOutcome{st.time_step, false, st.mass_grew};
    });
}

}  // namespace

ElementLoopSummary selective_reduced_element_forces(const SolverControls& controls, const MaterialModel* materials,
                                                    const NodeState& nd, double dt_strain, ElementState& el,
                                                    PointState& pt) {
    return eight_point_element_forces<true>(controls, materials, nd, dt_strain, el, pt);
}

ElementLoopSummary fully_integrated_element_forces(const SolverControls& controls, const MaterialModel* materials,
                                                   const NodeState& nd, double dt_strain, ElementState& el,
                                                   PointState& pt) {
    return eight_point_element_forces<false>(controls, materials, nd, dt_strain, el, pt);
}

}  // namespace crushpad::fe
