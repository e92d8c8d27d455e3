// The cubed-sphere head mesh: every element positive, the volume converging to 4/3 pi R^3, the
// surface faces on the sphere and looking out, and the quarter a quarter with nodes on its
// symmetry planes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fe_head/hex8.hpp"
#include "fe_head/sphere_mesh.hpp"

namespace crushpad::fe {
namespace {

double volume_of(const Mesh& m, double& smallest) {
    double total = 0.0;
    smallest = 1e300;
    for (std::size_t e = 0; e < m.num_elements(); ++e) {
        double x[8], y[8], z[8], b[3][8], v;
        for (int k = 0; k < 8; ++k) {
            const auto n = static_cast<std::size_t>(m.connectivity[8 * e + static_cast<std::size_t>(k)]);
            x[k] = m.x[n];
            y[k] = m.y[n];
            z[k] = m.z[n];
        }
        hex8::centre_gradient(x, y, z, b, v);
        total += v;
        smallest = std::min(smallest, v);
    }
    return total;
}

TEST(SphereMesh, ElementsArePositiveAndTheVolumeConverges) {
    const double r = 0.1, exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    double previous_error = 1.0;
    for (int n : {2, 4, 8}) {
        const SphereMesh s = sphere_mesh(r, n, false);
        const long h = n / 2;
        EXPECT_EQ(s.mesh.num_elements(), static_cast<std::size_t>(8 * h * h * h + 24 * h * h * (n - h)));
        double smallest;
        const double v = volume_of(s.mesh, smallest);
        EXPECT_GT(smallest, 0.0) << n;
        const double error = std::abs(v / exact - 1.0);
        std::printf("sphere mesh n = %d: %zu elements, volume error %.3f%%\n", n, s.mesh.num_elements(), 100 * error);
        EXPECT_LT(error, previous_error);
        previous_error = error;
        EXPECT_EQ(s.surface_faces.size(), static_cast<std::size_t>(6 * 4 * h * h));
    }
    EXPECT_LT(previous_error, 0.02);
}

TEST(SphereMesh, SurfaceFacesLieOnTheSphereAndLookOut) {
    const double r = 0.08;
    const SphereMesh s = sphere_mesh(r, 5, false);
    for (const auto& f : s.surface_faces) {
        double c[3] = {0, 0, 0};
        for (auto n : f) {
            const auto i = static_cast<std::size_t>(n);
            EXPECT_NEAR(std::sqrt(s.mesh.x[i] * s.mesh.x[i] + s.mesh.y[i] * s.mesh.y[i] + s.mesh.z[i] * s.mesh.z[i]), r, 1e-12);
            c[0] += s.mesh.x[i] / 4;
            c[1] += s.mesh.y[i] / 4;
            c[2] += s.mesh.z[i] / 4;
        }
        auto at = [&](int k, int d) {
            const auto i = static_cast<std::size_t>(f[static_cast<std::size_t>(k)]);
            return d == 0 ? s.mesh.x[i] : d == 1 ? s.mesh.y[i] : s.mesh.z[i];
        };
        double d1[3], d2[3];
        for (int d = 0; d < 3; ++d) {
            d1[d] = at(2, d) - at(0, d);
            d2[d] = at(3, d) - at(1, d);
        }
        const double n[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
        EXPECT_GT(n[0] * c[0] + n[1] * c[1] + n[2] * c[2], 0.0);
    }
}

TEST(SphereMesh, QuarterIsAQuarterWithNodesOnBothPlanes) {
    const SphereMesh full = sphere_mesh(0.1, 6, false), quarter = sphere_mesh(0.1, 6, true);
    EXPECT_EQ(4 * quarter.mesh.num_elements(), full.mesh.num_elements());
    EXPECT_EQ(4 * quarter.surface_faces.size(), full.surface_faces.size());
    double vf, vq, smallest;
    vf = volume_of(full.mesh, smallest);
    vq = volume_of(quarter.mesh, smallest);
    EXPECT_NEAR(4 * vq, vf, 1e-12 * vf);
    int on_x = 0, on_y = 0, bottom = 0;
    for (std::size_t i = 0; i < quarter.mesh.num_nodes(); ++i) {
        EXPECT_GE(quarter.mesh.x[i], 0.0);
        EXPECT_GE(quarter.mesh.y[i], 0.0);
        on_x += quarter.mesh.x[i] == 0.0;
        on_y += quarter.mesh.y[i] == 0.0;
        bottom += quarter.mesh.x[i] == 0.0 && quarter.mesh.y[i] == 0.0 && quarter.mesh.z[i] == -0.1;
    }
    EXPECT_GT(on_x, 10);
    EXPECT_GT(on_y, 10);
    EXPECT_EQ(bottom, 1);  // the lowest point is a node, on both planes
}

}  // namespace
}  // namespace crushpad::fe
