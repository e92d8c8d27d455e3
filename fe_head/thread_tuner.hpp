#pragma once
// The team size of the solver's parallel loops, chosen while the run goes by measured speed (issue
// 15: on a shared machine a second thread made runs up to 8.7 times slower).
//
// Why: each cycle has four parallel loops, each ending at a barrier. When another process holds a
// core, one of our threads is often descheduled for a whole time slice (milliseconds) while the
// other waits at the barrier: a cycle of 0.2 ms then takes a slice. No thread count is right for
// every machine state, so the run measures both: a block of cycles with the full team, a block
// with one thread, then the faster for a longer stretch, and again, so a load that comes or goes
// is followed within about a second. Results do not depend on it: every loop gives the same bits
// at any thread count (each element and node writes its own entries; reductions are min and or).
#include <functional>

namespace crushpad::fe {

class ThreadTuner {
public:
    /// A wall clock in seconds (steady); tests pass their own.
    using Clock = std::function<double()>;

    /// `max_threads`: the full team (1: nothing to tune, threads() is always 1). `adaptive`
    /// false keeps the full team.
    explicit ThreadTuner(int max_threads, bool adaptive = true, Clock clock = {});

    /// The team for the next cycle.
    int threads() const { return current_; }
    /// The full team.
    int team() const { return max_; }
    /// Call after each cycle: ends a measuring block when it has enough cycles and time, and
    /// picks the next team.
    void cycle_done();

    /// Cycles run with the full team and with one thread so far.
    long cycles_full() const { return cycles_full_; }
    long cycles_single() const { return cycles_single_; }

    /// A block ends after this many cycles and this much time at the least (s), or after
    /// long_block_seconds whatever its cycles (a slow team's measurement stays short).
    static constexpr int block_cycles = 25;
    static constexpr double block_seconds = 0.02;
    static constexpr double long_block_seconds = 0.1;
    /// Blocks run with the faster team between two measurements: the first, doubled each time
    /// the same team wins again, up to the last (a steady machine is measured less often).
    static constexpr int exploit_blocks_first = 24;
    static constexpr int exploit_blocks_most = 64;
    /// A block of the chosen team this much slower than its measurement (a load arrived) starts
    /// a new measurement at once.
    static constexpr double slowdown_remeasure = 1.5;

private:
    enum class Phase { MeasureFull, MeasureSingle, Exploit };
    void start_block();

    int max_;
    bool adaptive_;
    Clock clock_;
    Phase phase_ = Phase::MeasureFull;
    int current_ = 1;
    int cycles_in_block_ = 0, blocks_left_ = 0, exploit_blocks_ = exploit_blocks_first, last_choice_ = 0;
    double block_start_ = 0.0, per_cycle_full_ = 0.0, per_cycle_chosen_ = 0.0;
    long cycles_full_ = 0, cycles_single_ = 0;
};

/// Sets omp_set_num_threads for a scope and restores the caller's setting after it.
class ScopedTeam {
public:
    ScopedTeam();
    ~ScopedTeam();
    ScopedTeam(const ScopedTeam&) = delete;
    ScopedTeam& operator=(const ScopedTeam&) = delete;
    /// The team of the next parallel regions of this thread.
    void set(int threads);

private:
    int saved_, current_;
};

}  // namespace crushpad::fe
