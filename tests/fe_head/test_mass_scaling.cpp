// Selective mass scaling (solver.mass_scaling_time_step): crushed foam elements flatten and would
// shrink the stable step many times over; with scaling they get just enough mass to keep the
// chosen step. It must hold the step, keep the energy balance (the kinetic energy given to the
// added mass is booked), change the head's response little while the added mass is small, and
// change nothing at all when no element needs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fe_head/head_impact.hpp"

namespace crushpad::fe {
namespace {

HeadImpactSpec crushing_impact() {
    HeadImpactSpec spec;
    spec.padding.length = 0.12;
    spec.padding.width = 0.12;
    spec.padding.element_size = 0.01;
    spec.padding.quarter_symmetry = true;
    spec.padding.layers = {PaddingLayer{0.05, 6, material_preset("seed_ideal_padding")}};
    spec.headform.radius = 0.05;
    spec.headform.mass = 2.0;
    spec.headform.velocity = {0.0, 0.0, -6.0};
    spec.solver.end_time = 0.012;
    return spec;
}

double min_step(const HeadImpactResult& r) {
    double m = r.time_step.y[1];
    for (std::size_t k = 1; k < r.time_step.size(); ++k) m = std::min(m, r.time_step.y[k]);
    return m;
}

TEST(MassScaling, HoldsTheStepKeepsTheBalanceAndTheHeadResponse) {
    const HeadImpactSpec plain = crushing_impact();
    const HeadImpactResult r0 = run_head_impact(plain);
    const double dt_first = r0.time_step.y[1];
    HeadImpactSpec scaled = plain;
    scaled.solver.mass_scaling_time_step = 0.7 * dt_first;
    const HeadImpactResult r1 = run_head_impact(scaled);
    std::printf("mass scaling: step %.3g s at first, unscaled min %.3g s (%zu cycles), scaled min "
                "%.3g s (%zu cycles); added %.3g g (%.2f%% of the head); HIC %.1f vs %.1f, max "
                "crush %.5f vs %.5f m; energy error %.3f%% vs %.3f%%\n",
                dt_first, min_step(r0), r0.cycles, min_step(r1), r1.cycles, 1e3 * r1.added_mass,
                100 * r1.added_mass / plain.headform.mass, r1.hic.hic, r0.hic.hic, r1.max_crush,
                r0.max_crush, 100 * r1.max_energy_error, 100 * r0.max_energy_error);
    // The case needs it: unscaled, the crushed elements take the step well below the target.
    ASSERT_LT(min_step(r0), 0.5 * scaled.solver.mass_scaling_time_step);
    // The elements hold the target; the contact springs, combined with it, may take off a little.
    EXPECT_GT(min_step(r1), 0.9 * scaled.solver.mass_scaling_time_step);
    EXPECT_LT(static_cast<double>(r1.cycles), 0.6 * static_cast<double>(r0.cycles));
    EXPECT_GT(r1.added_mass, 0.0);
    EXPECT_LT(r1.added_mass, 0.02 * plain.headform.mass);
    EXPECT_LT(r1.max_energy_error, 0.01);
    EXPECT_GT(r1.energy_mass_scaling.y.back(), 0.0);
    EXPECT_NEAR(r1.hic.hic / r0.hic.hic, 1.0, 0.03);
    EXPECT_NEAR(r1.max_crush / r0.max_crush, 1.0, 0.02);
}

TEST(MassScaling, ATargetBelowEveryElementsStepChangesNothing) {
    HeadImpactSpec spec = crushing_impact();
    spec.solver.end_time = 0.002;  // before the elements crush
    const HeadImpactResult r0 = run_head_impact(spec);
    spec.solver.mass_scaling_time_step = 1e-3 * r0.time_step.y[1];
    const HeadImpactResult r1 = run_head_impact(spec);
    EXPECT_EQ(r1.added_mass, 0.0);
    ASSERT_EQ(r0.head_a.size(), r1.head_a.size());
    for (std::size_t k = 0; k < r0.head_a.size(); ++k) ASSERT_EQ(r0.head_a.y[k], r1.head_a.y[k]) << k;
}

TEST(MassScaling, RefusesANegativeStep) {
    HeadImpactSpec spec = crushing_impact();
    spec.solver.mass_scaling_time_step = -1e-6;
    try {
        validate(spec);
        FAIL() << "accepted a negative mass-scaling step";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("solver.mass_scaling_time_step"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace crushpad::fe
