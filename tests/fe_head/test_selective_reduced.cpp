// The selective-reduced (B-bar, mean dilatation) hex8 against the properties it is built for:
// constant strain reproduced on distorted elements, exactly the 6 rigid-body zero-energy modes,
// a volumetric stiffness of rank one (no locking at nu -> 0.5), bending without hourglass
// control, the J2 closed form, energy conservation, and bit-identical results on 1 and 2 threads.
// Stiffness matrices are assembled through the solver itself: a velocity in one dof, one cycle,
// and the corner forces of the next cycle are -K (v dt) (from zero stress, a linear map).
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/error.hpp"
#include "fe_head/head_impact.hpp"
#include "fe_head/solver.hpp"
#include "element_probe.hpp"
#include "fe_test_util.hpp"

namespace crushpad::fe {
namespace {

using test::assemble;
using test::Assembled;
using test::cantilever_ratio;
using test::distorted_element;
using test::eigenvalues;
using test::zero_modes;

constexpr auto selective = ElementFormulation::SelectiveReduced;
constexpr auto one_point = ElementFormulation::OnePoint;


TEST(SelectiveReduced, ASingleDistortedElementHasExactlyTheSixRigidBodyZeroModes) {
    const Model model = distorted_element(test::elastic(1e6, 0.3, 1000.0));
    double asym = 0.0;
    const Eigen::VectorXd sr = eigenvalues(assemble(model, selective).stiffness, &asym);
    const Eigen::VectorXd op_free = eigenvalues(assemble(model, one_point, 0.0).stiffness);
    const Eigen::VectorXd op_hg = eigenvalues(assemble(model, one_point, 0.1).stiffness);
    std::printf("zero-energy modes of one distorted element: selective-reduced %d (smallest "
                "non-zero eigenvalue %.4g of the largest), one-point without hourglass control %d, "
                "with stiffness hourglass control 0.1 %d; K asymmetry %.2e\n",
                zero_modes(sr), sr(6) / sr(23), zero_modes(op_free), zero_modes(op_hg), asym);
    EXPECT_EQ(zero_modes(sr), 6);
    EXPECT_GT(sr(6), 1e-3 * sr(23));  // the softest deformation mode is well clear of zero
    EXPECT_EQ(zero_modes(op_free), 18);  // 6 rigid + 12 hourglass modes: what the option removes
    EXPECT_EQ(zero_modes(op_hg), 6);
    // The forces are the transpose of the B-bar strain operator: K is symmetric.
    EXPECT_LT(asym, 1e-6);
}

// Mean dilatation makes the volumetric stiffness K_bulk V bbar bbar^T, of rank one. As
// nu -> 0.5 exactly one eigenvalue grows with the bulk modulus; the other 23 stay at or below
// the largest eigenvalue of the same element with the same shear modulus and no bulk stiffness
// beyond 2 mu / 3 (nu = 0): eigenvalue interlacing for a rank-one update. A fully integrated
// hex without B-bar would put 7 or more modes on the bulk modulus and lock in bending.
TEST(SelectiveReduced, NearlyIncompressibleElementHasOneVolumetricModeOnly) {
    const double mu = 1e6 / 2.6;
    auto material = [&](double nu) { return test::elastic(2 * mu * (1 + nu), nu, 1000.0); };
    const Eigen::VectorXd soft = eigenvalues(assemble(distorted_element(material(0.0)), selective).stiffness);
    const Eigen::VectorXd stiff = eigenvalues(assemble(distorted_element(material(0.4999)), selective).stiffness);
    const Eigen::VectorXd op = eigenvalues(assemble(distorted_element(material(0.4999)), one_point, 0.1).stiffness);
    const double k_ratio = (1 + 0.4999) / (3 * (1 - 2 * 0.4999)) / (1.0 / 3.0);  // K(0.4999) / K(0)
    std::printf("nu 0.4999 against nu 0 at the same shear modulus (bulk x %.0f): largest eigenvalue "
                "x %.1f, second largest x %.3f; one-point largest / second %.0f, selective-reduced %.0f\n",
                k_ratio, stiff(23) / soft(23), stiff(22) / soft(23), op(23) / op(22), stiff(23) / stiff(22));
    EXPECT_LE(stiff(22), soft(23) * (1 + 1e-6));
    EXPECT_GT(stiff(23), 100 * soft(23));
}

// The stable step of both elements is safe (below 2 / omega_max of the isolated element with its
// lumped masses, for the one-point element with its hourglass springs) at every nu up to 0.4999,
// cube and distorted, and tight for the one-point cube (stable_step.hpp: the bound is exact there
// without springs). The rule it replaced, L / c with the P-wave speed, was above 2 / omega_max by
// x 1.00 (nu 0), 1.36 (0.3), 1.71 (0.49) and 1.73 (0.4999): the cube's pure dilatation has
// omega^2 = 12 K / (rho h^2), the old rule assumed 4 (lambda + 2 mu) / (rho h^2). The B-bar bound
// is loose at low nu (0.52 of the critical step at nu 0, 0.74 at 0.3, 0.98 at 0.49: its deviatoric
// term takes the eight points' gradients, 16/9 of the centre's on a cube).
TEST(SelectiveReduced, StableStepIsBelowTheHighestFrequencyAtAnyPoissonRatio) {
    auto omega_max = [](const Assembled& a) {
        const Eigen::VectorXd s = a.mass.cwiseSqrt().cwiseInverse();
        const Eigen::MatrixXd scaled = s.asDiagonal() * a.stiffness * s.asDiagonal();
        return std::sqrt(eigenvalues(scaled).maxCoeff());
    };
    for (double nu : {0.0, 0.3, 0.49, 0.4999}) {
        for (bool distort : {false, true}) {
            const Material m = test::elastic(1e6, nu, 1000.0);
            const Model model = distort ? distorted_element(m) : test::block_model(0.01, 0.01, 0.01, 1, 1, 1, m);
            const Assembled sr = assemble(model, selective), op = assemble(model, one_point, 0.1);
            const double crit_sr = 2.0 / omega_max(sr), crit_op = 2.0 / omega_max(op);
            std::printf("nu %.4f %s: step / (2 / omega_max): one-point %.3f, selective-reduced %.3f\n", nu,
                        distort ? "distorted" : "cube     ", op.element_time_step / crit_op, sr.element_time_step / crit_sr);
            EXPECT_LE(op.element_time_step, crit_op * (1.0 + 1e-6)) << "one-point, nu " << nu;
            EXPECT_LE(sr.element_time_step, crit_sr * (1.0 + 1e-6)) << "selective-reduced, nu " << nu;
            // Not needlessly short: the one-point cube within 3% (the springs' share is a trace
            // bound), every case within a factor 0.5.
            if (!distort) {
                EXPECT_GT(op.element_time_step, 0.97 * crit_op) << "one-point cube, nu " << nu;
            }
            EXPECT_GT(op.element_time_step, 0.5 * crit_op) << "one-point, nu " << nu;
            EXPECT_GT(sr.element_time_step, 0.5 * crit_sr) << "selective-reduced, nu " << nu;
        }
    }
}

// A free nu 0.49 block excited at random (every node's velocity drawn from a seeded uniform
// distribution, no bulk viscosity, hourglass springs on) at the default safety 0.9: the total
// energy stays at its start value for 4000 cycles (an unstable mode would grow without bound; the
// old rule's step blew this block up). Both elements, regular and distorted meshes.
TEST(SelectiveReduced, AFreeNearlyIncompressibleBlockExcitedAtRandomStaysStable) {
    for (ElementFormulation element : {one_point, selective})
        for (bool distort : {false, true}) {
            Model model = test::block_model(0.03, 0.03, 0.03, 3, 3, 3, test::elastic(1e6, 0.49, 1000.0));
            std::mt19937_64 rng(11);
            std::uniform_real_distribution<double> u(-1.0, 1.0);
            const std::size_t nn = model.mesh.num_nodes();
            if (distort)
                for (std::size_t i = 0; i < nn; ++i) {
                    model.mesh.x[i] += 1.5e-3 * u(rng);
                    model.mesh.y[i] += 1.5e-3 * u(rng);
                    model.mesh.z[i] += 1.5e-3 * u(rng);
                }
            model.vx0.resize(nn);
            model.vy0.resize(nn);
            model.vz0.resize(nn);
            for (std::size_t i = 0; i < nn; ++i) {
                model.vx0[i] = 0.01 * u(rng);
                model.vy0[i] = 0.01 * u(rng);
                model.vz0[i] = 0.01 * u(rng);
            }
            model.controls.element = element;
            model.controls.time_step_safety = 0.9;
            model.controls.bulk_viscosity_linear = 0.0;
            model.controls.bulk_viscosity_quadratic = 0.0;
            Solver solver(model);
            solver.step(true);
            const double start = solver.energies().total();
            double worst = 0.0;
            for (int n = 0; n < 4000; ++n) {
                solver.step(n % 50 == 0);
                if (n % 50 == 0) worst = std::max(worst, std::abs(solver.energies().total() / start - 1.0));
            }
            std::printf("%s %s: %zu cycles of %.3g s, largest energy change %.2e\n",
                        element == selective ? "selective-reduced" : "one-point", distort ? "distorted" : "regular",
                        solver.cycles(), solver.time_step(), worst);
            EXPECT_LT(worst, 1e-3) << (element == selective ? "selective-reduced" : "one-point") << (distort ? " distorted" : "");
        }
}

// Patch test as test_patch.cpp: a linear velocity field on 8 distorted elements gives the same
// stress at every integration point and no force on the free interior node; nu 0.4999 under the
// same field (compression and shear) gives the one-point element's stress: no locking.
void run_patch(double nu) {
    Model model = test::block_model(1.0, 1.0, 1.0, 2, 2, 2, test::elastic(1e6, nu, 1000.0));
    const std::size_t centre = 1 + 3 * (1 + 3 * 1);
    model.mesh.x[centre] += 0.12;
    model.mesh.y[centre] -= 0.08;
    model.mesh.z[centre] += 0.1;
    model.mesh.x[1 + 3 * (0 + 3 * 1)] += 0.07;
    model.mesh.z[1 + 3 * (1 + 3 * 0)] += 0.05;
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
    model.controls.bulk_viscosity_linear = 0.0;
    model.controls.bulk_viscosity_quadratic = 0.0;
    Model sr_model = model;
    sr_model.controls.element = selective;
    Solver sr(sr_model), op(model);
    for (int n = 0; n < 50; ++n) {
        sr.step();
        op.step();
    }
    const PointState& pt = sr.points();
    ASSERT_EQ(pt.sxx.size(), 64u);
    const double scale = std::abs(pt.sxx[0]) + std::abs(pt.szz[0]);
    for (std::size_t p = 1; p < 64; ++p) {
        EXPECT_NEAR(pt.sxx[p], pt.sxx[0], 1e-9 * scale);
        EXPECT_NEAR(pt.syy[p], pt.syy[0], 1e-9 * scale);
        EXPECT_NEAR(pt.szz[p], pt.szz[0], 1e-9 * scale);
        EXPECT_NEAR(pt.sxy[p], pt.sxy[0], 1e-9 * scale);
        EXPECT_NEAR(pt.syz[p], pt.syz[0], 1e-9 * scale);
        EXPECT_NEAR(pt.szx[p], pt.szx[0], 1e-9 * scale);
    }
    EXPECT_NEAR(sr.nodes().vx[centre], model.vx0[centre], 1e-12);
    EXPECT_NEAR(sr.nodes().vy[centre], model.vy0[centre], 1e-12);
    EXPECT_NEAR(sr.nodes().vz[centre], model.vz0[centre], 1e-12);
    // The same step sizes (same rule, same volumes up to the distortion's second order terms)
    // and the same exact stress as the one-point element, and the closed form.
    const auto& el = sr.elements();
    const double t = sr.time() - sr.time_step();
    const double lambda = 1e6 * nu / ((1 + nu) * (1 - 2 * nu)), mu = 1e6 / (2 * (1 + nu));
    const double tr = a[0][0] + a[1][1] + a[2][2];
    std::printf("patch nu %.4f: sxx %.6g (one-point %.6g, closed form %.6g) Pa\n", nu, el.sxx[0],
                op.elements().sxx[0], (lambda * tr + 2 * mu * a[0][0]) * t);
    EXPECT_NEAR(el.sxx[0], (lambda * tr + 2 * mu * a[0][0]) * t, 1e-3 * std::abs(el.sxx[0]));
    EXPECT_NEAR(el.szz[0], (lambda * tr + 2 * mu * a[2][2]) * t, 1e-3 * std::abs(el.szz[0]));
    EXPECT_NEAR(el.sxy[0], mu * (a[0][1] + a[1][0]) * t, 1e-3 * std::abs(el.sxy[0]));
    EXPECT_NEAR(el.syz[0], mu * (a[1][2] + a[2][1]) * t, 1e-3 * std::abs(el.syz[0]));
    for (std::size_t e = 0; e < 8; ++e)
        EXPECT_NEAR(el.szz[e], op.elements().szz[e] * (t / (op.time() - op.time_step())),
                    1e-3 * std::abs(el.szz[e]));
}

TEST(SelectiveReduced, PatchTestOnDistortedElements) { run_patch(0.3); }

TEST(SelectiveReduced, PatchTestNearlyIncompressibleMatchesTheOnePointElement) { run_patch(0.4999); }


// Measured (delta / Timoshenko), L/h 10, square elements in the x-z plane:
//   layers  selective-reduced (nu 0.3 / 0.4999)  one-point, hourglass 0.1 / 0.01
//     1       1.218 / 1.699                        21.5 / 215
//     2       1.040 / 1.079                        1.311 / 1.326
//     4       1.006 / 1.003                        1.060 / 1.062
// With one layer the one-point element bends only through its hourglass control; the
// selective-reduced one is too soft there (mean dilatation removes the volumetric stiffness of
// the linear bending strain, which a single layer cannot pair with the Poisson strain
// through the height) and converges from above. At nu 0.4999 it converges alike: no locking.
TEST(SelectiveReduced, CantileverBendsLikeABeamWithoutHourglassControl) {
    double sr_error[3], op_error[3];
    const int layers[3] = {1, 2, 4};
    for (int i = 0; i < 3; ++i) {
        const int nz = layers[i], nx = 10 * nz;
        const double sr = cantilever_ratio(nx, nz, 0.3, selective, 0.0);
        const double sr_incompressible = cantilever_ratio(nx, nz, 0.4999, selective, 0.0);
        const double op = cantilever_ratio(nx, nz, 0.3, one_point, 0.1);
        const double op_weak = cantilever_ratio(nx, nz, 0.3, one_point, 0.01);
        std::printf("cantilever L/h 10, %2d x %d elements, delta / Timoshenko: selective-reduced %.4f "
                    "(nu 0.4999: %.4f); one-point, stiffness hourglass 0.1 %.4f, 0.01 %.4f\n",
                    nx, nz, sr, sr_incompressible, op, op_weak);
        sr_error[i] = std::abs(sr - 1.0);
        op_error[i] = std::abs(op_weak - 1.0);
        if (nz == 1) {
            EXPECT_GT(op_weak, 10.0);  // bending through the hourglass springs alone
        }
        if (nz == 4) {
            EXPECT_LT(std::abs(sr - 1.0), 0.01);
            EXPECT_LT(std::abs(sr_incompressible - 1.0), 0.01);
        }
    }
    EXPECT_LT(sr_error[1], sr_error[0]);
    EXPECT_LT(sr_error[2], sr_error[1]);
    for (int i = 0; i < 3; ++i) EXPECT_LT(3.0 * sr_error[i], op_error[i]);
}

// Uniaxial compression of one cube at 0.1/s (lateral faces free), as test_single_element.cpp:
// the J2 bilinear curve in true stress against log strain, at every integration point.
TEST(SelectiveReduced, J2UniaxialCompressionFollowsTheBilinearCurve) {
    Material m;
    m.kind = MaterialKind::J2Plastic;
    m.density = 1000.0;
    m.youngs_modulus = 1e6;
    m.poissons_ratio = 0.3;
    m.yield_stress = 1e4;
    m.tangent_modulus = 1e5;
    const double l = 0.01, rate = 0.1;
    Model model = test::block_model(l, l, l, 1, 1, 1, m);
    model.controls.element = selective;
    model.vz0.assign(8, 0.0);
    for (std::size_t i = 0; i < 8; ++i) {
        std::uint8_t f = fix_z;
        if (model.mesh.x[i] == 0.0) f |= fix_x;
        if (model.mesh.y[i] == 0.0) f |= fix_y;
        if (model.mesh.z[i] == l) model.vz0[i] = -rate * l;
        model.fixed[i] = f;
    }
    Solver solver(model);
    const double ey = m.yield_stress / m.youngs_modulus, a_end = -std::log(0.7);
    double worst = 0.0, worst_point = 0.0, lateral = 0.0;
    std::size_t cycles = 0;
    while (solver.nodes().z[4] > 0.7 * l) {
        solver.step();
        ++cycles;
        const double lz = solver.nodes().z[4] - solver.time_step() * solver.nodes().vz[4];
        const double a = -std::log(lz / l);
        const double exact = -(a <= ey ? m.youngs_modulus * a : m.yield_stress + m.tangent_modulus * (a - ey));
        const auto& el = solver.elements();
        if (a > 0.05 * a_end) {  // past the first 5% (the start-up ringing), as test_single_element.cpp
            worst = std::max(worst, std::abs(el.szz[0] - exact) / std::abs(exact));
            for (std::size_t p = 0; p < 8; ++p)
                worst_point = std::max(worst_point, std::abs(solver.points().szz[p] - el.szz[0]) / std::abs(exact));
        }
        lateral = std::max(lateral, std::abs(el.sxx[0]));
    }
    std::printf("J2 uniaxial, selective-reduced: %zu cycles, worst relative stress error %.3e, points "
                "apart by %.1e, largest lateral stress %.3g Pa\n", cycles, worst, worst_point, lateral);
    EXPECT_LT(worst, 0.01);
    EXPECT_LT(worst_point, 1e-9);
    EXPECT_LT(lateral, 2e-3 * m.yield_stress);
    EXPECT_GT(solver.elements().plastic_strain[0], 0.2);
}

// Rigid sphere onto an elastic block (the Hertz case of test_impact_verification.cpp, coarse):
// total energy conserved, and no hourglass energy at all.
TEST(SelectiveReduced, ElasticImpactConservesEnergy) {
    HeadImpactSpec spec;
    spec.padding.length = 0.32;
    spec.padding.width = 0.32;
    spec.padding.quarter_symmetry = true;
    spec.padding.elements_length = 16;
    spec.padding.elements_width = 16;
    spec.padding.grading = 8.0;
    Material block = test::elastic(1e6, 0.3, 100.0);
    spec.padding.layers = {PaddingLayer{0.08, 4, block}, PaddingLayer{0.08, 8, block}};
    spec.headform.radius = 0.05;
    spec.headform.mass = 0.5;
    spec.headform.velocity = {0.0, 0.0, -1.0};
    spec.solver.end_time = 0.03;
    spec.solver.element = selective;
    const HeadImpactResult r = run_head_impact(spec);
    spec.solver.element = one_point;
    const HeadImpactResult op = run_head_impact(spec);
    std::printf("elastic impact, %zu elements: energy error selective-reduced %.3f%% (one-point "
                "%.3f%%), peak force %.2f N (one-point %.2f N), hourglass energy %.3g J (one-point "
                "%.3g J)\n", r.elements, 100 * r.max_energy_error, 100 * op.max_energy_error,
                r.contact_force.max(), op.contact_force.max(), r.energy_hourglass.max(),
                op.energy_hourglass.max());
    EXPECT_LT(r.max_energy_error, 0.01);
    EXPECT_EQ(r.energy_hourglass.max(), 0.0);
    EXPECT_GT(r.energy_internal.max(), 0.5 * 0.5 * 0.5);  // most of the 0.25 J went into the block
    EXPECT_NEAR(r.contact_force.max() / op.contact_force.max(), 1.0, 0.05);
}

// As test_determinism.cpp: above the parallel threshold, 1 and 2 threads give the same bits.
TEST(SelectiveReduced, OneAndTwoThreadsAreBitIdentical) {
    HeadImpactSpec spec;
    spec.padding.length = 0.2;
    spec.padding.width = 0.2;
    spec.padding.element_size = 0.01;
    spec.padding.layers[0].thickness = 0.06;  // 2400 elements, of the seed's J2 foam
    spec.headform.impact_point = {0.013, -0.021};
    spec.headform.velocity = {1.0, 0.5, -11.0};
    spec.contact.friction = 0.3;
    spec.solver.element = selective;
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
    EXPECT_EQ(one.nodes().vz, two.nodes().vz);
    EXPECT_EQ(one.points().szz, two.points().szz);
    EXPECT_EQ(one.points().plastic_strain, two.points().plastic_strain);
    EXPECT_EQ(one.elements().szz, two.elements().szz);
    EXPECT_EQ(one.energies().internal, two.energies().internal);
    EXPECT_EQ(one.impactor().x[2], two.impactor().x[2]);
    EXPECT_GT(one.energies().internal, 0.0);
}

// A corner driven straight down inverts the element at the integration point nearest it first:
// det J there is (l/2)^2 times half the local height 0.622 z6 + 0.378 l (bilinear weights at
// (1/sqrt3, 1/sqrt3)), zero at z6 = -0.6077 l, while the centre's is zero only at z6 = -3 l.
// The error says so and names the one-point element as the way out.
TEST(SelectiveReduced, AnInvertedIntegrationPointStopsTheRunWithAFix) {
    Model model = test::block_model(0.01, 0.01, 0.01, 1, 1, 1, test::elastic(1e6, 0.3, 1000.0));
    model.controls.element = selective;
    model.fixed.assign(8, fix_all);
    model.vz0.assign(8, 0.0);
    model.vz0[6] = -0.1;  // the (+, +, +) corner, driven down 0.3% of l per step
    Solver solver(model);
    try {
        for (int c = 0; c < 100000; ++c) solver.step();
        ADD_FAILURE() << "the element never inverted";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("element 0"), std::string::npos) << what;
        EXPECT_NE(what.find("integration point"), std::string::npos) << what;
        EXPECT_NE(what.find("solver.element"), std::string::npos) << what;
        EXPECT_NEAR(solver.nodes().z[6], -0.6077 * 0.01, 0.01 * 0.01);
    }
}

// Selective mass scaling works through the selective-reduced loop as through the one-point one
// (test_mass_scaling.cpp): crushed elements hold the target step, the energy stays balanced.
TEST(SelectiveReduced, MassScalingHoldsTheStep) {
    HeadImpactSpec spec;
    spec.padding.length = 0.12;
    spec.padding.width = 0.12;
    spec.padding.element_size = 0.01;
    spec.padding.quarter_symmetry = true;
    spec.padding.layers = {PaddingLayer{0.05, 6, material_preset("seed_rigid_foam")}};
    spec.headform.radius = 0.05;
    spec.headform.mass = 2.0;
    spec.headform.velocity = {0.0, 0.0, -3.0};
    spec.solver.end_time = 0.006;
    spec.solver.element = selective;
    const HeadImpactResult r0 = run_head_impact(spec);
    double dt_min = r0.time_step.y[1];
    for (std::size_t k = 1; k < r0.time_step.size(); ++k) dt_min = std::min(dt_min, r0.time_step.y[k]);
    // Below every element's step at the start (nothing scaled then), above the crushed ones'.
    spec.solver.mass_scaling_time_step = 0.9 * r0.time_step.y[1];
    const HeadImpactResult r1 = run_head_impact(spec);
    double dt_min1 = r1.time_step.y[1];
    for (std::size_t k = 1; k < r1.time_step.size(); ++k) dt_min1 = std::min(dt_min1, r1.time_step.y[k]);
    std::printf("selective-reduced with mass scaling: min step %.3g s unscaled (%zu cycles), %.3g s "
                "scaled (%zu cycles), added %.3g g, energy error %.3f%%, peak %.2f g vs %.2f g\n",
                dt_min, r0.cycles, dt_min1, r1.cycles, 1e3 * r1.added_mass, 100 * r1.max_energy_error,
                r1.peak_g, r0.peak_g);
    ASSERT_LT(dt_min, 0.6 * spec.solver.mass_scaling_time_step);  // the case needs scaling
    EXPECT_GT(dt_min1, 0.9 * spec.solver.mass_scaling_time_step);
    EXPECT_GT(r1.added_mass, 0.0);
    EXPECT_LT(r1.max_energy_error, 0.01);
}

}  // namespace
}  // namespace crushpad::fe
