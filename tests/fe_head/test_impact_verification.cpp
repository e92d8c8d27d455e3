// Impacts against closed forms: a flat rigid plate onto ideal padding (constant force, stopping
// distance, HIC of the rectangular pulse) through the public run_head_impact(), and a rigid sphere
// onto an elastic block (Hertz impact theory, energy conservation, hourglass share) on the model
// build_head_impact_model() makes, run by fe::Solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/hic.hpp"
#include "core/units.hpp"
#include "fe_head/head_impact.hpp"
#include "fe_head/solver.hpp"

namespace crushpad::fe {
namespace {

TEST(FlatImpactOnIdealPadding, ConstantForceStoppingDistanceAndHic) {
    HeadImpactSpec spec;
    spec.padding.length = 0.1;
    spec.padding.width = 0.1;
    spec.padding.element_size = 0.01;
    spec.padding.quarter_symmetry = true;
    Material ideal = material_preset("seed_ideal_padding");
    ideal.crush_stress = 0.2e6;
    spec.padding.layers = {PaddingLayer{0.06, 0, ideal}};
    spec.headform.kind = HeadformKind::FlatPlate;
    spec.headform.mass = 5.0;
    spec.headform.velocity = {0.0, 0.0, -5.0};
    spec.solver.end_time = 0.03;
    // Bulk viscosity adds q ~ rho0 v (C1 c + C0 v) / (1 - eps) to the crush stress of the element
    // being crushed: 4% growing to 18% of sigma_c with the defaults here. The closed form has no
    // such term, so it is switched off (its effect is in the report).
    spec.solver.bulk_viscosity_linear = 0.0;
    spec.solver.bulk_viscosity_quadratic = 0.0;
    const HeadImpactResult r = run_head_impact(spec);

    const double area = 0.01, force = ideal.crush_stress * area;
    const double m = 5.0, v = 5.0;
    const double stop = m * v * v / (2.0 * force);
    const double duration = m * v / force;
    const double a_g = force / m / core::standard_gravity;
    const double hic = duration * std::pow(a_g, 2.5);

    // Mean force over the middle 80% of the pulse.
    double sum = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < r.contact_force.size(); ++k) {
        const double t = r.contact_force.t[k];
        if (t > 0.1 * duration && t < 0.9 * duration) {
            sum += r.contact_force.y[k];
            ++count;
        }
    }
    const double mean_force = sum / count;
    // The ideal pulse is the crush phase: up to the stop (head velocity 0). After it the padding
    // gives back its small elastic energy (a rebound of ~ sqrt(sigma_c eps_el V / m)), which the
    // closed form, all energy absorbed, does not have.
    std::size_t k_stop = 0;
    while (k_stop + 1 < r.head_vz.size() && r.head_vz.y[k_stop] < 0.0) ++k_stop;
    const core::HicResult crush_hic = core::hic(r.head_a.cropped(0.0, r.head_vz.t[k_stop]));
    std::printf("flat plate on ideal padding: force %.1f N (sigma_c A %.1f, %+.2f%%), stop %.5f m "
                "(exact %.5f, %+.2f%%), HIC %.2f (rectangular pulse %.2f, %+.2f%%), cycles %zu\n",
                mean_force, force, 100 * (mean_force / force - 1), r.max_crush, stop,
                100 * (r.max_crush / stop - 1), crush_hic.hic, hic, 100 * (crush_hic.hic / hic - 1),
                r.cycles);
    // The contact penalty is proportional to each node's tributary area, so the plate presses the
    // face uniformly (written: force -0.1%, stop +0.2%, HIC +0.3%). With a penalty in the square
    // of the area the face's edge nodes were pressed at half the interior pressure, the uneven load
    // drove hourglass modes in the locked-up elements, and each locked element added about 0.2%
    // of sigma_c A to the force (+1.4% in all, HIC +2.6%).
    EXPECT_NEAR(mean_force / force, 1.0, 0.02);
    EXPECT_NEAR(r.max_crush / stop, 1.0, 0.02);
    EXPECT_NEAR(crush_hic.hic / hic, 1.0, 0.02);
    EXPECT_LT(r.max_energy_error, 0.01);
}

// Hertz impact of a rigid sphere on an elastic half-space (Johnson, Contact Mechanics, 11.4):
// delta_m = (15 m v^2 / (16 E* sqrt R))^(2/5), F_max = 4/3 E* sqrt(R) delta_m^1.5,
// t_c = 2.9432 delta_m / v, contact radius a = sqrt(R delta_m). Here R 0.05 m, 0.5 kg, 0.1 m/s
// onto E 1 MPa, nu 0.3, rho 100: delta_m 0.817 mm, a 6.39 mm (a/R 0.13, small strain), F_max
// 7.65 N, t_c 24.0 ms.
//
// The block is built so that the modelling errors are small against the discretization error of
// the meshes tested (bench/bench_fe_head_hertz.cpp changes each source alone, on N = 3):
// - base: a layer of depth h bonded to a rigid base is stiffer than the half-space, about
//   1 + 0.88 a/h at nu 0.3 (Dimitriadis et al. 2002): F_max +0.9%, t_c -0.7% at 50 a deep, and
//   +4.6%, -3.3% at the 10 a of the former test block (v 1 m/s), whose peak-force error therefore
//   sat near +2% on every mesh: the base's stiffening plus a softening that shrank with the mesh.
//   The FE's changes with depth match the closed form's: 10 a -> 25 a to 0.05%, 50 a -> 100 a
//   at rho 10 (quasi-static) to 0.02%;
// - sides: free at 50 a; 100 a changes F_max by +0.2% (a block deeper than wide softens as a
//   column: at 10 a wide, -8%);
// - dynamics: rho 100 (P-wave transit of the depth 2.8 ms, t_c 24 ms); rho 10 changes F_max by
//   +0.5% and t_c by -0.2%;
// - penalty (solver.penalty_scale 1, the default): the stiffness of the element under each node,
//   so the penalty gap is proportional to the element thickness: a discretization error of this
//   contact, and the largest one here (it softens: at N = 3, -2.3% of the -2.0% F_max error and
//   +4.5% of the +5.3% t_c error, from penalty_scale 1, 2, 3).
// The mesh is uniform, a / N, out to 1.5 a under the impact point and grows by 30% per element
// beyond, to 50 a in width and depth (graded_line cannot make a uniform core, so the model's
// nodes are moved onto these lines). The force is the impactor's at every cycle, so no output
// sampling enters the peak or the duration. Written (N elements per contact radius; N = 6 and 8
// from the bench):
//    N  elements   F_max    t_c
//    2     3375   -2.74%  +8.17%
//    3     5832   -2.01%  +5.28%
//    4     8000   -1.40%  +3.69%
//    6    15625   -0.77%  +2.13%
//    8    24389   -0.39%  +1.29%
// about first order in 1 / N; from N = 6 and 8 the limits are near +0.7% and -1.2%, the size of
// the modelling errors above, so beyond N ~ 10 the F_max error would pass zero and stop falling.
struct HertzRun {
    double peak_force_error, duration_error, energy_error, hourglass_share;
};

// Grid line from 0 to length: a / per_radius out to 1.5 a, then 30% larger per element (the
// graded part stretched by less than one step to end at length).
std::vector<double> contact_line(double a, int per_radius, double length) {
    const double h = a / per_radius, growth = 1.3;
    std::vector<double> sizes(static_cast<std::size_t>(3 * per_radius / 2 + per_radius % 2), h);
    const double rest = length - static_cast<double>(sizes.size()) * h;
    std::vector<double> graded;
    double sum = 0.0;
    for (double s = h * growth; sum + s <= rest; s *= growth) {
        graded.push_back(s);
        sum += s;
    }
    for (double g : graded) sizes.push_back(g * rest / sum);
    std::vector<double> coords{0.0};
    for (double d : sizes) coords.push_back(coords.back() + d);
    coords.back() = length;
    return coords;
}

HertzRun hertz(int per_radius) {
    const double radius = 0.05, m = 0.5, v = 0.1, youngs = 1e6, nu = 0.3;
    const double es = youngs / (1 - nu * nu);
    const double dm = std::pow(15 * m * v * v / (16 * es * std::sqrt(radius)), 0.4);
    const double fmax = 4.0 / 3.0 * es * std::sqrt(radius) * std::pow(dm, 1.5);
    const double tc = 2.9432 * dm / v;
    const double a = std::sqrt(radius * dm), size = 50 * a;

    const std::vector<double> xs = contact_line(a, per_radius, size);
    const auto n = static_cast<int>(xs.size()) - 1;
    HeadImpactSpec spec;
    spec.padding.length = 2 * size;
    spec.padding.width = 2 * size;
    spec.padding.quarter_symmetry = true;
    spec.padding.elements_length = 2 * n;
    spec.padding.elements_width = 2 * n;
    Material block;
    block.kind = MaterialKind::Elastic;
    block.density = 100.0;
    block.youngs_modulus = youngs;
    block.poissons_ratio = nu;
    spec.padding.layers = {PaddingLayer{size, n, block}};
    spec.headform.radius = radius;
    spec.headform.mass = m;
    spec.headform.velocity = {0.0, 0.0, -v};
    validate(spec);
    Model model = build_head_impact_model(spec);
    // Node (i, j, k) is i + (n + 1) (j + (n + 1) k), k = 0 on the base; the same line in x, y
    // and in depth below the face.
    const auto n1 = xs.size();
    for (std::size_t k = 0; k < n1; ++k)
        for (std::size_t j = 0; j < n1; ++j)
            for (std::size_t i = 0; i < n1; ++i) {
                const std::size_t node = i + n1 * (j + n1 * k);
                model.mesh.x[node] = xs[i];
                model.mesh.y[node] = xs[j];
                model.mesh.z[node] = size - xs[n1 - 1 - k];
            }

    Solver solver(model);
    const double e0 = 0.5 * 0.25 * m * v * v;  // the quarter model
    double peak = 0.0, t_end = -1.0, t_prev = 0.0, energy_error = 0.0, max_internal = 0.0;
    HertzRun out{};
    while (solver.time() < 2 * tc && t_end < 0.0) {
        const bool energies = solver.cycles() % 20 == 0;
        solver.step(energies);
        const ImpactorSample& s = solver.impactor_sample();
        const double f = 4 * s.force[2];
        peak = std::max(peak, f);
        if (peak > 0.0 && f == 0.0) t_end = 0.5 * (t_prev + s.time);  // left between two cycles
        t_prev = s.time;
        if (energies) {
            const Energies& e = solver.energies();
            energy_error = std::max(energy_error, std::abs(e.total() - e0) / e0);
            if (e.internal > max_internal) {  // hourglass share at the peak of internal energy
                max_internal = e.internal;
                out.hourglass_share = e.hourglass / e.internal;
            }
        }
    }
    out.peak_force_error = peak / fmax - 1.0;
    out.duration_error = t_end / tc - 1.0;
    out.energy_error = energy_error;
    std::printf("Hertz, %d elements per contact radius (%zu elements, %zu cycles): peak force %.3f N "
                "(Hertz %.3f, %+.2f%%), duration %.3f ms (Hertz %.3f, %+.2f%%), energy error %.3f%%, "
                "hourglass %.2f%% of internal\n",
                per_radius, model.mesh.num_elements(), solver.cycles(), peak, fmax,
                100 * out.peak_force_error, 1e3 * t_end, 1e3 * tc, 100 * out.duration_error,
                100 * out.energy_error, 100 * out.hourglass_share);
    return out;
}

TEST(SphereOnElasticBlock, HertzPeakForceAndDurationConvergeWithEnergyConserved) {
    const HertzRun coarse = hertz(2), medium = hertz(3), fine = hertz(4);
    EXPECT_LT(std::abs(fine.peak_force_error), std::abs(medium.peak_force_error));
    EXPECT_LT(std::abs(medium.peak_force_error), std::abs(coarse.peak_force_error));
    EXPECT_LT(std::abs(fine.duration_error), std::abs(medium.duration_error));
    EXPECT_LT(std::abs(medium.duration_error), std::abs(coarse.duration_error));
    for (const auto& run : {coarse, medium, fine}) {
        EXPECT_LT(std::abs(run.peak_force_error), 0.10);
        EXPECT_LT(std::abs(run.duration_error), 0.10);
        EXPECT_LT(run.energy_error, 0.01);
        EXPECT_LT(run.hourglass_share, 0.05);
    }
}

}  // namespace
}  // namespace crushpad::fe
