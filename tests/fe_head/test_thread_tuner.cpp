// The thread tuner (thread_tuner.hpp): it takes the faster of the full team and one thread by
// measurement, follows a load that comes and goes, stays out of the way when there is nothing to
// choose; and a solver whose team changes from cycle to cycle gives the same bits as one thread.
#include <gtest/gtest.h>
#include <omp.h>

#include "fe_head/head_impact.hpp"
#include "fe_head/solver.hpp"
#include "fe_head/thread_tuner.hpp"

namespace crushpad::fe {
namespace {

// A fake machine: each cycle costs what `cost(team)` says, on a clock the tuner reads.
struct FakeMachine {
    double now = 0.0;
    double full = 1e-3, single = 3e-3;  // s per cycle
    ThreadTuner tuner{2, true, [this] { return now; }};
    int run(int cycles) {  // returns the cycles the full team ran
        int with_full = 0;
        for (int c = 0; c < cycles; ++c) {
            const bool is_full = tuner.threads() == 2;
            now += is_full ? full : single;
            with_full += is_full;
            tuner.cycle_done();
        }
        return with_full;
    }
};

TEST(ThreadTuner, TakesTheFasterTeamAndFollowsALoadThatComesAndGoes) {
    FakeMachine m;
    // Quiet: two threads are 3 times faster; after the first measurements nearly every cycle has them.
    m.run(200);
    const int quiet = m.run(2000);
    EXPECT_GT(quiet, 0.9 * 2000) << quiet;
    // A busy process arrives: the team of two now takes 5 times one thread's time per cycle.
    m.full = 15e-3;
    m.single = 3e-3;
    m.run(200);
    const int busy = m.run(2000);
    EXPECT_LT(busy, 0.1 * 2000) << busy;
    // It leaves again: one thread's cycles cost what they did, so the tuner finds out at its next
    // measurement (at most exploit_blocks_most blocks of one thread later, 64 x 25 cycles here).
    m.full = 1e-3;
    m.run(64 * 25 + 100);
    EXPECT_GT(m.run(2000), 0.9 * 2000);
    EXPECT_EQ(m.tuner.cycles_full() + m.tuner.cycles_single(), 200 + 2000 + 200 + 2000 + 64 * 25 + 100 + 2000);
}

TEST(ThreadTuner, KeepsTheFullTeamWhenNotAdaptiveAndOneThreadWhenThereIsNoTeam) {
    double now = 0.0;
    ThreadTuner fixed(2, false, [&] { return now; }), lone(1, true, [&] { return now; });
    for (int c = 0; c < 1000; ++c) {
        now += 1e-3;
        EXPECT_EQ(fixed.threads(), 2);
        EXPECT_EQ(lone.threads(), 1);
        fixed.cycle_done();
        lone.cycle_done();
    }
    EXPECT_EQ(fixed.cycles_single(), 0);
}

// Above the parallel threshold, a team that changes every few cycles (as the tuner changes it)
// gives the same bits as one thread all along.
TEST(ThreadTuner, ATeamChangingMidRunGivesTheSameBits) {
    HeadImpactSpec spec;
    spec.padding.length = 0.2;
    spec.padding.width = 0.2;
    spec.padding.element_size = 0.01;
    spec.padding.layers[0].thickness = 0.06;  // 2400 elements
    spec.headform.impact_point = {0.013, -0.021};
    spec.headform.velocity = {1.0, 0.5, -11.0};
    const Model model = build_head_impact_model(spec);
    const int saved = omp_get_max_threads();
    Solver steady(model), switching(model);
    omp_set_num_threads(1);
    for (int c = 0; c < 200; ++c) steady.step(c % 10 == 0);
    for (int c = 0; c < 200; ++c) {
        omp_set_num_threads(c % 7 < 3 ? 1 : 2);
        switching.step(c % 10 == 0);
    }
    omp_set_num_threads(saved);
    EXPECT_EQ(steady.nodes().x, switching.nodes().x);
    EXPECT_EQ(steady.nodes().vz, switching.nodes().vz);
    EXPECT_EQ(steady.elements().szz, switching.elements().szz);
    EXPECT_EQ(steady.energies().internal, switching.energies().internal);
    EXPECT_GT(steady.energies().internal, 0.0);
}

// run_head_impact leaves the caller's thread setting as it found it.
TEST(ThreadTuner, ARunRestoresTheCallersTeam) {
    HeadImpactSpec spec;
    spec.padding.element_size = 0.02;
    spec.solver.end_time = 0.002;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(2);
    const HeadImpactResult r = run_head_impact(spec);
    EXPECT_EQ(omp_get_max_threads(), 2);
    EXPECT_EQ(r.threads, 2);
    spec.solver.threads = 1;
    EXPECT_EQ(run_head_impact(spec).threads, 1);
    EXPECT_EQ(omp_get_max_threads(), 2);
    omp_set_num_threads(saved);
}

}  // namespace
}  // namespace crushpad::fe
