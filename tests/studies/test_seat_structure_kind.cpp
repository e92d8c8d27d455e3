// The seat_structure study kind: the committed seed study runs and its Table 7.1 and dynamic
// numbers are the structures library's own; a broken energy balance is INVALID, a limit exceeded
// FAIL with by how much; bad input is refused with the file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "structures/seat_structure.hpp"
#include "studies/runner/kinds/kind_seat_structure.hpp"
#include "studies/runner/schema/study_file.hpp"
#include "test_support.hpp"

namespace crushpad::studies {
namespace {

using testing::cli;
using testing::TempDir;

const std::string study_path = std::string(CRUSHPAD_SOURCE_DIR) + "/studies/seed_seat_structure.toml";
const std::string header = "[study]\nname = \"t\"\nkind = \"seat_structure\"\n";

// The committed study, run once for the suite.
class SeatStructureKind : public ::testing::Test {
protected:
    static void SetUpTestSuite() { run_ = testing::run_committed_study(study_path, "seat_kind"); }
    static void TearDownTestSuite() { std::filesystem::remove_all(run_.dir); }
    static inline testing::CommittedRun run_;
};

TEST_F(SeatStructureKind, CommittedStudyWritesEveryResultFile) {
    ASSERT_EQ(run_.code, 0) << run_.out;
    EXPECT_NE(run_.out.find("verdict: PASS"), std::string::npos) << run_.out;
    for (const char* f : {"summary.json", "report.md", "table71.csv", "push_plastic_hinge.csv", "histories_beam_fe.csv",
                          "seat_pan_acceleration.png", "seat_pan_acceleration.svg", "seat_table71.png", "seat_push.png",
                          "seat_load_node.png", "seat_rear_nodes.png", "seat_hinges.png"})
        EXPECT_TRUE(std::filesystem::exists(run_.dir / "out" / f)) << f;
    const std::string md = testing::read_text(run_.dir / "out/report.md");
    EXPECT_NE(md.find("## Table 7.1"), std::string::npos);
    EXPECT_NE(md.find("reconstructed from Table 7.2"), std::string::npos) << "the geometry assumptions are written";
    EXPECT_NE(md.find("(2.00, 12.00) in"), std::string::npos);
}

TEST_F(SeatStructureKind, Table71AndDynamicsAreTheLibrarysOwn) {
    ASSERT_EQ(run_.code, 0) << run_.out;
    const StudyFile study = load_study(study_path);
    const structures::SeatStructureResult lib = structures::run_seat_structure(SeatStudyInputs::from(study.values).seat);
    const auto& runs = run_.summary["runs"];
    ASSERT_EQ(runs.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        const auto& run = runs[k];
        EXPECT_EQ(run["formulation"], std::string(structures::formulation_name(lib.runs[k].formulation)));
        for (int i = 0; i < 5; ++i)
            EXPECT_NEAR(run["table71"][i]["displacement_m"].get<double>(), lib.runs[k].table71_displacement[i],
                        1e-9 * lib.runs[k].table71_displacement[i]) << k << " node " << i;
        EXPECT_NEAR(run["outputs"]["peak_pan_acceleration_g"].get<double>(), lib.runs[k].peak_pan_acceleration_g,
                    1e-9 * lib.runs[k].peak_pan_acceleration_g);
        EXPECT_EQ(run["verdict"], "PASS");
        EXPECT_TRUE(run["quality"]["valid"].get<bool>());
        ASSERT_EQ(run["checks"].size(), 1u);
        EXPECT_EQ(run["checks"][0]["unit"], "in");
        EXPECT_NEAR(run["checks"][0]["limit"].get<double>(), 3.0, 1e-12);
    }
    // The plastic-hinge model's Table 7.1 shape is the seed's hinge column within 1% at every node.
    const auto& ph = lib.runs[0].table71_displacement;
    for (int i = 0; i < 5; ++i) {
        const double ours = ph[i] / ph[1];
        const double seed = structures::SeatStructureResult::seed_table71_hinge[i] / structures::SeatStructureResult::seed_table71_hinge[1];
        EXPECT_NEAR(ours, seed, 0.01 * seed) << "node " << structures::SeatStructureResult::table71_nodes[i];
    }
    const std::string md = testing::read_text(run_.dir / "out/report.md");
    EXPECT_NE(md.find("| plastic hinges | 0.500 / 1.000 / 0.975 / 0.960 / 0.481 | 0.495 / 1.000 / 0.972 / 0.963 / 0.477 | all five |"),
              std::string::npos) << md;
}

// A reduced copy: one formulation, 3 ms.
std::string reduced(const std::string& extra) {
    return header + "[models]\nformulations = [\"plastic_hinge\"]\n[dynamics]\nduration = \"3 ms\"\n" + extra;
}

TEST(SeatStructureVerdict, BrokenEnergyBalanceIsInvalidAndALimitExceededFailsByHowMuch) {
    TempDir dir;
    testing::write_text(dir.path() / "invalid.toml", reduced("[quality]\nmax_energy_error = 1e-9\n"));
    auto r = cli({"run", dir / "invalid.toml", "--out", dir / "a"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("verdict: INVALID"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("energy balance error"), std::string::npos) << r.out;
    auto s = nlohmann::json::parse(testing::read_text(dir.path() / "a/summary.json"));
    EXPECT_EQ(s["verdict"], "INVALID");
    EXPECT_FALSE(s["pass"].get<bool>());

    testing::write_text(dir.path() / "fail.toml", reduced("[limits]\nload_node_set = \"0.01 in\"\n"));
    r = cli({"run", dir / "fail.toml", "--out", dir / "b"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("verdict: FAIL"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("loaded-node set"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("> 0.01 in ("), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("% over)"), std::string::npos) << r.out;
    s = nlohmann::json::parse(testing::read_text(dir.path() / "b/summary.json"));
    EXPECT_EQ(s["verdict"], "FAIL");
    const auto& c = s["runs"][0]["checks"][0];
    EXPECT_FALSE(c["pass"].get<bool>());
    EXPECT_LT(c["margin"].get<double>(), 0.0);
    EXPECT_NEAR(c["margin"].get<double>(), 1.0 - c["value"].get<double>() / c["limit"].get<double>(), 1e-12);
}

void expect_refused(const std::string& body, const std::vector<std::string>& parts) {
    testing::expect_study_refused(header + body, parts);
}

TEST(SeatStructureInput, BadInputNamesFileLineKeyAndWhatIsValid) {
    expect_refused("[tube]\nouter_diameter = \"1 in\"\nwall = \"0.6 in\"\n", {"bad.toml:6:", "key 'tube.wall'", "(0, D/2]"});
    expect_refused("[tube]\nwall = \"0.083\"\n", {"bad.toml:5:", "key 'tube.wall'"});
    expect_refused("[material]\ntangent_modulus = \"80 GPa\"\n", {"bad.toml:5:", "key 'material.tangent_modulus'", "below material.youngs_modulus"});
    expect_refused("[geometry]\nfront_top = [\"2 in\", \"12 in\"]\n", {"bad.toml:5:", "key 'geometry.front_top'", "at least 1 mm apart"});
    expect_refused("[models]\nformulations = [\"beam_fe\", \"beam_fe\"]\n", {"bad.toml:5:", "key 'models.formulations'", "listed twice"});
    expect_refused("[dynamics]\npan_filter_cfc = 60000\n", {"key 'dynamics.pan_filter_cfc'", "0.3 / output_interval"});
    expect_refused("[hinges]\nstifness_factor = 5\n", {"bad.toml:5:", "did you mean 'hinges.stiffness_factor'"});
}

}  // namespace
}  // namespace crushpad::studies
