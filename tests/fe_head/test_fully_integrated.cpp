// The fully integrated hex8 without mean dilatation (ElementFormulation::FullyIntegrated, the C3D8
// of CalculiX and Abaqus) against what it is: exact for constant strain on distorted elements,
// exactly the 6 rigid-body zero modes, a safe stable step, and volumetric locking as nu -> 0.5
// (seven stiff volumetric modes where the B-bar element has one; a cantilever and a head strike
// on a nu 0.49 J2 foam far too stiff), with energy conserved and bit-identical threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "fe_head/head_impact.hpp"
#include "fe_head/solver.hpp"
#include "element_probe.hpp"
#include "fe_test_util.hpp"

namespace crushpad::fe {
namespace {

using test::assemble;
using test::Assembled;
using test::eigenvalues;

constexpr auto full = ElementFormulation::FullyIntegrated;
constexpr auto selective = ElementFormulation::SelectiveReduced;

TEST(FullyIntegrated, ASingleDistortedElementHasExactlyTheSixRigidBodyZeroModes) {
    double asym = 0.0;
    const Eigen::VectorXd k = eigenvalues(assemble(test::distorted_element(test::elastic(1e6, 0.3, 1000.0)), full).stiffness, &asym);
    EXPECT_EQ(test::zero_modes(k), 6);
    EXPECT_LT(asym, 1e-6);
}

// Full integration samples the volumetric strain at 8 points; the divergence of a trilinear field
// spans {1, xi, eta, zeta, xi eta, eta zeta, zeta xi}, so 7 independent volumetric constraints
// stiffen as K grows, against the B-bar element's one (its mean dilatation). That is the locking.
TEST(FullyIntegrated, NearlyIncompressibleElementHasSevenStiffVolumetricModes) {
    const double mu = 1e6 / 2.6;
    auto material = [&](double nu) { return test::elastic(2 * mu * (1 + nu), nu, 1000.0); };
    const Eigen::VectorXd soft = eigenvalues(assemble(test::distorted_element(material(0.0)), full).stiffness);
    const Eigen::VectorXd stiff = eigenvalues(assemble(test::distorted_element(material(0.4999)), full).stiffness);
    const Eigen::VectorXd bbar = eigenvalues(assemble(test::distorted_element(material(0.4999)), selective).stiffness);
    auto stiff_modes = [&](const Eigen::VectorXd& e) {
        int n = 0;
        for (Eigen::Index i = 0; i < e.size(); ++i) n += e(i) > 100.0 * soft(23);
        return n;
    };
    std::printf("nu 0.4999 at nu 0's shear modulus: modes above 100 x the nu 0 largest: fully integrated %d, "
                "selective-reduced %d\n", stiff_modes(stiff), stiff_modes(bbar));
    EXPECT_EQ(stiff_modes(stiff), 7);
    EXPECT_EQ(stiff_modes(bbar), 1);
}

// Safe at every nu (below 2 / omega_max of the isolated element with its lumped masses), and
// within a factor 0.5 of it.
TEST(FullyIntegrated, StableStepIsBelowTheHighestFrequencyAtAnyPoissonRatio) {
    for (double nu : {0.0, 0.3, 0.49, 0.4999})
        for (bool distort : {false, true}) {
            const Material m = test::elastic(1e6, nu, 1000.0);
            const Model model = distort ? test::distorted_element(m) : test::block_model(0.01, 0.01, 0.01, 1, 1, 1, m);
            const Assembled a = assemble(model, full);
            const Eigen::VectorXd s = a.mass.cwiseSqrt().cwiseInverse();
            const Eigen::MatrixXd scaled = s.asDiagonal() * a.stiffness * s.asDiagonal();
            const double critical = 2.0 / std::sqrt(eigenvalues(scaled).maxCoeff());
            std::printf("nu %.4f %s: fully integrated step / (2 / omega_max) %.3f\n", nu,
                        distort ? "distorted" : "cube     ", a.element_time_step / critical);
            EXPECT_LE(a.element_time_step, critical * (1.0 + 1e-6)) << "nu " << nu;
            EXPECT_GT(a.element_time_step, 0.5 * critical) << "nu " << nu;
        }
}

// A linear velocity field on 8 distorted elements: the same stress at all 64 points, the closed
// form's, and no force on the free interior node (the element passes the patch test).
TEST(FullyIntegrated, PatchTestOnDistortedElements) {
    const double nu = 0.3;
    Model model = test::block_model(1.0, 1.0, 1.0, 2, 2, 2, test::elastic(1e6, nu, 1000.0));
    const std::size_t centre = 1 + 3 * (1 + 3 * 1);
    model.mesh.x[centre] += 0.12;
    model.mesh.y[centre] -= 0.08;
    model.mesh.z[centre] += 0.1;
    model.mesh.x[1 + 3 * (0 + 3 * 1)] += 0.07;
    const double a[3][3] = {{-1e-3, 2e-4, 0.0}, {1e-4, 5e-4, -3e-4}, {2e-4, 0.0, -8e-4}};
    const std::size_t nn = model.mesh.num_nodes();
    model.vx0.resize(nn);
    model.vy0.resize(nn);
    model.vz0.resize(nn);
    for (std::size_t i = 0; i < nn; ++i) {
        const double p[3] = {model.mesh.x[i], model.mesh.y[i], model.mesh.z[i]};
        model.vx0[i] = a[0][0] * p[0] + a[0][1] * p[1] + a[0][2] * p[2];
        model.vy0[i] = a[1][0] * p[0] + a[1][1] * p[1] + a[1][2] * p[2];
        model.vz0[i] = a[2][0] * p[0] + a[2][1] * p[1] + a[2][2] * p[2];
        if (i != centre) model.fixed[i] = fix_all;
    }
    model.controls.element = full;
    model.controls.bulk_viscosity_linear = 0.0;
    model.controls.bulk_viscosity_quadratic = 0.0;
    Solver solver(model);
    for (int n = 0; n < 50; ++n) solver.step();
    const PointState& pt = solver.points();
    ASSERT_EQ(pt.szz.size(), 64u);
    const double t = solver.time() - solver.time_step();
    const double lambda = 1e6 * nu / ((1 + nu) * (1 - 2 * nu)), mu = 1e6 / (2 * (1 + nu));
    const double tr = a[0][0] + a[1][1] + a[2][2];
    const double sxx = (lambda * tr + 2 * mu * a[0][0]) * t, szz = (lambda * tr + 2 * mu * a[2][2]) * t;
    const double sxy = mu * (a[0][1] + a[1][0]) * t;
    for (std::size_t p = 0; p < 64; ++p) {
        EXPECT_NEAR(pt.sxx[p], sxx, 1e-3 * std::abs(sxx));
        EXPECT_NEAR(pt.szz[p], szz, 1e-3 * std::abs(szz));
        EXPECT_NEAR(pt.sxy[p], sxy, 1e-3 * std::abs(sxy));
    }
    EXPECT_NEAR(solver.nodes().vx[centre], model.vx0[centre], 1e-12);
    EXPECT_NEAR(solver.nodes().vz[centre], model.vz0[centre], 1e-12);
}

// The plane-strain cantilever of test_selective_reduced.cpp (L/h 10, 40 x 4 elements): at nu 0.3
// within a few percent of Timoshenko (a fully integrated linear hex in bending is a little stiff),
// at nu 0.4999 locked, where the B-bar element is not.
TEST(FullyIntegrated, CantileverLocksAsNuApproachesOneHalf) {
    const double full_03 = test::cantilever_ratio(40, 4, 0.3, full, 0.0);
    const double full_incompressible = test::cantilever_ratio(40, 4, 0.4999, full, 0.0);
    const double bbar_incompressible = test::cantilever_ratio(40, 4, 0.4999, selective, 0.0);
    std::printf("cantilever 40 x 4, delta / Timoshenko: fully integrated nu 0.3 %.4f, nu 0.4999 %.4f; "
                "selective-reduced nu 0.4999 %.4f\n", full_03, full_incompressible, bbar_incompressible);
    EXPECT_GT(full_03, 0.8);
    EXPECT_LT(full_03, 1.0);
    EXPECT_LT(full_incompressible, 0.5 * full_03);
    EXPECT_NEAR(bbar_incompressible, 1.0, 0.01);
}

// A rigid sphere onto a coarse block of a nu 0.49 J2 foam (the seed's kind of padding): the
// locked element crushes far less than the B-bar element under the same blow, with both runs'
// energy balanced and no hourglass energy.
TEST(FullyIntegrated, LocksUnderJ2FlowOnAHeadStrike) {
    HeadImpactSpec spec;
    spec.padding.length = 0.3;
    spec.padding.width = 0.3;
    spec.padding.element_size = 0.025;
    spec.padding.quarter_symmetry = true;
    Material foam = material_preset("seed_rigid_foam");
    foam.youngs_modulus = 2e6;
    foam.yield_stress = 50e3;
    spec.padding.layers = {PaddingLayer{0.15, 0, foam}};
    spec.headform.radius = 0.1;
    spec.headform.mass = 4.54;
    spec.headform.velocity = {0.0, 0.0, -5.0};
    spec.solver.end_time = 0.06;
    spec.solver.element = full;
    const HeadImpactResult locked = run_head_impact(spec);
    spec.solver.element = selective;
    const HeadImpactResult bbar = run_head_impact(spec);
    std::printf("sphere at 5 m/s on 25 mm nu 0.49 J2 foam: crush fully integrated %.1f mm, selective-reduced "
                "%.1f mm; peak %.1f g vs %.1f g; energy error %.2f%% / %.2f%%\n", 1e3 * locked.max_crush,
                1e3 * bbar.max_crush, locked.peak_g, bbar.peak_g, 100 * locked.max_energy_error,
                100 * bbar.max_energy_error);
    EXPECT_LT(locked.max_crush, 0.8 * bbar.max_crush);
    EXPECT_GT(locked.peak_g, 1.2 * bbar.peak_g);
    EXPECT_LT(locked.max_energy_error, 0.02);
    EXPECT_EQ(locked.energy_hourglass.max(), 0.0);
}

// As test_determinism.cpp: above the parallel threshold, 1 and 2 threads give the same bits.
TEST(FullyIntegrated, OneAndTwoThreadsAreBitIdentical) {
    HeadImpactSpec spec;
    spec.padding.length = 0.2;
    spec.padding.width = 0.2;
    spec.padding.element_size = 0.01;
    spec.padding.layers[0].thickness = 0.06;
    spec.headform.impact_point = {0.013, -0.021};
    spec.headform.velocity = {1.0, 0.5, -11.0};
    spec.solver.element = full;
    const Model model = build_head_impact_model(spec);
    auto run = [&](int threads) {
        omp_set_num_threads(threads);
        Solver solver(model);
        for (int c = 0; c < 150; ++c) solver.step(c % 10 == 0);
        return solver;
    };
    const Solver one = run(1), two = run(2);
    omp_set_num_threads(omp_get_num_procs());
    EXPECT_EQ(one.nodes().x, two.nodes().x);
    EXPECT_EQ(one.points().szz, two.points().szz);
    EXPECT_EQ(one.energies().internal, two.energies().internal);
    EXPECT_GT(one.energies().internal, 0.0);
}

}  // namespace
}  // namespace crushpad::fe
