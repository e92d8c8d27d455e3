// Threads on a shared machine (issue 15): the first milliseconds of seed_ideal_padding (6,144
// one-point elements, a quarter modelled) on 1 thread, on 2 threads with the team fixed
// (solver.adaptive_threads = false), and on 2 threads with the thread tuner (the default), first
// as the machine is, then with busy-loop processes beside it. Prints the median wall and CPU time
// of each and the share of cycles the tuner ran on one thread; the load average before each set.
// The target: 2 threads never slower than 1 when another process holds a core.
// Run: build/<dir>/bench/bench_fe_head_shared_machine [end time in ms, default 8] [repeats, default 3]
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "fe_head/head_impact.hpp"

namespace {

using namespace crushpad::fe;

struct Timing {
    double wall = 0.0, cpu = 0.0, single_share = 0.0;
};

Timing run_once(HeadImpactSpec spec, int threads, bool adaptive) {
    spec.solver.threads = threads;
    spec.solver.adaptive_threads = adaptive;
    const std::clock_t cpu0 = std::clock();
    const auto t0 = std::chrono::steady_clock::now();
    const HeadImpactResult r = run_head_impact(spec);
    Timing t;
    t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t.cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
    t.single_share = r.cycles > 0 ? static_cast<double>(r.cycles_one_thread) / static_cast<double>(r.cycles) : 0.0;
    return t;
}

Timing median(const HeadImpactSpec& spec, int threads, bool adaptive, int repeats) {
    std::vector<Timing> t;
    for (int i = 0; i < repeats; ++i) t.push_back(run_once(spec, threads, adaptive));
    std::sort(t.begin(), t.end(), [](const Timing& a, const Timing& b) { return a.wall < b.wall; });
    return t[t.size() / 2];
}

double load_average() {
    double l = -1.0;
    if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
        if (std::fscanf(f, "%lf", &l) != 1) l = -1.0;
        std::fclose(f);
    }
    return l;
}

void measure_set(const HeadImpactSpec& spec, int repeats, const char* condition) {
    std::printf("%s (load average %.2f):\n", condition, load_average());
    const Timing one = median(spec, 1, false, repeats);
    const Timing fixed = median(spec, 2, false, repeats);
    const Timing tuned = median(spec, 2, true, repeats);
    std::printf("  1 thread:              wall %7.2f s, CPU %7.2f s\n", one.wall, one.cpu);
    std::printf("  2 threads, fixed team: wall %7.2f s, CPU %7.2f s  (%.2f x the 1-thread wall)\n", fixed.wall, fixed.cpu,
                fixed.wall / one.wall);
    std::printf("  2 threads, tuned:      wall %7.2f s, CPU %7.2f s  (%.2f x the 1-thread wall; %.0f%% of cycles on one thread)\n",
                tuned.wall, tuned.cpu, tuned.wall / one.wall, 100.0 * tuned.single_share);
    std::fflush(stdout);
}

std::vector<pid_t> start_busy_loops(int n) {
    std::vector<pid_t> pids;
    for (int i = 0; i < n; ++i) {
        const pid_t p = fork();
        if (p == 0) {
            volatile unsigned long x = 0;
            for (;;) x = x + 1;
        }
        if (p > 0) pids.push_back(p);
    }
    return pids;
}

void stop(const std::vector<pid_t>& pids) {
    for (pid_t p : pids) kill(p, SIGKILL);
    for (pid_t p : pids) waitpid(p, nullptr, 0);
}

}  // namespace

int main(int argc, char** argv) {
    const double end_ms = argc > 1 ? std::atof(argv[1]) : 8.0;
    const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
    HeadImpactSpec spec;  // seed_ideal_padding.toml's model
    spec.headform.mass = 4.54;
    spec.headform.radius = 0.0825;
    spec.headform.velocity = {0.0, 0.0, -36 * 0.3048};
    spec.padding.length = 0.4;
    spec.padding.width = 0.4;
    spec.padding.element_size = 0.0125;
    spec.padding.quarter_symmetry = true;
    spec.padding.layers = {PaddingLayer{0.3, 24, material_preset("seed_ideal_padding")}};
    spec.solver.end_time = end_ms * 1e-3;
    spec.solver.mass_scaling_time_step = 2e-6;
    validate(spec);
    std::printf("seed_ideal_padding's model, first %.1f ms, median of %d runs; %ld cores online\n", end_ms, repeats,
                sysconf(_SC_NPROCESSORS_ONLN));
    measure_set(spec, repeats, "as the machine is");
    for (int busy : {1, 2}) {
        const std::vector<pid_t> pids = start_busy_loops(busy);
        char what[64];
        std::snprintf(what, sizeof what, "with %d busy-loop process%s beside it", busy, busy > 1 ? "es" : "");
        measure_set(spec, repeats, what);
        stop(pids);
    }
    return 0;
}
