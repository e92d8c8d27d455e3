#pragma once
// The stable-step length of a hex element from a bound on its highest frequency, safe for nearly
// incompressible materials (issue 15).
//
// Why: the rule L / c with L = V / A_max and c the P-wave speed is exact for a cube only at
// nu = 0. The cube's highest mode is its pure dilatation, omega^2 = 12 K / (rho h^2), while the
// rule assumes 4 (lambda + 2 mu) / (rho h^2): too long a step by sqrt((1 + nu) / (1 - nu)),
// 1.36 at nu 0.3 and 1.71 at 0.49, so a free nu 0.49 block blew up at safety 0.9.
//
// The bound (lumped mass rho V / 8 per node; the element-eigenvalue theorem carries it to any
// mesh). With G = grad u = sum_I u_I b_I' (b_I the shape-function gradient), the strain energy
// density is 2 W = lambda (tr G)^2 + 2 mu |sym G|^2 <= lambda |u|^2 sum_I |b_I|^2 + 2 mu |u|^2
// lambda_max(sum_I b_I b_I') (Cauchy-Schwarz, |sym G| <= |G|, |G|^2 <= |u|^2 lambda_max), so
//   one-point:  omega^2 <= (8 / rho) (lambda gns + 2 mu lambda_max + hg),
//   B-bar:      omega^2 <= (8 / rho) (K gns_bar + 2 mu sum_g (V_g / V) lambda_max,g)
// (the B-bar element's energy is K (tr of the mean-dilatation strain)^2 + 2 mu |dev eps_g|^2), with
// gns = sum_I |b_I|^2. The Flanagan-Belytschko springs add hg = eps M gns sum_a |gamma_a|^2 / 3
// (their stiffness k = eps M V gns / 3 on the four modes). For a cube at any nu the one-point bound
// without hourglass springs is exact (equality in every step). Lambda and K come from the wave
// modulus M (lambda = M - 2 mu, K = M - 4 mu / 3), so a densifying foam's steeper slope counts in
// the volumetric term. The bound is written as the length L_s with 2 / omega_max >= L_s / c,
// c = sqrt(M / rho): L_s^2 = M / (2 (volumetric + deviatoric + hg)).
#include <algorithm>
#include <cmath>

namespace crushpad::fe {

/// Largest eigenvalue of sum_I b_I b_I' (b[i][n]: d N_n / d x_i), a symmetric 3 x 3 positive
/// semidefinite matrix (closed form, Smith 1961).
inline double gradient_outer_max_eigenvalue(const double b[3][8]) {
    double a[3][3] = {};
    for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j) {
            double s = 0.0;
            for (int n = 0; n < 8; ++n) s += b[i][n] * b[j][n];
            a[i][j] = a[j][i] = s;
        }
    const double p1 = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
    const double p2 = (a[0][0] - q) * (a[0][0] - q) + (a[1][1] - q) * (a[1][1] - q) + (a[2][2] - q) * (a[2][2] - q) + 2.0 * p1;
    const double p = std::sqrt(p2 / 6.0);
    if (!(p > 1e-14 * q)) return q;  // a multiple of the identity (a cube)
    double bm[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) bm[i][j] = (a[i][j] - (i == j ? q : 0.0)) / p;
    const double det = bm[0][0] * (bm[1][1] * bm[2][2] - bm[1][2] * bm[2][1]) -
                       bm[0][1] * (bm[1][0] * bm[2][2] - bm[1][2] * bm[2][0]) +
                       bm[0][2] * (bm[1][0] * bm[2][1] - bm[1][1] * bm[2][0]);
    const double r = std::clamp(det / 2.0, -1.0, 1.0);
    return q + 2.0 * p * std::cos(std::acos(r) / 3.0);
}

/// L_s (m) from the bound's parts: `volumetric` (lambda gns or K gns_bar), `deviatoric`
/// (2 mu lambda_max, volume-averaged for B-bar) and `hourglass` (hg above), all Pa / m^2, for a
/// wave modulus M (Pa). Infinite when the element has no stiffness.
inline double stable_length(double modulus, double volumetric, double deviatoric, double hourglass) {
    const double a = std::max(volumetric, 0.0) + deviatoric + hourglass;
    return a > 0.0 ? std::sqrt(modulus / (2.0 * a)) : INFINITY;
}

}  // namespace crushpad::fe
