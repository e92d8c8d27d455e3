#pragma once
// Kernels of the 8-node hexahedron with one-point integration (Flanagan & Belytschko 1981;
// Belytschko, Liu & Moran, "Nonlinear Finite Elements for Continua and Structures", sec. 8.7).
// Free functions over small fixed arrays: the element loop gathers 8 nodes, calls these, and
// writes the 8 corner forces. No allocation, no branches on data except the caller's.
//
// Node order (isoparametric coordinates xi, eta, zeta):
//   0 (-,-,-) 1 (+,-,-) 2 (+,+,-) 3 (-,+,-) 4 (-,-,+) 5 (+,-,+) 6 (+,+,+) 7 (-,+,+)
// i.e. 0-3 counter-clockwise on the bottom face seen from above, 4-7 above them.
#include <cmath>

namespace crushpad::fe::hex8 {

inline constexpr double xi[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
inline constexpr double eta[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
inline constexpr double zeta[8] = {-1, -1, -1, -1, 1, 1, 1, 1};

/// Flanagan-Belytschko hourglass base vectors h = xi*eta, eta*zeta, zeta*xi, xi*eta*zeta.
inline constexpr double h[4][8] = {
    {1, -1, 1, -1, 1, -1, 1, -1},
    {1, 1, -1, -1, -1, -1, 1, 1},
    {1, -1, -1, 1, -1, 1, 1, -1},
    {-1, 1, -1, 1, 1, -1, 1, -1},
};

/// Faces as node quadruples (outward normal by the right-hand rule).
inline constexpr int faces[6][4] = {
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7},
};

/// Gradient operator b[i][I] = dN_I/dx_i at a point with natural derivatives dn[a][I]; returns
/// det J there (the caller treats <= 0 as inverted; b is then not to be used).
inline double point_gradient(const double dn[3][8], const double x[8], const double y[8],
                             const double z[8], double b[3][8]) {
    double j[3][3] = {};  // j[i][a] = d x_i / d xi_a
    for (int n = 0; n < 8; ++n) {
        for (int a = 0; a < 3; ++a) {
            j[0][a] += dn[a][n] * x[n];
            j[1][a] += dn[a][n] * y[n];
            j[2][a] += dn[a][n] * z[n];
        }
    }
    // inv(J)_{a i} = cof(J)_{i a} / det.
    const double c00 = j[1][1] * j[2][2] - j[1][2] * j[2][1];
    const double c01 = j[1][2] * j[2][0] - j[1][0] * j[2][2];
    const double c02 = j[1][0] * j[2][1] - j[1][1] * j[2][0];
    const double c10 = j[0][2] * j[2][1] - j[0][1] * j[2][2];
    const double c11 = j[0][0] * j[2][2] - j[0][2] * j[2][0];
    const double c12 = j[0][1] * j[2][0] - j[0][0] * j[2][1];
    const double c20 = j[0][1] * j[1][2] - j[0][2] * j[1][1];
    const double c21 = j[0][2] * j[1][0] - j[0][0] * j[1][2];
    const double c22 = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    const double det = j[0][0] * c00 + j[0][1] * c01 + j[0][2] * c02;
    const double inv = 1.0 / det;
    for (int n = 0; n < 8; ++n) {
        const double g0 = dn[0][n] * inv, g1 = dn[1][n] * inv, g2 = dn[2][n] * inv;
        b[0][n] = c00 * g0 + c01 * g1 + c02 * g2;
        b[1][n] = c10 * g0 + c11 * g1 + c12 * g2;
        b[2][n] = c20 * g0 + c21 * g1 + c22 * g2;
    }
    return det;
}

/// Natural derivatives dN_I/dxi_a at the element centre: dn[a][I] = xi_a(I) / 8.
struct CentreDerivatives {
    double d[3][8];
};
constexpr CentreDerivatives centre_derivatives() {
    CentreDerivatives t{};
    for (int n = 0; n < 8; ++n) {
        t.d[0][n] = 0.125 * xi[n];
        t.d[1][n] = 0.125 * eta[n];
        t.d[2][n] = 0.125 * zeta[n];
    }
    return t;
}
inline constexpr CentreDerivatives centre_natural = centre_derivatives();

/// Gradient operator at the element centre: b[i][I] = dN_I/dx_i (1/m), and the volume
/// 8 det J(0) (exact for parallelepipeds). The centre gradient reproduces every linear field
/// exactly on any shape (sum_I b_iI x_jI = delta_ij), which is what the patch test checks.
/// Returns det J(0); the caller treats <= 0 as an inverted element.
inline double centre_gradient(const double x[8], const double y[8], const double z[8],
                              double b[3][8], double& volume) {
    const double det = point_gradient(centre_natural.d, x, y, z, b);
    volume = 8.0 * det;
    return det;
}

/// Largest face area squared (faces as planar quads: half the cross product of the diagonals).
inline double max_face_area_squared(const double x[8], const double y[8], const double z[8]) {
    double best = 0.0;
    for (const auto& f : faces) {
        const double d1x = x[f[2]] - x[f[0]], d1y = y[f[2]] - y[f[0]], d1z = z[f[2]] - z[f[0]];
        const double d2x = x[f[3]] - x[f[1]], d2y = y[f[3]] - y[f[1]], d2z = z[f[3]] - z[f[1]];
        const double cx = d1y * d2z - d1z * d2y;
        const double cy = d1z * d2x - d1x * d2z;
        const double cz = d1x * d2y - d1y * d2x;
        const double a2 = 0.25 * (cx * cx + cy * cy + cz * cz);
        best = a2 > best ? a2 : best;
    }
    return best;
}

/// Velocity gradient l[i][j] = d v_i / d x_j = sum_I v_iI b_jI.
inline void velocity_gradient(const double vx[8], const double vy[8], const double vz[8],
                              const double b[3][8], double l[3][3]) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) l[i][j] = 0.0;
    for (int n = 0; n < 8; ++n) {
        for (int j = 0; j < 3; ++j) {
            l[0][j] += vx[n] * b[j][n];
            l[1][j] += vy[n] * b[j][n];
            l[2][j] += vz[n] * b[j][n];
        }
    }
}

/// The weighted sums sum_I w_I x_I, sum_I w_I y_I, sum_I w_I z_I of three corner arrays.
inline void weighted_sums(const double w[8], const double x[8], const double y[8], const double z[8], double& sx,
                          double& sy, double& sz) {
    sx = sy = sz = 0.0;
    for (int n = 0; n < 8; ++n) {
        sx += w[n] * x[n];
        sy += w[n] * y[n];
        sz += w[n] * z[n];
    }
}

/// Flanagan-Belytschko hourglass shape vectors gamma[a][I] = (h_aI - (h_a . x_i) b_iI) / 8.
/// They are orthogonal to every linear field, so hourglass forces never resist a uniform strain.
inline void hourglass_shape_vectors(const double x[8], const double y[8], const double z[8],
                                    const double b[3][8], double gamma[4][8]) {
    for (int a = 0; a < 4; ++a) {
        double hx, hy, hz;
        weighted_sums(h[a], x, y, z, hx, hy, hz);
        for (int n = 0; n < 8; ++n)
            gamma[a][n] = 0.125 * (h[a][n] - hx * b[0][n] - hy * b[1][n] - hz * b[2][n]);
    }
}

/// Hourglass rates qdot[a][i] = sum_I gamma_aI v_iI (m/s).
inline void hourglass_rates(const double gamma[4][8], const double vx[8], const double vy[8],
                            const double vz[8], double qdot[4][3]) {
    for (int a = 0; a < 4; ++a) {
        double sx, sy, sz;
        weighted_sums(gamma[a], vx, vy, vz, sx, sy, sz);
        qdot[a][0] = sx;
        qdot[a][1] = sy;
        qdot[a][2] = sz;
    }
}

/// Adds the corner forces of generalised hourglass forces q[a][i]: f_iI += sum_a gamma_aI q_ai.
inline void add_hourglass_forces(const double gamma[4][8], const double q[4][3], double fx[8],
                                 double fy[8], double fz[8]) {
    for (int n = 0; n < 8; ++n) {
        for (int a = 0; a < 4; ++a) {
            fx[n] += gamma[a][n] * q[a][0];
            fy[n] += gamma[a][n] * q[a][1];
            fz[n] += gamma[a][n] * q[a][2];
        }
    }
}

/// Sum of the squares of the gradient operator, b : b = sum_iI b_iI^2 (1/m^2).
inline double gradient_norm_squared(const double b[3][8]) {
    double bb = 0.0;
    for (int i = 0; i < 3; ++i)
        for (int n = 0; n < 8; ++n) bb += b[i][n] * b[i][n];
    return bb;
}

/// Flanagan-Belytschko hourglass control of one element over a step dt: the generalised forces
/// Q[a][i] from the hourglass rates qdot (hourglass_rates), either viscous, Q = -cv qdot, or
/// stiffness, Q += -ks qdot dt with Q kept in q_store (12 per element, Q[a][i] at 3 a + i);
/// their corner forces are added to f. Returns the hourglass work of the step (J), trapezoidal
/// for the stiffness form.
inline double add_hourglass_control(const double gamma[4][8], const double qdot[4][3],
                                    bool viscous, double k, double dt, double q_store[12],
                                    double fx[8], double fy[8], double fz[8]) {
    double q[4][3];
    double dw = 0.0;
    if (viscous) {
        for (int a = 0; a < 4; ++a)
            for (int i = 0; i < 3; ++i) {
                q[a][i] = -k * qdot[a][i];
                dw -= q[a][i] * qdot[a][i];
            }
    } else {
        for (int a = 0; a < 4; ++a)
            for (int i = 0; i < 3; ++i) {
                const double q_old = q_store[3 * a + i];
                q[a][i] = q_old - k * qdot[a][i] * dt;
                q_store[3 * a + i] = q[a][i];
                dw -= 0.5 * (q_old + q[a][i]) * qdot[a][i];
            }
    }
    add_hourglass_forces(gamma, q, fx, fy, fz);
    return dw * dt;
}

/// Corner forces (on the nodes) of a Cauchy stress s (Voigt xx yy zz xy yz zx) minus a
/// viscous pressure qv: f_iI = -V sum_j (s_ij - qv delta_ij) b_jI.
inline void stress_forces(const double s[6], double qv, double volume, const double b[3][8],
                          double fx[8], double fy[8], double fz[8]) {
    const double sxx = (s[0] - qv) * volume, syy = (s[1] - qv) * volume,
                 szz = (s[2] - qv) * volume;
    const double sxy = s[3] * volume, syz = s[4] * volume, szx = s[5] * volume;
    for (int n = 0; n < 8; ++n) {
        fx[n] = -(sxx * b[0][n] + sxy * b[1][n] + szx * b[2][n]);
        fy[n] = -(sxy * b[0][n] + syy * b[1][n] + syz * b[2][n]);
        fz[n] = -(szx * b[0][n] + syz * b[1][n] + szz * b[2][n]);
    }
}

/// Jaumann rate: the stress (Voigt xx yy zz xy yz zx) rotated by the spin W of the velocity
/// gradient l over dt, sigma += (W sigma - sigma W) dt.
inline void jaumann_rotate(const double l[3][3], double dt, double s[6]) {
    const double w01 = 0.5 * (l[0][1] - l[1][0]);
    const double w12 = 0.5 * (l[1][2] - l[2][1]);
    const double w20 = 0.5 * (l[2][0] - l[0][2]);
    const double w[3][3] = {{0, w01, -w20}, {-w01, 0, w12}, {w20, -w12, 0}};
    const double sm[3][3] = {{s[0], s[3], s[5]}, {s[3], s[1], s[4]}, {s[5], s[4], s[2]}};
    double ws[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            ws[i][j] = w[i][0] * sm[0][j] + w[i][1] * sm[1][j] + w[i][2] * sm[2][j];
    s[0] += dt * 2.0 * ws[0][0];
    s[1] += dt * 2.0 * ws[1][1];
    s[2] += dt * 2.0 * ws[2][2];
    s[3] += dt * (ws[0][1] + ws[1][0]);
    s[4] += dt * (ws[1][2] + ws[2][1]);
    s[5] += dt * (ws[0][2] + ws[2][0]);
}


}  // namespace crushpad::fe::hex8
