// crushpad crush, pendulum, --help and usage errors.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/crush.hpp"
#include "core/units.hpp"
#include "studies/runner/results/version.hpp"
#include "test_support.hpp"

namespace crushpad::studies {
namespace {

using testing::cli;

constexpr double g = core::standard_gravity;

nlohmann::json json_of(const testing::CliResult& r) {
    EXPECT_EQ(r.code, 0) << r.err;
    return nlohmann::json::parse(r.out);
}

TEST(CliCrush, Eq34ClosedForm) {
    const auto j = json_of(cli({"crush", "--velocity", "36 ft/s", "--json"}));
    const double v = 36 * 0.3048;
    const double closed = std::pow(v, 8.0 / 3.0) * std::cbrt(1.0 / (8.0 * 1000.0 * 1000.0 * std::pow(g, 5)));
    EXPECT_NEAR(j["crush_m"].get<double>(), closed, 1e-12);
    EXPECT_DOUBLE_EQ(j["crush_m"].get<double>(), core::min_crush_ideal(v, 1000.0));
    EXPECT_NEAR(j["crush_in"].get<double>(), closed / 0.0254, 1e-10);
    // The rectangular pulse: T = 2 dx / v, A = v / (g T), and T A^2.5 is the limit.
    const double duration = 2 * closed / v;
    EXPECT_NEAR(j["duration_s"].get<double>(), duration, 1e-12);
    EXPECT_NEAR(j["acceleration_g"].get<double>(), v / (g * duration), 1e-9);
    EXPECT_NEAR(duration * std::pow(j["acceleration_g"].get<double>(), 2.5), 1000.0, 1e-6);
}

TEST(CliCrush, ChildLimitAndCappedWindow) {
    const auto child = json_of(cli({"crush", "--velocity", "11 m/s", "--hic", "1200", "--json"}));
    EXPECT_DOUBLE_EQ(child["crush_m"].get<double>(), core::min_crush_ideal(11.0, 1200.0));
    // At 50 ft/s the ideal pulse is longer than 15 ms, so HIC15 counts only w A^2.5:
    // dx = v^2 / (2 g) (w / HIC)^0.4.
    const double v = 50 * 0.3048;
    const auto capped = json_of(cli({"crush", "--velocity", "50 ft/s", "--window", "15 ms", "--json"}));
    const double closed = v * v / (2 * g) * std::pow(0.015 / 1000.0, 0.4);
    EXPECT_NEAR(capped["crush_m"].get<double>(), closed, 1e-12);
    EXPECT_GT(capped["duration_s"].get<double>(), 0.015);
    EXPECT_LT(capped["crush_m"].get<double>(), core::min_crush_ideal(v, 1000.0));
    EXPECT_EQ(capped["window"], "15ms");
}

TEST(CliCrush, TextOutput) {
    const auto r = cli({"crush", "--velocity", "36 ft/s"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.rfind("minimum crush 0.06", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("(36.0 ft/s)"), std::string::npos) << r.out;
}

TEST(CliCrush, BadInputNamesTheProblem) {
    const struct {
        std::vector<std::string> args;
        std::string message;
    } cases[] = {
        {{"crush", "--velocity", "36 furlongs"}, "--velocity \"36 furlongs\": "},
        {{"crush", "--velocity", "36"}, "--velocity \"36\": "},
        {{"crush", "--velocity", "11 kPa"}, "--velocity \"11 kPa\": "},
        {{"crush", "--velocity", "-3 m/s"}, "the impact velocity must be positive"},
        {{"crush", "--velocity", "36 ft/s", "--hic", "-5"}, "--hic -5: the HIC limit must be positive"},
        {{"crush", "--velocity", "36 ft/s", "--hic", "lots"}, "--hic"},
        {{"crush", "--velocity", "36 ft/s", "--window", "36 furlongs"}, "HIC window \"36 furlongs\" is not understood"},
        {{"crush"}, "--velocity is required"},
    };
    for (const auto& c : cases) {
        const auto r = cli(c.args);
        EXPECT_NE(r.code, 0) << c.message;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << "expected \"" << c.message << "\" in: " << r.err;
    }
    // The unit error lists what would be valid.
    EXPECT_NE(cli({"crush", "--velocity", "36 furlongs"}).err.find("ft/s"), std::string::npos);
}

TEST(CliPendulum, VelocityFromAngleIsEq41) {
    const auto j = json_of(cli({"pendulum", "--length", "19 ft", "--angle", "30 deg", "--json"}));
    const double l = 19 * 0.3048, theta = 30 * core::pi / 180;
    const double v = std::sqrt(2 * g * l * (1 - std::cos(theta)));
    EXPECT_NEAR(j["velocity_m_s"].get<double>(), v, 1e-12);
    EXPECT_NEAR(j["velocity_ft_s"].get<double>(), v / 0.3048, 1e-10);
    EXPECT_NEAR(j["angle_deg"].get<double>(), 30.0, 1e-12);
    EXPECT_NEAR(j["length_m"].get<double>(), l, 1e-12);
}

TEST(CliPendulum, AngleFromVelocityInvertsEq41) {
    const auto j = json_of(cli({"pendulum", "--length", "19 ft", "--velocity", "36 ft/s", "--json"}));
    const double l = 19 * 0.3048, v = 36 * 0.3048;
    EXPECT_NEAR(j["angle_rad"].get<double>(), std::acos(1 - v * v / (2 * g * l)), 1e-10);
    const auto text = cli({"pendulum", "--length", "19 ft", "--velocity", "36 ft/s"});
    ASSERT_EQ(text.code, 0) << text.err;
    EXPECT_NE(text.out.find("impact velocity 10.9728 m/s (36.000 ft/s)"), std::string::npos) << text.out;
}

TEST(CliPendulum, BadInputNamesTheProblem) {
    const struct {
        std::vector<std::string> args;
        std::string message;
    } cases[] = {
        {{"pendulum", "--length", "19 ft"}, "give exactly one of --angle"},
        {{"pendulum", "--length", "19 ft", "--angle", "30 deg", "--velocity", "3 m/s"}, "give exactly one of --angle"},
        {{"pendulum", "--length", "19 furlongs", "--angle", "30 deg"}, "--length \"19 furlongs\": "},
        {{"pendulum", "--length", "19 ft", "--angle", "30 parsecs"}, "--angle \"30 parsecs\": "},
        {{"pendulum", "--length", "1 m", "--velocity", "100 m/s"}, "crushpad pendulum: error: "},
        {{"pendulum", "--angle", "30 deg"}, "--length is required"},
    };
    for (const auto& c : cases) {
        const auto r = cli(c.args);
        EXPECT_NE(r.code, 0) << c.message;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << "expected \"" << c.message << "\" in: " << r.err;
    }
}

TEST(Cli, HelpEverywhere) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"--help"}, {"hic", "--help"}, {"crush", "--help"}, {"pendulum", "--help"},
          {"filter", "--help"}, {"run", "--help"}, {"schema", "--help"}}) {
        const auto r = cli(args);
        EXPECT_EQ(r.code, 0) << args.front();
        EXPECT_NE(r.out.find("Usage"), std::string::npos) << args.front() << ": " << r.out;
    }
    EXPECT_NE(cli({"--help"}).out.find("pendulum"), std::string::npos);
    EXPECT_NE(cli({"hic", "--help"}).out.find("--resultant"), std::string::npos);
}

TEST(Cli, UsageErrorsExitNonZero) {
    const auto none = cli({});
    EXPECT_NE(none.code, 0);
    EXPECT_NE(none.err.find("subcommand"), std::string::npos) << none.err;
    const auto unknown = cli({"hicc"});
    EXPECT_NE(unknown.code, 0);
    EXPECT_FALSE(unknown.err.empty());
    const auto option = cli({"crush", "--velocity", "3 m/s", "--speed", "3"});
    EXPECT_NE(option.code, 0);
    EXPECT_NE(option.err.find("--speed"), std::string::npos) << option.err;
}

}  // namespace
}  // namespace crushpad::studies

namespace crushpad::studies {
namespace {

// `crushpad --version` prints the build's git describe and build type (the same version
// summary.json records) and exits 0, without a command.
TEST(CliVersion, PrintsTheVersionAndBuildType) {
    const testing::CliResult r = testing::cli({"--version"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.rfind(std::string("crushpad ") + crushpad_version(), 0), 0u) << r.out;
    EXPECT_NE(r.out.find(std::string(crushpad_build_type()) + " build"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace crushpad::studies
