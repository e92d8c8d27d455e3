#include "fe_head/element_forces_one_point.hpp"

#include <cmath>

#include "fe_head/hex8.hpp"
#include "fe_head/stable_step.hpp"

namespace crushpad::fe {

ElementLoopSummary one_point_element_forces(const SolverControls& controls,
                                            const MaterialModel* materials, const NodeState& nd,
                                            double dt_strain, ElementState& el) {
    const StepControls step = StepControls::of(controls);
    const bool viscous_hg = controls.hourglass_form == HourglassForm::Viscous;
    const double eps_hg = controls.hourglass_coefficient;
    return element_loop(nd, el, [&](std::size_t e, const double x[8], const double y[8],
                                    const double z[8], const double vx[8], const double vy[8],
                                    const double vz[8]) {
        double b[3][8], vol;
        const double det = hex8::centre_gradient(x, y, z, b, vol);
        if (!(det > 0.0)) return inverted_element();  // inverted, degenerate or NaN
        el.volume[e] = vol;
        double l[3][3];
        hex8::velocity_gradient(vx, vy, vz, b, l);
        const double d[6] = {l[0][0], l[1][1], l[2][2], 0.5 * (l[0][1] + l[1][0]),
                             0.5 * (l[1][2] + l[2][1]), 0.5 * (l[2][0] + l[0][2])};
        // Jaumann rate: rotate the committed stress by W dt.
        double s[6] = {el.sxx[e], el.syy[e], el.szz[e], el.sxy[e], el.syz[e], el.szx[e]};
        hex8::jaumann_rotate(l, dt_strain, s);
        double de[6];
        for (int k = 0; k < 6; ++k) de[k] = d[k] * dt_strain;

        const MaterialModel& m = materials[el.material[e]];
        const double rho = m.rho0 * el.volume0[e] / vol;
        const double ev = 1.0 - vol / el.volume0[e];
        const double modulus = wave_modulus(m, ev);
        const PointWork w = update_material_point(m, de, ev, s, el.plastic_strain[e]);
        el.sxx[e] = s[0]; el.syy[e] = s[1]; el.szz[e] = s[2];
        el.sxy[e] = s[3]; el.syz[e] = s[4]; el.szx[e] = s[5];

        const double lch = vol / std::sqrt(hex8::max_face_area_squared(x, y, z));
        const double trd = d[0] + d[1] + d[2];
        double gamma[4][8], qdot[4][3];
        hex8::hourglass_shape_vectors(x, y, z, b, gamma);
        const double gns = hex8::gradient_norm_squared(b);
        double gamma_sq = 0.0;  // sum_a |gamma_a|^2, for the springs' share of the frequency bound
        for (int a = 0; a < 4; ++a)
            for (int n = 0; n < 8; ++n) gamma_sq += gamma[a][n] * gamma[a][n];
        const double ls = stable_length(modulus, (modulus - 2.0 * m.mu) * gns,
                                        2.0 * m.mu * gradient_outer_max_eigenvalue(b),
                                        viscous_hg ? 0.0 : eps_hg * modulus * gns * gamma_sq / 3.0);
        const ElementStep st = viscosity_and_step(step, lch, ls, modulus, rho, rho * vol, trd, added_mass_of(el, e));
        el.internal_energy[e] += vol * (w.power - st.qv * trd * dt_strain);
        el.plastic_work[e] += vol * w.plastic;

        double fx[8], fy[8], fz[8];
        hex8::stress_forces(s, st.qv, vol, b, fx, fy, fz);
        hex8::hourglass_rates(gamma, vx, vy, vz, qdot);
        const double c = std::sqrt(modulus / rho);
        const double k_hg = viscous_hg ? 16.0 * eps_hg * rho * c * std::cbrt(vol * vol)
                                       : eps_hg * modulus * vol * gns / 3.0;
        el.hourglass_energy[e] += hex8::add_hourglass_control(gamma, qdot, viscous_hg, k_hg, dt_strain,
                                                              &el.hourglass[12 * e], fx, fy, fz);
        store_corner_forces(el, e, fx, fy, fz);
        return ElementOutcome{st.time_step, false, st.mass_grew};
    });
}

}  // namespace crushpad::fe
