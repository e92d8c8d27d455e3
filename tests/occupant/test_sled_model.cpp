// The sled test as a core::Model: parameters set by key (setup keys and named model parameters),
// the responses it declares, and exact Jet derivatives of responses and histories that agree with
// central finite differences of double runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/parameters.hpp"
#include "core/units.hpp"
#include "occupant/sled_model.hpp"

namespace occ = crushpad::occupant;
namespace core = crushpad::core;

namespace {

occ::SledSetup short_19g() {
    occ::SledSetup s;
    s.pulse_peak = 19.0 * core::standard_gravity;
    s.pulse_time_to_peak = 0.05;
    s.pulse_delta_v = 31.0 * core::foot_in_metre;
    s.pitch = 60.0 * core::pi / 180.0;
    s.settle_time = 0.05;
    s.duration = 0.12;
    return s;
}

TEST(SledModel, ParametersAreTheSetupKeysAndTheNamedModelParameters) {
    const occ::SledModel m(short_19g(), "19 g");
    EXPECT_EQ(m.kind(), "sled");
    bool peak = false, lumbar = false;
    for (const auto& [key, info] : m.parameters()) {
        peak = peak || key == "pulse.peak";
        lumbar = lumbar || key == "lumbar.axial_stiffness";
    }
    EXPECT_TRUE(peak);
    EXPECT_TRUE(lumbar);
    EXPECT_EQ(m.parameter("pulse.peak").dimension, core::Dimension::Acceleration);
    EXPECT_EQ(m.parameter("lap_belt.slack").dimension, core::Dimension::Length);
    EXPECT_DOUBLE_EQ(m.base_value("pulse.peak"), 19.0 * core::standard_gravity);
    try {
        m.parameter("lumbar.axial_stifness");
        ADD_FAILURE();
    } catch (const core::ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("did you mean 'lumbar.axial_stiffness'"), std::string::npos) << e.what();
    }
    // A point is checked where it is set.
    core::ParameterPoint p;
    p.numbers = {{"lumbar.axial_stiffness", -1.0}};
    EXPECT_THROW(m.check(p), core::ParameterError);
    p.numbers = {{"pulse.yaw", 0.2}};
    try {
        m.check(p);
        ADD_FAILURE();
    } catch (const core::ParameterError& e) {
        EXPECT_EQ(e.key(), "pulse.yaw");
    }
    // The responses declared are the ones evaluate() returns.
    p.numbers = {{"pulse.peak", 15.0 * core::standard_gravity}};
    const core::ModelOutput out = m.evaluate(p);
    for (const core::ResponseInfo& r : m.responses()) EXPECT_TRUE(out.scalars.count(r.name)) << r.name;
    EXPECT_EQ(out.scalars.size(), m.responses().size());
    EXPECT_NO_THROW(out.history("lumbar_compression_lbf"));
}

// Exact derivatives of a model against central finite differences of its double runs, at a base
// point: responses, and histories at a few instants mid-pulse.
void expect_derivatives_match(const occ::SledModel& m, const std::vector<std::string>& wrt, const core::ParameterPoint& base) {
    const core::ModelOutput exact = m.evaluate_with_derivatives(base, wrt);
    const core::ModelOutput fd = core::finite_difference_derivatives(m, base, wrt, 1e-5);
    // Central differences carry round-off of about eps |value| / h, h = 1e-5 |x|: the floor of
    // the comparison, 100 times above it.
    std::vector<double> x;
    for (const std::string& name : wrt) {
        double v = m.base_value(name);
        for (const auto& [key, value] : base.numbers)
            if (key == name) v = value;
        x.push_back(v);
    }
    auto floor = [&](double value, std::size_t j) { return 1e-9 * std::abs(value) / std::abs(x[j]); };
    // The values are the double run's, bit for bit.
    const core::ModelOutput plain = m.evaluate(base);
    EXPECT_EQ(exact.scalars.at("lumbar_lb"), plain.scalars.at("lumbar_lb"));
    for (const char* channel : {"lumbar_compression_lbf", "lumbar_shear_lbf", "head_ar_g"}) {
        const auto& a = exact.history(channel).y;
        const auto& b = plain.history(channel).y;
        ASSERT_EQ(a.size(), b.size());
        EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0) << channel;
    }
    for (const char* response : {"lumbar_lb", "head_g", "chest_g", "pelvis_g", "lap_belt_lb", "hic"}) {
        for (std::size_t j = 0; j < wrt.size(); ++j) {
            const double a = exact.scalar_derivatives.at(response)[j], f = fd.scalar_derivatives.at(response)[j];
            EXPECT_NEAR(a, f, 2e-3 * std::abs(f) + floor(plain.scalars.at(response), j))
                << response << " / " << wrt[j];
        }
    }
    for (const char* channel : {"lumbar_compression_lbf", "head_ar_g", "chest_ar_g", "lap_belt_lbf"}) {
        const auto& de = exact.history_derivatives.at(channel);
        const auto& df = fd.history_derivatives.at(channel);
        for (std::size_t j = 0; j < wrt.size(); ++j)
            for (std::size_t k : {300u, 500u, 700u, 900u}) {
                EXPECT_NEAR(de[j][k], df[j][k], 2e-3 * std::abs(df[j][k]) + floor(plain.history(channel).y[k], j))
                    << channel << " / " << wrt[j] << " at sample " << k;
            }
    }
    // Parameters that move the lumbar load do so.
    EXPECT_NE(exact.scalar_derivatives.at("lumbar_lb")[0], 0.0);
}


TEST(SledModel, JetDerivativesOfResponsesAndHistoriesMatchFiniteDifferences) {
    const occ::SledModel m(short_19g(), "19 g");
    core::ParameterPoint base;
    base.numbers = {{"lap_belt.slack", 0.01}};  // off its bound of 0, so central differences stay in range
    expect_derivatives_match(m, {"lumbar.axial_stiffness", "seat_pan.stiffness_scale", "neck.flexion_damping",
                                 "lap_belt.slack", "lumbar.axial_damping"}, base);
}

// The same with the flexible spine: the column's properties are differentiated through its
// implicit equilibrium (LumbarColumn::evaluate), the committed warm start is the double run's.
TEST(SledModel, FlexibleSpineJetDerivativesMatchFiniteDifferences) {
    occ::SledSetup setup = short_19g();
    setup.lumbar_model = "flexible";
    const occ::SledModel m(setup, "19 g flexible");
    core::ParameterPoint base;
    base.numbers = {{"lap_belt.slack", 0.01}};
    expect_derivatives_match(m, {"lumbar.column.axial_rigidity", "lumbar.column.bending_stiffness",
                                 "lumbar.column.shear_rigidity", "lumbar.column.viscous_time",
                                 "lumbar.column.cable_pretension", "seat_pan.stiffness_scale", "lap_belt.slack"}, base);
}

TEST(SledModel, OnlyNamedModelParametersAreDifferentiable) {
    const occ::SledModel m(short_19g(), "19 g");
    const auto names = m.differentiable_parameters();
    EXPECT_NE(std::find(names.begin(), names.end(), "lumbar.axial_stiffness"), names.end());
    EXPECT_EQ(std::find(names.begin(), names.end(), "pulse.peak"), names.end());
    EXPECT_THROW(m.evaluate_with_derivatives({}, {"pulse.peak"}), core::ParameterError);
}

}  // namespace

TEST(SledModel, PelvisFleshScaleMultipliesThePelvisFleshOnly) {
    occ::SledSetup s = short_19g();
    s.data_set = "child_3yo";
    const occ::SledSpec base = occ::sled_spec(s);
    s.pelvis_flesh_scale = 2.5;
    const occ::SledSpec scaled = occ::sled_spec(s);
    const auto& f0 = base.dummy.segments[occ::Pelvis].flesh;
    const auto& f1 = scaled.dummy.segments[occ::Pelvis].flesh;
    ASSERT_EQ(f0.y.size(), f1.y.size());
    for (std::size_t i = 0; i < f0.y.size(); ++i) EXPECT_EQ(f1.y[i], 2.5 * f0.y[i]);
    EXPECT_EQ(f1.x, f0.x);
    EXPECT_EQ(scaled.dummy.segments[occ::Head].flesh.y, base.dummy.segments[occ::Head].flesh.y);
    // As a model parameter (a setup key, so finite differences): it changes the seated response.
    const occ::SledModel m(short_19g(), "19 g");
    EXPECT_EQ(m.base_value("occupant.pelvis_flesh_scale"), 1.0);
    core::ParameterPoint p;
    p.numbers = {{"occupant.pelvis_flesh_scale", 0.0}};
    EXPECT_THROW(m.check(p), core::ParameterError);
}
