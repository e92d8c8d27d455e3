// Exact parameter derivatives: the model run with ceres::Jet scalars against central finite
// differences of double runs, for the lumbar load and the head acceleration mid-pulse; and the
// Jet run's values equal to the double run's bit for bit, at every sample, for the bushing and
// the flexible spine and a stroking seat pan (occupant/jet_arithmetic.hpp says how).
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <cmath>
#include <string>

#include "core/pulses.hpp"
#include "core/units.hpp"
#include "occupant/definition.hpp"
#include "occupant/simulate.hpp"

namespace occ = crushpad::occupant;
using Jet = ceres::Jet<double, 3>;

TEST(OccupantDerivatives, JetMatchesFiniteDifferences) {
    occ::SledSpec spec = occ::SledSpec::from_pulse(occ::load_builtin_dummy("hybrid2_50th"),
        crushpad::core::triangular_pulse("19 g", 19 * crushpad::core::standard_gravity, 0.05, 31 * 0.3048,
                                         60 * crushpad::core::pi / 180));
    const occ::ModelDefinition m = occ::define_model(spec);
    const occ::ParameterSet set = occ::parameter_set(spec);
    const std::vector<std::string> names = {"lumbar.axial_stiffness", "seat_pan.stiffness_scale", "neck.flexion_damping"};
    occ::Integration run;
    run.settle_time = 0.05;
    run.duration = 0.055;
    const std::size_t at = 500;  // t = 0.05 s, the pulse peak

    std::vector<Jet> jp;
    for (double v : set.values()) jp.emplace_back(v);
    for (std::size_t k = 0; k < names.size(); ++k) jp[set.index(names[k])].v[static_cast<int>(k)] = 1.0;
    const auto jet = occ::simulate<Jet>(m, run, jp);
    ASSERT_GT(jet.size(), at);

    for (std::size_t k = 0; k < names.size(); ++k) {
        const std::size_t i = set.index(names[k]);
        const double h = 1e-5 * set.values()[i];
        std::vector<double> plus = set.values(), minus = set.values();
        plus[i] += h;
        minus[i] -= h;
        const auto a = occ::simulate<double>(m, run, plus);
        const auto b = occ::simulate<double>(m, run, minus);
        const double fd_lumbar = (a[at].lumbar_compression - b[at].lumbar_compression) / (2 * h);
        const double fd_head = (a[at].head_acc.x() - b[at].head_acc.x()) / (2 * h);
        const double ad_lumbar = jet[at].lumbar_compression.v[static_cast<int>(k)];
        const double ad_head = jet[at].head_acc.x().v[static_cast<int>(k)];
        EXPECT_NEAR(ad_lumbar, fd_lumbar, 1e-4 * std::abs(fd_lumbar) + 1e-9) << names[k];
        EXPECT_NEAR(ad_head, fd_head, 1e-4 * std::abs(fd_head) + 1e-9) << names[k];
        EXPECT_NE(ad_lumbar, 0.0) << names[k] << " has no effect on the lumbar load";
    }
}

namespace {

// Every sample's coordinates and channels of a Jet run against the double run, bit for bit.
void expect_values_bit_identical(const occ::SledSpec& spec, const std::string& what) {
    const occ::ModelDefinition m = occ::define_model(spec);
    const occ::ParameterSet set = occ::parameter_set(spec);
    occ::Integration run;
    run.settle_time = 0.05;
    run.duration = 0.1;
    std::vector<Jet> jp;
    for (double v : set.values()) jp.emplace_back(v);
    jp[set.index("lumbar.axial_stiffness")].v[0] = 1.0;  // a derivative part that is not zero
    const auto jet = occ::simulate<Jet>(m, run, jp);
    const auto dbl = occ::simulate<double>(m, run, set.values());
    ASSERT_EQ(jet.size(), dbl.size()) << what;
    std::size_t differing = 0, first = jet.size();
    for (std::size_t i = 0; i < jet.size(); ++i) {
        bool same = jet[i].lumbar_compression.a == dbl[i].lumbar_compression &&
                    jet[i].lumbar_shear.a == dbl[i].lumbar_shear && jet[i].lumbar_moment.a == dbl[i].lumbar_moment &&
                    jet[i].head_acc.x().a == dbl[i].head_acc.x() && jet[i].head_acc.y().a == dbl[i].head_acc.y() &&
                    jet[i].pan_stroke.a == dbl[i].pan_stroke;
        for (int j = 0; j < occ::dof_count; ++j) same = same && jet[i].q[static_cast<std::size_t>(j)].a == dbl[i].q[static_cast<std::size_t>(j)];
        for (std::size_t b = 0; b < dbl[i].belt.size(); ++b) same = same && jet[i].belt[b].a == dbl[i].belt[b];
        for (std::size_t c = 0; c < dbl[i].contact.size(); ++c) same = same && jet[i].contact[c].a == dbl[i].contact[c];
        if (!same && differing++ == 0) first = i;
    }
    EXPECT_EQ(differing, 0u) << what << ": " << differing << " of " << jet.size()
                             << " samples differ from the double run, the first at sample " << first;
}

occ::SledSpec seed_19g() {
    return occ::SledSpec::from_pulse(occ::load_builtin_dummy("hybrid2_50th"),
        crushpad::core::triangular_pulse("19 g", 19 * crushpad::core::standard_gravity, 0.05, 31 * 0.3048,
                                         60 * crushpad::core::pi / 180));
}

}  // namespace

TEST(OccupantDerivatives, JetValuesAreTheDoubleRunsBitForBit) {
    expect_values_bit_identical(seed_19g(), "bushing spine");
    occ::SledSpec flexible = seed_19g();
    flexible.lumbar_model = occ::LumbarModel::Flexible;
    expect_values_bit_identical(flexible, "flexible spine");
    occ::SledSpec stroking = seed_19g();
    stroking.parameters["seat_pan.stroke_load"] = 4000.0;
    expect_values_bit_identical(stroking, "stroking seat pan");
}
