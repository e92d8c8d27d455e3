// Throughput of the explicit solver with the deformable hex head: the seed's rigid-foam study
// geometry (0.4 x 0.4 x 0.3 m block of seed rigid foam, 12.5 mm elements, a quarter modelled)
// struck at 36 ft/s by a 4.54 kg deformable sphere of radius 82.5 mm (seed_head material,
// elements_radius 6), and the same block under the rigid sphere for comparison. Prints cycles,
// wall and CPU time, hex element-cycles per second, and the share of a cycle the node-to-surface
// contact costs (the deformable run against the rigid one, per element-cycle), on 1 thread.
// Run: build/<dir>/bench/bench_fe_head_deformable [cycles]
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "fe_head/head_impact.hpp"
#include "fe_head/solver.hpp"

namespace {

using namespace crushpad::fe;

struct Timing {
    double wall, cpu, rate;
};

Timing run(const HeadImpactSpec& spec, int cycles, const char* name) {
    const Model model = build_head_impact_model(spec);
    Solver solver(model);
    const std::clock_t cpu_start = std::clock();
    const auto start = std::chrono::steady_clock::now();
    for (int c = 0; c < cycles; ++c) solver.step(c % 10 == 0);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    const double work = static_cast<double>(model.mesh.num_elements()) * cycles;
    std::size_t pairs = 0, builds = 0;
    for (const auto& pass : solver.surface_contacts()) {
        pairs += pass.active_pairs();
        builds += pass.builds();
    }
    std::printf("%-10s %zu elements, %zu nodes: %d cycles to t = %.3f ms (dt %.3g s), wall %.3f s, %.3f M "
                "element-cycles/s (wall); CPU %.3f s, %.3f M element-cycles per CPU-second; contact pairs at the "
                "end %zu, bucket rebuilds %zu\n",
                name, model.mesh.num_elements(), model.mesh.num_nodes(), cycles, 1e3 * solver.time(),
                solver.time_step(), wall, work / wall / 1e6, cpu, work / cpu / 1e6, pairs, builds);
    return {wall, cpu, work / cpu};
}

}  // namespace

int main(int argc, char** argv) {
    const int cycles = argc > 1 ? std::atoi(argv[1]) : 3000;
    omp_set_num_threads(1);
    HeadImpactSpec spec;
    spec.padding.length = 0.4;
    spec.padding.width = 0.4;
    spec.padding.element_size = 0.0125;
    spec.padding.quarter_symmetry = true;
    spec.padding.layers = {PaddingLayer{0.3, 24, material_preset("seed_rigid_foam")}};
    spec.headform.velocity = {0.0, 0.0, -10.9728};
    validate(spec);
    const Timing rigid = run(spec, cycles, "rigid");
    spec.headform.kind = HeadformKind::DeformableSphere;
    spec.headform.elements_radius = 6;
    validate(spec);
    const Timing deformable = run(spec, cycles, "deformable");
    std::printf("deformable head: %.1f%% fewer element-cycles per CPU-second than the rigid headform on the same "
                "padding (the node-to-surface contact, the head's sampling and its elements' share)\n",
                100.0 * (1.0 - deformable.rate / rigid.rate));
    return 0;
}
