// The pendulum_rig study kind: the committed seed study runs; the rig run reproduces the seed's
// 0.1 rad and 5 in; Table 4.1's columns are the structures library's own beside the seed's; each
// disagreeing row's rerun flips it; the trial test gives seed eq. 4.1's 12.80 / 12.76 ft/s; a swing
// that has not turned back is INVALID; bad input is refused with the file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/units.hpp"
#include "structures/pendulum_rig.hpp"
#include "studies/runner/kinds/kind_pendulum_rig.hpp"
#include "studies/runner/schema/study_file.hpp"
#include "test_support.hpp"

namespace crushpad::studies {
namespace {

using testing::cli;
using testing::TempDir;

const std::string study_path = std::string(CRUSHPAD_SOURCE_DIR) + "/studies/seed_pendulum_rig.toml";
const std::string header = "[study]\nname = \"t\"\nkind = \"pendulum_rig\"\n";
constexpr double in = core::inch_in_metre;
constexpr double ft = core::foot_in_metre;

class PendulumRigKind : public ::testing::Test {
protected:
    static void SetUpTestSuite() { run_ = testing::run_committed_study(study_path, "rig_kind"); }
    static void TearDownTestSuite() { std::filesystem::remove_all(run_.dir); }
    static inline testing::CommittedRun run_;
};

TEST_F(PendulumRigKind, CommittedStudyWritesEveryResultFile) {
    ASSERT_EQ(run_.code, 0) << run_.out;
    EXPECT_NE(run_.out.find("verdict: PASS"), std::string::npos) << run_.out;
    for (const char* f : {"summary.json", "report.md", "histories.csv", "stress_along_beam.csv", "table41.csv", "table41.png",
                          "rig_stress_along_beam.png", "rig_stroke.png", "rig_rotation.png", "rig_damper_force.svg"})
        EXPECT_TRUE(std::filesystem::exists(run_.dir / "out" / f)) << f;
    EXPECT_EQ(run_.summary["verdict"], "PASS");
    ASSERT_EQ(run_.summary["checks"].size(), 3u);
    EXPECT_EQ(run_.summary["checks"][0]["unit"], "MPa");
    EXPECT_EQ(run_.summary["checks"][1]["unit"], "in");
    EXPECT_NEAR(run_.summary["checks"][1]["limit"].get<double>(), 8.0, 1e-12);
}

TEST_F(PendulumRigKind, RigRunReproducesTheSeedsRotationAndStroke) {
    ASSERT_EQ(run_.code, 0) << run_.out;
    const auto& o = run_.summary["outputs"];
    // Seed 4.5: "0.1 radian ... at a distance of 4 ft ... 5 in" (one significant figure).
    EXPECT_NEAR(o["rigid_max_rotation"].get<double>(), 0.1, 0.01);
    EXPECT_NEAR(o["rigid_max_stroke"].get<double>() / in, 5.0, 0.5);
    EXPECT_LT(o["max_combined_stress"].get<double>(), o["yield_stress"].get<double>()) << "seed: the C channel does not yield";
    EXPECT_LT(o["energy_error_ratio"].get<double>(), 0.01);
}

TEST_F(PendulumRigKind, Table41ColumnsAreTheLibrarysBesideTheSeeds) {
    ASSERT_EQ(run_.code, 0) << run_.out;
    const auto lib = structures::seed_table_4_1();
    const auto& rows = run_.summary["table41"]["rows"];
    ASSERT_EQ(rows.size(), 6u);
    const bool seed_yield[6] = {true, false, false, false, true, true};
    const bool seed_fail[6] = {true, false, false, true, false, false};
    int yield_agree = 0, shock_agree = 0;
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(rows[i]["seed_yield"].get<bool>(), seed_yield[i]) << i;
        EXPECT_EQ(rows[i]["seed_shock_fail"].get<bool>(), seed_fail[i]) << i;
        EXPECT_EQ(rows[i]["yields"].get<bool>(), lib[i].result.yields) << i;
        EXPECT_EQ(rows[i]["rigid_shock_fails"].get<bool>(), lib[i].result.rigid_shock_fails) << i;
        EXPECT_NEAR(rows[i]["max_combined_stress_pa"].get<double>(), lib[i].result.max_combined_stress, 1e-9 * lib[i].result.max_combined_stress);
        EXPECT_NEAR(rows[i]["rigid_max_stroke_m"].get<double>(), lib[i].result.rigid_max_stroke, 1e-9 * lib[i].result.rigid_max_stroke);
        yield_agree += rows[i]["yield_agrees"].get<bool>() ? 1 : 0;
        shock_agree += rows[i]["shock_agrees"].get<bool>() ? 1 : 0;
    }
    // Rows 2-4 agree in both columns (the assumptions are the ones in the report).
    for (std::size_t i : {1u, 2u, 3u}) {
        EXPECT_TRUE(rows[i]["yield_agrees"].get<bool>()) << i;
        EXPECT_TRUE(rows[i]["shock_agrees"].get<bool>()) << i;
    }
    const std::string expected = "Table 4.1: Yield agrees with the seed in " + std::to_string(yield_agree) + " of 6 rows";
    EXPECT_NE(run_.out.find(expected), std::string::npos) << run_.out;
    // Every disagreement is rerun at the speed that should flip it, and it does (to 3%: gravity).
    const auto& flips = run_.summary["table41"]["flips"];
    EXPECT_EQ(flips.size(), static_cast<std::size_t>(12 - yield_agree - shock_agree));
    for (const auto& f : flips) {
        const double ratio = f["column"] == "yield" ? f["stress_ratio"].get<double>() : f["rigid_stroke_ratio"].get<double>();
        EXPECT_NEAR(ratio, 1.0, 0.03) << f.dump();
    }
    EXPECT_EQ(run_.summary["table41"]["sensitivity"].size(), 3u);
}

TEST_F(PendulumRigKind, TrialTestGivesEquation41sVelocities) {
    ASSERT_EQ(run_.code, 0) << run_.out;
    const auto& t = run_.summary["trial_test"];
    // Seed eq. 4.1, V = sqrt(2 g L (1 - cos theta)), 19 ft, 30 deg.
    const double L = 19 * ft, c = 1.0 - std::cos(core::pi / 6.0);
    EXPECT_NEAR(t["velocity_eq41_ft_s"].get<double>(), std::sqrt(2.0 * core::standard_gravity * L * c) / ft, 1e-9);
    EXPECT_NEAR(t["velocity_eq41_ft_s"].get<double>(), 12.80, 0.005);
    EXPECT_NEAR(t["velocity_eq41_g32_ft_s"].get<double>(), 12.76, 0.005) << "the seed's 12.76 ft/s is g = 32 ft/s^2";
    EXPECT_NEAR(t["measured_velocity_m_s"].get<double>(), 11.93 * ft, 1e-12);
    // The drag estimate slows the compound pendulum toward the measurement, not past it.
    EXPECT_LT(t["estimated_velocity_with_drag_m_s"].get<double>(), t["velocity_compound_m_s"].get<double>());
    EXPECT_GT(t["estimated_velocity_with_drag_m_s"].get<double>(), t["measured_velocity_m_s"].get<double>());
    EXPECT_NE(run_.out.find("trial test (4.7): eq. 4.1 12.80 ft/s (12.76 with g = 32 ft/s^2), measured 11.93 ft/s"), std::string::npos) << run_.out;
}

TEST(PendulumRigVerdict, ASwingNotTurnedBackIsInvalidAndTooMuchStrokeFails) {
    TempDir dir;
    const std::string base = header + "[table41]\nrun = false\n[trial]\nrun = false\n";
    testing::write_text(dir.path() / "short.toml", base + "[analysis]\nmax_duration = \"0.05 s\"\n");
    auto r = cli({"run", dir / "short.toml", "--out", dir / "a"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("verdict: INVALID"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("had not turned back"), std::string::npos) << r.out;
    // One shock of 2 lbf s/in cannot stop the channel in 8 in.
    testing::write_text(dir.path() / "soft.toml", base + "[shock]\nlaw = \"constant\"\ncoefficient = \"2 lbf*s/in\"\n");
    r = cli({"run", dir / "soft.toml", "--out", dir / "b"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("verdict: FAIL"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("shock stroke (beam model)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("> 8 in ("), std::string::npos) << r.out;
    const auto s = nlohmann::json::parse(testing::read_text(dir.path() / "b/summary.json"));
    EXPECT_EQ(s["verdict"], "FAIL");
    EXPECT_TRUE(s["table41"]["rows"].empty());
}

void expect_refused(const std::string& body, const std::vector<std::string>& parts) {
    testing::expect_study_refused(header + body, parts);
}

TEST(PendulumRigInput, BadInputNamesFileLineKeyAndWhatIsValid) {
    expect_refused("[shock]\ndistance = \"19 ft\"\n", {"bad.toml:5:", "key 'shock.distance'", "beyond the pendulum's end"});
    expect_refused("[section]\nshape = \"box\"\nwidth = \"2 in\"\nwall = \"1.2 in\"\n", {"bad.toml:5:", "key 'section.shape'", "wall < half"});
    expect_refused("[section]\nshape = \"hexagon\"\n", {"bad.toml:5:", "key 'section.shape'", "box, c_channel, i_section, tube, solid_rectangle"});
    expect_refused("[shock]\ncoefficient = \"10 lbf/in\"\n", {"bad.toml:5:", "key 'shock.coefficient'"});
    expect_refused("[plates]\nthickness = \"0.5 in\"\nstart = \"12 ft\"\nend = \"10 ft\"\n", {"bad.toml:6:", "key 'plates.start'", "below plates.end"});
    expect_refused("[swing]\nrelease_angel = \"30 deg\"\n", {"bad.toml:5:", "did you mean 'swing.release_angle'"});
}

}  // namespace
}  // namespace crushpad::studies
