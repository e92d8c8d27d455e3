#include "fe_head/mesh_io/hex_check.hpp"

#include <cmath>

#include "fe_head/hex8.hpp"

namespace crushpad::fe::mesh_io {

HexShape check_hex(const double x[8], const double y[8], const double z[8]) {
    HexShape shape{};
    int negative = 0, zero = 0;
    double worst = INFINITY;
    for (int c = 0; c < 8; ++c) {
        // Columns of J = d x / d (xi, eta, zeta) at corner c of the trilinear map:
        // dN_I/dxi = xi_I (1 + eta_I eta_c)(1 + zeta_I zeta_c) / 8, and so on.
        double j[3][3] = {};
        for (int n = 0; n < 8; ++n) {
            const double a = 1 + hex8::xi[n] * hex8::xi[c];
            const double b = 1 + hex8::eta[n] * hex8::eta[c];
            const double g = 1 + hex8::zeta[n] * hex8::zeta[c];
            const double d[3] = {0.125 * hex8::xi[n] * b * g, 0.125 * hex8::eta[n] * a * g,
                                 0.125 * hex8::zeta[n] * a * b};
            for (int k = 0; k < 3; ++k) {
                j[0][k] += d[k] * x[n];
                j[1][k] += d[k] * y[n];
                j[2][k] += d[k] * z[n];
            }
        }
        const double det = j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) -
                           j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0]) +
                           j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
        double lengths = 1.0;
        for (int k = 0; k < 3; ++k)
            lengths *= std::sqrt(j[0][k] * j[0][k] + j[1][k] * j[1][k] + j[2][k] * j[2][k]);
        const double s = lengths > 0.0 ? det / lengths : 0.0;
        shape.scaled_jacobian[c] = s;
        if (s < -degenerate_scaled_jacobian) ++negative;
        else if (s <= degenerate_scaled_jacobian) ++zero;
        if (s < worst) {
            worst = s;
            shape.worst_corner = c;
        }
    }
    double b[3][8];
    hex8::centre_gradient(x, y, z, b, shape.volume);
    if (negative == 8) shape.defect = HexDefect::Mirrored;
    else if (negative > 0) shape.defect = HexDefect::Inverted;
    else if (zero > 0) shape.defect = HexDefect::Degenerate;
    else shape.defect = HexDefect::None;
    return shape;
}

const char* defect_name(HexDefect defect) {
    switch (defect) {
        case HexDefect::None: return "valid";
        case HexDefect::Mirrored: return "mirrored node order";
        case HexDefect::Inverted: return "inverted";
        case HexDefect::Degenerate: return "degenerate";
    }
    return "?";
}

}  // namespace crushpad::fe::mesh_io
