// Node-to-surface contact: the bucket search finds exactly the brute force's candidate pairs, and
// two stacked elastic blocks with non-matching meshes transmit a uniform pressure (the contact
// patch test).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fe_head/contact_search.hpp"
#include "fe_head/hex8.hpp"
#include "fe_head/solver.hpp"
#include "fe_test_util.hpp"

namespace crushpad::fe {
namespace {

// A wavy, randomly perturbed surface of nx x ny quads and random points around it.
TEST(BucketSearch, FindsExactlyTheBruteForcePairs) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int nx = 23, ny = 17;
    const double h = 0.01;
    std::vector<double> x, y, z;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            x.push_back(i * h + 0.3 * h * u(rng));
            y.push_back(j * h + 0.3 * h * u(rng));
            z.push_back(0.02 * std::sin(7.0 * i * h) * std::cos(5.0 * j * h) + 0.2 * h * u(rng));
        }
    std::vector<Face> faces;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int n0 = i + (nx + 1) * j;
            faces.push_back({n0, n0 + 1, n0 + nx + 2, n0 + nx + 1});
        }
    std::vector<std::int32_t> slaves;
    for (int k = 0; k < 3000; ++k) {
        slaves.push_back(static_cast<std::int32_t>(x.size()));
        x.push_back(0.5 * nx * h + 0.7 * nx * h * u(rng));
        y.push_back(0.5 * ny * h + 0.7 * ny * h * u(rng));
        z.push_back(0.04 * u(rng));
    }
    for (int k = 0; k < 40; ++k) slaves.push_back(static_cast<std::int32_t>(7 * k));  // nodes of the surface too

    BucketSearch search;
    for (double margin : {0.0, 0.002, 0.01, 0.05}) {
        ContactCandidates grid, brute;
        search.build(x.data(), y.data(), z.data(), slaves, faces, margin, grid);
        brute_force_candidates(x.data(), y.data(), z.data(), slaves, faces, margin, brute);
        EXPECT_EQ(grid.begin, brute.begin) << "margin " << margin;
        EXPECT_EQ(grid.face, brute.face) << "margin " << margin;
        EXPECT_GT(brute.face.size(), margin > 0.0 ? slaves.size() / 10 : 20u) << "margin " << margin;  // pairs to find
    }
}

// Two blocks of the same elastic material, 0.01 m cubes, the lower one 3 x 3 x 3 elements on
// the rigid base, the upper one 4 x 4 x 4 on top of it (non-matching interface), both free
// laterally (symmetry planes x = 0 and y = 0, frictionless contact). The upper block's top is
// pushed down slowly (a cosine ramp of its velocity over many wave transits), so the state is
// uniaxial stress: szz the same in every element, and the same in both blocks.
TEST(NodeToSurfaceContact, StackedBlocksTransmitAUniformPressure) {
    const Material m = test::elastic(1e6, 0.3, 1000.0);
    Model lower = test::block_model(0.01, 0.01, 0.01, 3, 3, 3, m);
    Model upper = test::block_model(0.01, 0.01, 0.01, 4, 4, 4, m);
    Model model = lower;
    const auto offset = static_cast<std::int32_t>(lower.mesh.num_nodes());
    for (std::size_t i = 0; i < upper.mesh.num_nodes(); ++i) {
        model.mesh.x.push_back(upper.mesh.x[i]);
        model.mesh.y.push_back(upper.mesh.y[i]);
        model.mesh.z.push_back(upper.mesh.z[i] + 0.01);
    }
    for (auto n : upper.mesh.connectivity) model.mesh.connectivity.push_back(n + offset);
    for (auto mat : upper.mesh.element_material) model.mesh.element_material.push_back(mat);
    const std::size_t nn = model.mesh.num_nodes();
    model.fixed.assign(nn, 0);
    std::vector<std::size_t> top;
    for (std::size_t i = 0; i < nn; ++i) {
        if (model.mesh.x[i] == 0.0) model.fixed[i] |= fix_x;
        if (model.mesh.y[i] == 0.0) model.fixed[i] |= fix_y;
        if (model.mesh.z[i] == 0.0) model.fixed[i] |= fix_z;
        if (model.mesh.z[i] == 0.02) {
            model.fixed[i] |= fix_z;
            top.push_back(i);
        }
    }
    // Interface faces: the lower block's top (outward +z), the upper block's bottom (outward -z).
    SurfaceContact interface;
    const std::size_t ne_lower = lower.mesh.num_elements();
    for (std::size_t e = 0; e < model.mesh.num_elements(); ++e) {
        const auto* c = &model.mesh.connectivity[8 * e];
        if (e < ne_lower && model.mesh.z[static_cast<std::size_t>(c[4])] == 0.01)
            interface.b.push_back({c[4], c[5], c[6], c[7]});
        if (e >= ne_lower && model.mesh.z[static_cast<std::size_t>(c[0])] == 0.01)
            interface.a.push_back({c[0], c[3], c[2], c[1]});
    }
    ASSERT_EQ(interface.a.size(), 16u);
    ASSERT_EQ(interface.b.size(), 9u);
    model.surface_contacts = {interface};
    model.contact.penalty_scale = 10.0;  // a stiff interface: its compliance is not the test

    Solver solver(model);
    const double c = std::sqrt(m.youngs_modulus * 0.7 / (1.3 * 0.4) / m.density);
    const double ramp = 20 * 0.02 / c, end = 1.5 * ramp, v = 0.01 * 0.02 / ramp;  // 1% strain at the end
    while (solver.time() < end) {
        const double t = solver.time();
        const double vt = t < ramp ? 0.5 * v * (1 - std::cos(std::acos(-1.0) * t / ramp)) : v;
        for (auto i : top) solver.set_velocity(i, 2, -vt);
        solver.step();
    }
    const auto& szz = solver.elements().szz;
    double lower_mean = 0.0, upper_mean = 0.0, worst = 0.0;
    const std::size_t ne = szz.size();
    for (std::size_t e = 0; e < ne; ++e) (e < ne_lower ? lower_mean : upper_mean) += szz[e];
    lower_mean /= static_cast<double>(ne_lower);
    upper_mean /= static_cast<double>(ne - ne_lower);
    for (std::size_t e = 0; e < ne_lower; ++e) worst = std::max(worst, std::abs(szz[e] / lower_mean - 1));
    std::printf("stacked blocks: lower block szz %.1f Pa (worst element %.2f%% off), upper %.1f Pa, "
                "%zu cycles, %zu contact pairs\n",
                lower_mean, 100 * worst, upper_mean, solver.cycles(), solver.surface_contacts()[0].active_pairs());
    // Uniaxial stress E u / H, less the interface's compliance (its springs, scale 10 x the
    // elements' M / h, in series with the 0.02 m of material: about 0.3%).
    const double squeeze = 0.02 - solver.nodes().z[top.front()];
    EXPECT_NEAR(lower_mean / (-m.youngs_modulus * squeeze / 0.02), 1.0, 0.01);
    EXPECT_LT(worst, 0.03);
    EXPECT_NEAR(upper_mean / lower_mean, 1.0, 0.02);
}

}  // namespace
}  // namespace crushpad::fe
