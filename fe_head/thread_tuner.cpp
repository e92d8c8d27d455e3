#include "fe_head/thread_tuner.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>

namespace crushpad::fe {

namespace {
double steady_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ThreadTuner::ThreadTuner(int max_threads, bool adaptive, Clock clock)
    : max_(max_threads > 1 ? max_threads : 1),
      adaptive_(adaptive && max_ > 1),
      clock_(clock ? std::move(clock) : Clock(steady_seconds)),
      current_(max_) {
    start_block();
}

void ThreadTuner::start_block() {
    cycles_in_block_ = 0;
    block_start_ = clock_();
}

void ThreadTuner::cycle_done() {
    (current_ == max_ ? cycles_full_ : cycles_single_) += 1;
    if (!adaptive_) return;
    if (++cycles_in_block_ < 2) return;  // no block ends before 2 cycles: spare the clock
    const double elapsed = clock_() - block_start_;
    const bool enough = (cycles_in_block_ >= block_cycles && elapsed >= block_seconds) ||
                        (cycles_in_block_ >= 2 && elapsed >= long_block_seconds);
    if (!enough) return;
    const double per_cycle = elapsed / cycles_in_block_;
    switch (phase_) {
        case Phase::MeasureFull:
            per_cycle_full_ = per_cycle;
            phase_ = Phase::MeasureSingle;
            current_ = 1;
            break;
        case Phase::MeasureSingle:
            // The full team only when it is faster: on a quiet machine it wins by its speed-up,
            // beside a busy process one thread usually does.
            current_ = per_cycle_full_ < per_cycle ? max_ : 1;
            per_cycle_chosen_ = std::min(per_cycle_full_, per_cycle);
            exploit_blocks_ = current_ == last_choice_ ? std::min(2 * exploit_blocks_, exploit_blocks_most) : exploit_blocks_first;
            last_choice_ = current_;
            phase_ = Phase::Exploit;
            blocks_left_ = exploit_blocks_;
            break;
        case Phase::Exploit:
            if (per_cycle > slowdown_remeasure * per_cycle_chosen_) {  // a load arrived: measure now, from scratch
                exploit_blocks_ = exploit_blocks_first;
                last_choice_ = 0;
                blocks_left_ = 0;
            }
            if (--blocks_left_ <= 0) {
                phase_ = Phase::MeasureFull;
                current_ = max_;
            }
            break;
    }
    start_block();
}

ScopedTeam::ScopedTeam() : saved_(omp_get_max_threads()), current_(saved_) {}

ScopedTeam::~ScopedTeam() {
    if (current_ != saved_) omp_set_num_threads(saved_);
}

void ScopedTeam::set(int threads) {
    if (threads == current_) return;
    omp_set_num_threads(threads);
    current_ = threads;
}

}  // namespace crushpad::fe
