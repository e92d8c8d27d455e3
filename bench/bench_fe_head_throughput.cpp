// Throughput of the explicit solver on a head-impact model: a rigid 4.54 kg sphere at 11 m/s on
// a 0.4 x 0.4 x 0.1 m block of seed rigid foam, quarter symmetry, about 20,000 hex elements.
// Prints cycles, wall time and hex element-cycles per second on 1 and on 2 threads, and the
// process CPU time: on a shared machine wall time includes waiting for a core, CPU time does not.
// Then the same for the selective-reduced hex (solver.element = "selective_reduced"), a fifth of
// the cycles: its cost per element is several times the one-point element's.
// Run: build/<dir>/bench/bench_fe_head_throughput [cycles]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>

#include "fe_head/head_impact.hpp"
#include "fe_head/solver.hpp"

namespace {

// Runs `cycles` cycles of the model on 1 and on 2 threads and prints the throughput.
void measure(const crushpad::fe::Model& model, int cycles) {
    using namespace crushpad::fe;
    for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        Solver solver(model);
        const std::clock_t cpu_start = std::clock();
        const auto start = std::chrono::steady_clock::now();
        for (int c = 0; c < cycles; ++c) solver.step(c % 10 == 0);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
        const double work = static_cast<double>(model.mesh.num_elements()) * cycles;
        std::printf("  threads %d: %d cycles to t = %.3f ms, wall %.3f s, %.3f M element-cycles/s "
                    "(wall); CPU %.3f s, %.3f M element-cycles per CPU-second\n",
                    threads, cycles, 1e3 * solver.time(), wall, work / wall / 1e6, cpu,
                    work / cpu / 1e6);
    }
}

}  // namespace

int main(int argc, char** argv) {
    using namespace crushpad::fe;
    const int cycles = argc > 1 ? std::atoi(argv[1]) : 2000;
    HeadImpactSpec spec;
    spec.padding.length = 0.4;
    spec.padding.width = 0.4;
    spec.padding.quarter_symmetry = true;
    spec.padding.elements_length = 58;  // 29 x 29 per quarter
    spec.padding.elements_width = 58;
    spec.padding.layers = {PaddingLayer{0.1, 24, material_preset("seed_rigid_foam")}};
    spec.headform.velocity = {0.0, 0.0, -11.0};
    validate(spec);
    Model model = build_head_impact_model(spec);
    std::printf("model: %zu elements, %zu nodes, %zu contact faces\n", model.mesh.num_elements(),
                model.mesh.num_nodes(), model.contact_faces.size());
    std::printf("one-point hex8:\n");
    measure(model, cycles);
    std::printf("selective-reduced hex8:\n");
    model.controls.element = ElementFormulation::SelectiveReduced;
    measure(model, std::max(1, cycles / 5));
    return 0;
}
