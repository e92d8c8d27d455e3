#pragma once
// Kernels of the fully integrated 8-node hexahedron, with selective-reduced (B-bar, mean
// dilatation) integration or without it (Hughes 1980, "Generalization of selective integration procedures to
// anisotropic and nonlinear media"; Belytschko, Liu & Moran sec. 8.5.3; LS-DYNA ELFORM 2).
// The deviatoric part of the strain rate and of the stress is integrated at the 2 x 2 x 2 Gauss
// points; the volumetric strain rate is the element's mean dilatation rate Vdot / V, the same at
// every point, and the pressure enters the forces as the element's volume-weighted mean. So the
// volumetric response is that of one point (no locking at nu -> 0.5) while the deviatoric
// response is fully integrated (no hourglass modes, no hourglass control). Without B-bar
// (full_stress_forces) every point keeps its own volumetric strain: the element of CalculiX's and
// Abaqus's C3D8 (and most likely COSMOS/M's 8-node brick), which locks volumetrically as nu -> 0.5
// and under isochoric (J2) plastic flow: 8 points' volumetric constraints on 24 - 6 free motions.
// Free functions over small fixed arrays, node order as hex8.hpp.
#include "fe_head/hex8.hpp"

namespace crushpad::fe::hex8_sr {

inline constexpr int points = 8;

/// Gauss point g sits at (xi, eta, zeta) = hex8::{xi,eta,zeta}[g] / sqrt(3), near node g.
inline constexpr double gauss_coordinate = 0.57735026918962576451;

/// Natural derivatives dN_I/dxi_a at the Gauss points: table[g][a][I], N_I = (1 + xi_I xi)
/// (1 + eta_I eta) (1 + zeta_I zeta) / 8.
struct NaturalDerivatives {
    double d[points][3][8];
};

constexpr NaturalDerivatives natural_derivatives() {
    NaturalDerivatives t{};
    const double a = gauss_coordinate;
    for (int g = 0; g < points; ++g) {
        const double p0 = a * hex8::xi[g], p1 = a * hex8::eta[g], p2 = a * hex8::zeta[g];
        for (int n = 0; n < 8; ++n) {
            const double f0 = 1.0 + hex8::xi[n] * p0, f1 = 1.0 + hex8::eta[n] * p1,
                         f2 = 1.0 + hex8::zeta[n] * p2;
            t.d[g][0][n] = 0.125 * hex8::xi[n] * f1 * f2;
            t.d[g][1][n] = 0.125 * hex8::eta[n] * f0 * f2;
            t.d[g][2][n] = 0.125 * hex8::zeta[n] * f0 * f1;
        }
    }
    return t;
}

inline constexpr NaturalDerivatives natural = natural_derivatives();

/// Gradients b[g] and integration weights w[g] = det J(g) (the Gauss weights are 1) at the 8
/// points; the weights sum to the exact volume of the trilinear element. Returns the smallest
/// det J, or 0 when some det J is <= 0 or NaN: the element is inverted at that point.
inline double gauss_gradients(const double x[8], const double y[8], const double z[8],
                              double b[points][3][8], double w[points]) {
    bool valid = true;
    double lowest = 0.0;
    for (int g = 0; g < points; ++g) {
        w[g] = hex8::point_gradient(natural.d[g], x, y, z, b[g]);
        valid = valid && w[g] > 0.0;
        lowest = (g == 0 || w[g] < lowest) ? w[g] : lowest;
    }
    return valid ? lowest : 0.0;
}

/// Mean dilatation gradient bbar[i][I] = (1/V) dV/dx_iI = (1/V) sum_g w_g b_g[i][I], exact for
/// the trilinear element (the integrand is of degree <= 2 in each natural coordinate). Returns V.
inline double mean_dilatation_gradient(const double b[points][3][8], const double w[points],
                                       double bbar[3][8]) {
    double volume = 0.0;
    for (int g = 0; g < points; ++g) volume += w[g];
    for (int i = 0; i < 3; ++i)
        for (int n = 0; n < 8; ++n) {
            double s = 0.0;
            for (int g = 0; g < points; ++g) s += w[g] * b[g][i][n];
            bbar[i][n] = s / volume;
        }
    return volume;
}

/// Mean dilatation rate Vdot / V = sum_I v_I . bbar_I (1/s).
inline double mean_dilatation_rate(const double vx[8], const double vy[8], const double vz[8],
                                   const double bbar[3][8]) {
    double r = 0.0;
    for (int n = 0; n < 8; ++n) r += vx[n] * bbar[0][n] + vy[n] * bbar[1][n] + vz[n] * bbar[2][n];
    return r;
}

/// B-bar rate of deformation at a point (Voigt xx yy zz xy yz zx, tensor shears): the
/// symmetric part of the point's velocity gradient l with its trace replaced by the element's
/// mean dilatation rate.
inline void bbar_rate_of_deformation(const double l[3][3], double mean_dilatation, double d[6]) {
    const double shift = (mean_dilatation - (l[0][0] + l[1][1] + l[2][2])) / 3.0;
    d[0] = l[0][0] + shift;
    d[1] = l[1][1] + shift;
    d[2] = l[2][2] + shift;
    d[3] = 0.5 * (l[0][1] + l[1][0]);
    d[4] = 0.5 * (l[1][2] + l[2][1]);
    d[5] = 0.5 * (l[2][0] + l[0][2]);
}

/// Adds one point's weighted stress (w sigma, Voigt) on its gradient bg to the corner forces:
/// f_iI -= (w sigma)_ij bg[j][I].
inline void add_point_stress_forces(double sxx, double syy, double szz, double sxy, double syz, double szx,
                                    const double (&bg)[3][8], double fx[8], double fy[8], double fz[8]) {
    for (int n = 0; n < 8; ++n) {
        fx[n] -= sxx * bg[0][n] + sxy * bg[1][n] + szx * bg[2][n];
        fy[n] -= sxy * bg[0][n] + syy * bg[1][n] + syz * bg[2][n];
        fz[n] -= szx * bg[0][n] + syz * bg[1][n] + szz * bg[2][n];
    }
}

/// Corner forces of the point stresses s[g] (Voigt) and a viscous pressure qv with B-bar:
/// f_iI = -sum_g w_g dev(s_g)_ij b_g[j][I] - V (p_mean - qv) bbar[i][I], p_mean the
/// volume-weighted mean of the point pressures tr(s_g) / 3. It is the force whose power
/// f . v equals -sum_g w_g s_g : d_g with the B-bar rates d_g.
inline void stress_forces(const double s[points][6], const double w[points],
                          const double b[points][3][8], const double bbar[3][8], double volume,
                          double qv, double fx[8], double fy[8], double fz[8]) {
    double pw = 0.0;  // sum_g w_g p_g
    for (int n = 0; n < 8; ++n) fx[n] = fy[n] = fz[n] = 0.0;
    for (int g = 0; g < points; ++g) {
        const double p = (s[g][0] + s[g][1] + s[g][2]) / 3.0;
        pw += w[g] * p;
        const double sxx = (s[g][0] - p) * w[g], syy = (s[g][1] - p) * w[g],
                     szz = (s[g][2] - p) * w[g];
        add_point_stress_forces(sxx, syy, szz, s[g][3] * w[g], s[g][4] * w[g], s[g][5] * w[g], b[g], fx, fy, fz);
    }
    const double pv = pw - qv * volume;
    for (int n = 0; n < 8; ++n) {
        fx[n] -= pv * bbar[0][n];
        fy[n] -= pv * bbar[1][n];
        fz[n] -= pv * bbar[2][n];
    }
}

/// Corner forces of the fully integrated element without B-bar: f_iI = -sum_g w_g (s_g - qv
/// 1)_ij b_g[j][I], every point's full stress (its own pressure) on its own gradient; the power
/// f . v equals -sum_g w_g (s_g - qv 1) : d_g with the points' own rates d_g.
inline void full_stress_forces(const double s[points][6], const double w[points],
                               const double b[points][3][8], double qv, double fx[8], double fy[8],
                               double fz[8]) {
    for (int n = 0; n < 8; ++n) fx[n] = fy[n] = fz[n] = 0.0;
    for (int g = 0; g < points; ++g) {
        add_point_stress_forces((s[g][0] - qv) * w[g], (s[g][1] - qv) * w[g], (s[g][2] - qv) * w[g], s[g][3] * w[g],
                                s[g][4] * w[g], s[g][5] * w[g], b[g], fx, fy, fz);
    }
}

}  // namespace crushpad::fe::hex8_sr
