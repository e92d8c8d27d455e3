#pragma once
// Constitutive kernels: a material compiled once into derived constants (MaterialModel), and the
// stress update of one integration point over one step. Stresses in Voigt order
// (xx, yy, zz, xy, yz, zx), tension positive; strain increments with tensor (not engineering)
// shears. The caller has already rotated the committed stress with the Jaumann rate; these
// functions take that rotated committed stress and return the new (trial-then-corrected) one.
#include <array>
#include <cmath>

#include "fe_head/material.hpp"

namespace crushpad::fe {

/// Derived constants of a validated Material (IdealPadding becomes a CrushableFoam with a flat
/// table up to lock-up and a stiff branch after it).
struct MaterialModel {
    MaterialKind kind = MaterialKind::Elastic;  ///< never IdealPadding
    double rho0 = 0.0;                          ///< reference density, kg/m^3
    double lambda = 0.0, mu = 0.0;              ///< Lame constants, Pa
    double bulk = 0.0;                          ///< K, Pa
    double constrained = 0.0;                   ///< lambda + 2 mu, Pa (elastic P-wave modulus)
    double yield_stress = 0.0, hardening = 0.0;  ///< J2
    double tension_cutoff = 0.0;                ///< foam
    int table_size = 0;                         ///< foam yield table
    std::array<double, 32> table_strain{};
    std::array<double, 32> table_stress{};
};

/// Compiles a material; validate() it first.
MaterialModel compile(const Material& material);

/// Foam yield stress and its slope at volumetric strain ev (linear interpolation, constant below
/// the table, linear extrapolation of the last segment above it).
inline void foam_yield(const MaterialModel& m, double ev, double& y, double& slope) {
    const int n = m.table_size;
    if (ev <= m.table_strain[0]) {
        y = m.table_stress[0];
        slope = (m.table_stress[1] - m.table_stress[0]) / (m.table_strain[1] - m.table_strain[0]);
        return;
    }
    int i = 1;
    while (i < n - 1 && ev > m.table_strain[i]) ++i;
    slope = (m.table_stress[i] - m.table_stress[i - 1]) /
            (m.table_strain[i] - m.table_strain[i - 1]);
    y = m.table_stress[i - 1] + slope * (ev - m.table_strain[i - 1]);
}

/// Elastic increment sigma += lambda tr(de) I + 2 mu de.
inline void add_elastic_increment(const MaterialModel& m, const double de[6], double s[6]) {
    const double lt = m.lambda * (de[0] + de[1] + de[2]);
    const double m2 = 2.0 * m.mu;
    s[0] += lt + m2 * de[0];
    s[1] += lt + m2 * de[1];
    s[2] += lt + m2 * de[2];
    s[3] += m2 * de[3];
    s[4] += m2 * de[4];
    s[5] += m2 * de[5];
}

/// Radial return for J2 with linear isotropic hardening. eps_p is the equivalent plastic strain
/// (committed on entry, updated on return); returns the plastic work per unit volume of the step.
inline double j2_return(const MaterialModel& m, double s[6], double& eps_p) {
    const double p = (s[0] + s[1] + s[2]) / 3.0;
    const double d0 = s[0] - p, d1 = s[1] - p, d2 = s[2] - p;
    const double j2 = 0.5 * (d0 * d0 + d1 * d1 + d2 * d2) + s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
    const double q = std::sqrt(3.0 * j2);  // von Mises equivalent stress of the trial state
    const double sy = m.yield_stress + m.hardening * eps_p;
    if (q <= sy) return 0.0;
    const double dep = (q - sy) / (3.0 * m.mu + m.hardening);
    const double scale = 1.0 - 3.0 * m.mu * dep / q;
    s[0] = p + scale * d0;
    s[1] = p + scale * d1;
    s[2] = p + scale * d2;
    s[3] *= scale;
    s[4] *= scale;
    s[5] *= scale;
    eps_p += dep;
    return (sy + 0.5 * m.hardening * dep) * dep;
}

/// Eigen-decomposition of a symmetric 3x3 (Voigt xx yy zz xy yz zx) in closed form (Eigen's
/// computeDirect): values in ev, ascending, eigenvectors as the columns of v.
void symmetric_eigen(const double s[6], double ev[3], double v[3][3]);

/// MAT_CRUSHABLE_FOAM stress limit: every principal stress of the elastic trial is clamped to
/// [-Y(ev), tension_cutoff]. Returns true when it clamped.
bool foam_limit(const MaterialModel& m, double ev, double s[6]);

/// Plastic work per unit volume of a step: sigma_mid : (de - C^-1 dsigma), sigma_mid the mean of
/// the old (rotated) and new stress. Exact for any of the models (elastic parts cancel).
inline double plastic_work(const MaterialModel& m, const double s_old[6], const double s_new[6],
                           const double de[6]) {
    double ds[6], sm[6];
    for (int k = 0; k < 6; ++k) {
        ds[k] = s_new[k] - s_old[k];
        sm[k] = 0.5 * (s_new[k] + s_old[k]);
    }
    const double tr = ds[0] + ds[1] + ds[2];
    const double c = m.lambda / (3.0 * m.lambda + 2.0 * m.mu);
    const double inv2mu = 0.5 / m.mu;
    double w = 0.0;
    for (int k = 0; k < 3; ++k) w += sm[k] * (de[k] - inv2mu * (ds[k] - c * tr));
    for (int k = 3; k < 6; ++k) w += 2.0 * sm[k] * (de[k] - inv2mu * ds[k]);
    return w;
}

}  // namespace crushpad::fe
