// The seat_sled study kind: the seat frame's answer and the sled runs come through the model
// interface and are the libraries' own; a seat that does not yield leaves the lumbar load as on a
// rigid seat, a weak one lowers it and keeps a permanent set; bad model studies are refused at the key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/units.hpp"
#include "structures/seat_model.hpp"
#include "studies/runner/kinds/kind_seat_structure.hpp"
#include "studies/runner/schema/study_file.hpp"
#include "test_support.hpp"

namespace crushpad::studies {
namespace {

using testing::cli;
using testing::TempDir;

const std::string src = std::string(CRUSHPAD_SOURCE_DIR) + "/studies/";

std::string study_text(const std::string& seat, const std::string& sled, const std::string& factors) {
    return "[study]\nname = \"t\"\nkind = \"seat_sled\"\n[sled]\nstudy = \"" + sled + "\"\n[seat]\nstudy = \"" + seat +
           "\"\nformulation = \"beam_fe\"\nframes = 2\nstroke_limit = \"4 in\"\nwall_factors = " + factors +
           "\n[limits]\npermanent_set = \"3 in\"\n";
}

TEST(SeatSledKind, CouplesThroughTheModelsAndAYieldingSeatLowersTheLumbarLoad) {
    TempDir dir;
    testing::write_text(dir.path() / "s.toml", study_text(src + "seed_seat_structure.toml", src + "seat_sled_26g_60pitch_model.toml", "[1.0, 0.2]"));
    const auto r = cli({"run", dir / "s.toml", "--out", dir / "out"});
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* f : {"summary.json", "report.md", "seat_sled_lumbar.png", "seat_sled_stroke.svg"})
        EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / f)) << f;
    const auto s = nlohmann::json::parse(testing::read_text(dir.path() / "out/summary.json"));
    ASSERT_EQ(s["seats"].size(), 2u);
    // The seat's answer is the structures library's pan push of the same frame.
    structures::SeatPanCase c;
    c.seat = SeatStudyInputs::from(load_study(src + "seed_seat_structure.toml").values).seat;
    c.formulation = structures::Formulation::BeamFE;
    c.push_displacement = 4 * core::inch_in_metre;
    c.seat.tube_wall *= 0.2;
    const structures::SeatPanPush push = structures::seat_pan_push(c);
    const auto& weak = s["seats"][1];
    EXPECT_NEAR(weak["seat_outputs"]["pan_mean_load"].get<double>(), push.mean_load, 1e-9 * push.mean_load);
    EXPECT_NEAR(weak["stroke_load_n"].get<double>(), 2.0 * push.mean_load, 1e-9 * push.mean_load);
    EXPECT_GT(push.collapse_load, push.mean_load);
    // The seed's frame does not yield under the occupant: the lumbar load is the rigid seat's.
    const double rigid = s["rigid"]["outputs"]["lumbar_lb"].get<double>();
    const auto& strong = s["seats"][0];
    EXPECT_EQ(strong["run"]["outputs"]["seat_pan_stroke_in"].get<double>(), 0.0);
    EXPECT_NEAR(strong["run"]["outputs"]["lumbar_lb"].get<double>(), rigid, 1e-9 * rigid);
    // A frame of a fifth of the wall yields: a lower lumbar load and a permanent set, checked against its limit.
    const double set = weak["run"]["outputs"]["seat_pan_stroke_in"].get<double>();
    EXPECT_GT(set, 0.1);
    EXPECT_LT(set, 3.0);
    EXPECT_LT(weak["run"]["outputs"]["lumbar_lb"].get<double>(), 0.9 * rigid);
    bool checked = false;
    for (const auto& k : weak["run"]["checks"])
        if (k["criterion"] == "seat permanent set") {
            checked = true;
            EXPECT_NEAR(k["value"].get<double>(), set, 1e-12);
            EXPECT_EQ(k["unit"], "in");
        }
    EXPECT_TRUE(checked);
    EXPECT_NE(r.out.find("lumbar"), std::string::npos) << r.out;
}

TEST(SeatSledKind, ModelStudiesOfTheWrongKindOrMissingAreRefusedAtTheirKey) {
    TempDir dir;
    testing::write_text(dir.path() / "a.toml", study_text(src + "seat_sled_26g_60pitch_model.toml", src + "seat_sled_26g_60pitch_model.toml", "[1.0]"));
    try {
        load_study(dir.path() / "a.toml");
        ADD_FAILURE() << "a sled study accepted as the seat";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("a.toml:7:"), std::string::npos) << what;
        EXPECT_NE(what.find("key 'seat.study'"), std::string::npos) << what;
        EXPECT_NE(what.find("must name a seat_structure study (it is a sled study)"), std::string::npos) << what;
    }
    testing::write_text(dir.path() / "b.toml", study_text(src + "seed_seat_structure.toml", "nowhere.toml", "[1.0]"));
    try {
        load_study(dir.path() / "b.toml");
        ADD_FAILURE() << "a missing sled study accepted";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("key 'sled.study'"), std::string::npos) << what;
        EXPECT_NE(what.find("no file"), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace crushpad::studies
