// Impacts against closed forms: a flat rigid plate onto ideal padding (constant force, stopping
// distance, HIC of the rectangular pulse) and a rigid sphere onto an elastic block (Hertz impact
// theory, energy conservation, hourglass share), through the public run_head_impact().
#include <gtest/gtest.h>

#include <cmath>

#include "core/hic.hpp"
#include "core/units.hpp"
#include "fe_head/head_impact.hpp"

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
// t_c = 2.9432 delta_m / v. The block is 10 contact radii deep and wide, light (rho 100) so that
// its wave transit time is a tenth of the contact time (the theory is quasi-static).
struct HertzRun {
    double peak_force_error, duration_error, energy_error, hourglass_share;
};

HertzRun hertz(int elements_per_edge) {
    HeadImpactSpec spec;
    spec.padding.length = 0.32;
    spec.padding.width = 0.32;
    spec.padding.quarter_symmetry = true;
    spec.padding.elements_length = 2 * elements_per_edge;
    spec.padding.elements_width = 2 * elements_per_edge;
    spec.padding.grading = 8.0;
    Material block;
    block.kind = MaterialKind::Elastic;
    block.density = 100.0;
    block.youngs_modulus = 1e6;
    block.poissons_ratio = 0.3;
    spec.padding.layers = {PaddingLayer{0.08, elements_per_edge / 2, block},
                           PaddingLayer{0.08, elements_per_edge, block}};
    spec.headform.radius = 0.05;
    spec.headform.mass = 0.5;
    spec.headform.velocity = {0.0, 0.0, -1.0};
    spec.solver.end_time = 0.03;
    const HeadImpactResult r = run_head_impact(spec);

    const double es = 1e6 / (1 - 0.09), radius = 0.05, m = 0.5, v = 1.0;
    const double dm = std::pow(15 * m * v * v / (16 * es * std::sqrt(radius)), 0.4);
    const double fmax = 4.0 / 3.0 * es * std::sqrt(radius) * std::pow(dm, 1.5);
    const double tc = 2.9432 * dm / v;
    double first = -1.0, last = -1.0;
    for (std::size_t k = 0; k < r.contact_force.size(); ++k)
        if (r.contact_force.y[k] > 0.0) {
            if (first < 0.0) first = r.contact_force.t[k];
            last = r.contact_force.t[k];
        }
    // hourglass share at the peak of internal energy
    std::size_t kmax = 0;
    for (std::size_t k = 0; k < r.energy_internal.size(); ++k)
        if (r.energy_internal.y[k] > r.energy_internal.y[kmax]) kmax = k;
    HertzRun out;
    out.peak_force_error = r.contact_force.max() / fmax - 1.0;
    out.duration_error = (last - first) / tc - 1.0;
    out.energy_error = r.max_energy_error;
    out.hourglass_share = r.energy_hourglass.y[kmax] / r.energy_internal.y[kmax];
    std::printf("Hertz, %2d elements per quarter edge (%zu elements, %zu cycles): peak force %.1f N "
                "(Hertz %.1f, %+.2f%%), duration %.2f ms (Hertz %.2f, %+.2f%%), energy error %.3f%%, "
                "hourglass %.2f%% of internal\n",
                elements_per_edge, r.elements, r.cycles, r.contact_force.max(), fmax,
                100 * out.peak_force_error, 1e3 * (last - first), 1e3 * tc,
                100 * out.duration_error, 100 * out.energy_error, 100 * out.hourglass_share);
    return out;
}

TEST(SphereOnElasticBlock, HertzPeakForceAndDurationConvergeWithEnergyConserved) {
    const HertzRun coarse = hertz(8), medium = hertz(12), fine = hertz(16);
    // The contact duration converges to Hertz (+2.8%, +1.5%, +0.2% when written). The peak
    // force is within 2-3% on every mesh (+2.0%, +1.9%, +2.8%) without a trend: it converges to
    // the force of this finite block (10 contact radii deep on a fixed base, and not quite
    // quasi-static), a little stiffer than the half-space of the theory. So only the duration is
    // asked to fall here.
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
