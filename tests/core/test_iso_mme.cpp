#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "error_text.hpp"
#include "core/error.hpp"
#include "core/iso_mme.hpp"

using namespace crushpad::core;
using crushpad::Error;
namespace fs = std::filesystem;

using crushpad::testing::contains;
using crushpad::testing::error_of;

namespace {

// The pyisomme ASCII fixture (see its README.md), read in place and never copied.
fs::path fixture_dir() {
    const char* env = std::getenv("CRUSHPAD_REFERENCE_DIR");
    const fs::path root = env && *env ? fs::path(env) : fs::path(CRUSHPAD_REFERENCE_DIR);
    return root / "isomme" / "ascii";
}

#define REQUIRE_FIXTURE()                                                                         \
    if (!fs::exists(fixture_dir() / "test.mme"))                                                  \
    GTEST_SKIP() << "ISO-MME reference fixture not found at " << fixture_dir()                    \
                 << " (set CRUSHPAD_REFERENCE_DIR)"

class MmeTemp : public ::testing::Test {
protected:
    fs::path dir;
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("crushpad_mme_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
               "_" + std::to_string(::getpid()));
        fs::remove_all(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
};

}  // namespace

TEST(ChannelCode, ParsesTheSixteenCharacters) {
    const ChannelCode c = ChannelCode::parse("11HEAD0000H3ACXA");
    EXPECT_EQ(c.code, "11HEAD0000H3ACXA");
    EXPECT_EQ(c.test_object, '1');
    EXPECT_EQ(c.position, '1');
    EXPECT_EQ(c.main_location, "HEAD");
    EXPECT_EQ(c.fine_location_1, "00");
    EXPECT_EQ(c.fine_location_2, "00");
    EXPECT_EQ(c.fine_location_3, "H3");  // dummy type: Hybrid III
    EXPECT_EQ(c.dimension, "AC");
    EXPECT_EQ(c.direction, 'X');
    EXPECT_EQ(c.filter_class, 'A');
    EXPECT_EQ(c.cfc(), 1000);

    const ChannelCode lumbar = ChannelCode::parse("13LUSP0000H2FOZD");
    EXPECT_EQ(lumbar.position, '3');
    EXPECT_EQ(lumbar.main_location, "LUSP");
    EXPECT_EQ(lumbar.fine_location_3, "H2");
    EXPECT_EQ(lumbar.dimension, "FO");
    EXPECT_EQ(lumbar.direction, 'Z');
    EXPECT_EQ(lumbar.cfc(), 60);
    EXPECT_EQ(ChannelCode::parse("11HEADCG0000ACXB").cfc(), 600);
    EXPECT_EQ(ChannelCode::parse("11HEADCG0000ACXC").cfc(), 180);
    EXPECT_EQ(ChannelCode::parse("11HEADCG0000ACXP").cfc(), std::nullopt);
    EXPECT_EQ(ChannelCode::parse("11HEADCG0000ACX0").cfc(), std::nullopt);
}

TEST(ChannelCode, ErrorsNameTheLengthOrTheBadPosition) {
    std::string msg = error_of([] { ChannelCode::parse("11HEAD0000H3ACX"); });
    EXPECT_TRUE(contains(msg, "has 15 characters; it must have 16")) << msg;
    msg = error_of([] { ChannelCode::parse("11HEAd0000H3ACXA"); });
    EXPECT_TRUE(contains(msg, "character 6 ('d')")) << msg;
}

TEST(IsoMmeFixture, ReadsTheTestHeaderWithItsQuirks) {
    REQUIRE_FIXTURE();
    const MmeTest test = read_mme(fixture_dir());
    EXPECT_EQ(test.test_number, "test");
    EXPECT_EQ(test.field("Data format"), "ISO-MME");
    EXPECT_EQ(test.field("Version"), "1.6");
    EXPECT_EQ(test.field("Movie reference"), "NOVALUE");          // two tabs before the colon
    EXPECT_EQ(test.field("Test performed by"), "Crash Team 3");   // trailing spaces trimmed
    EXPECT_EQ(test.field("Time of test"), "10:32:45");            // split at the first colon only
    EXPECT_EQ(test.field("Regulation"), "");
    EXPECT_EQ(test.field("Comments"), "Time zero: first contact with the barrier face");
    EXPECT_EQ(test.field("No such key"), std::nullopt);
    int comments = 0;
    for (const auto& [k, v] : test.fields) comments += k == "Comments";
    EXPECT_EQ(comments, 2);
    ASSERT_EQ(test.channel_list.size(), 3u);
    EXPECT_EQ(test.channel_list[0].first, 1);
    EXPECT_EQ(test.channel_list[0].second, "11TIRS000000TIRP / Time reference");
    EXPECT_EQ(test.channel_list[2].first, 3);
    // The .mme file itself works as the path too.
    EXPECT_EQ(read_mme(fixture_dir() / "test.mme").channel_list.size(), 3u);
}

TEST(IsoMmeFixture, ChannelWithOwnTimeBaseAndNovalue) {
    REQUIRE_FIXTURE();
    const MmeTest test = read_mme(fixture_dir());
    const MmeChannel ch = read_mme_channel(test, 3);
    EXPECT_EQ(ch.number, 3);
    EXPECT_EQ(ch.code.code, "11CHST0000H3DSXP");
    EXPECT_EQ(ch.code.main_location, "CHST");
    EXPECT_EQ(ch.code.fine_location_3, "H3");
    EXPECT_EQ(ch.code.dimension, "DS");
    EXPECT_EQ(ch.name, "Chest deflection X (IR-TRACC)");
    EXPECT_EQ(ch.data.unit, "um");
    EXPECT_EQ(ch.data.name, "11CHST0000H3DSXP");
    ASSERT_EQ(ch.data.size(), 20u);
    EXPECT_DOUBLE_EQ(ch.data.t.front(), -0.0005);
    EXPECT_NEAR(ch.data.dt(), 1e-4, 1e-15);
    EXPECT_NEAR(ch.data.t.back(), -0.0005 + 19e-4, 1e-15);
    for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(std::isnan(ch.data.y[i]), i == 12) << i;  // data line 13
    EXPECT_DOUBLE_EQ(ch.data.y[6], 35.0);
    EXPECT_DOUBLE_EQ(ch.data.y[19], 6860.0);
    bool has_comment = false;
    for (const auto& [k, v] : ch.fields)
        has_comment |= k == "Comments" && v == "IR-TRACC, calibrated 2026-04-02: drift within tolerance";
    EXPECT_TRUE(has_comment);
    // By code as well.
    EXPECT_EQ(read_mme_channel(test, "11CHST0000H3DSXP").number, 3);
}

TEST(IsoMmeFixture, MissingExplicitReferenceChannelIsNamed) {
    REQUIRE_FIXTURE();
    const MmeTest test = read_mme(fixture_dir());
    const std::string msg = error_of([&] { read_mme_channel(test, 2); });
    EXPECT_TRUE(contains(msg, "reference channel 11TIRS000000TIRP")) << msg;
    EXPECT_TRUE(contains(msg, "test.001")) << msg;
    EXPECT_TRUE(contains(msg, "11HEADCG0000ACXP")) << msg;
    const std::string direct = error_of([&] { read_mme_channel(test, 1); });
    EXPECT_TRUE(contains(direct, "channel 001 (11TIRS000000TIRP / Time reference) has no file")) << direct;
    const std::string absent = error_of([&] { read_mme_channel(test, "11FEMRLE0000FOZA"); });
    EXPECT_TRUE(contains(absent, "no channel 11FEMRLE0000FOZA")) << absent;
    EXPECT_TRUE(contains(absent, "002 11HEADCG0000ACXP")) << absent;
    EXPECT_TRUE(contains(error_of([&] { read_mme_channel(test, 7); }), "no channel 7 in the channel list"));
}

TEST_F(MmeTemp, WriteReadRoundTrip) {
    const auto head = TimeSeries::uniform("head", "g", -0.001, 1e-4,
                                          {0.0, 1.25, 3.0000000000000004, NAN, -7.5e-5, 42.0});
    const auto lumbar = TimeSeries::uniform("lumbar", "N", 0.0, 5e-5, {100, 200, 300});
    MmeChannel a;
    a.code = ChannelCode::parse("11HEAD0000H2ACXA");
    a.name = "Head X acceleration";
    a.fields = {{"Dimension", "AC"}, {"Channel frequency class", "1000"}, {"Unit", "stale"}};
    a.data = head;
    MmeChannel b;
    b.code = ChannelCode::parse("11LUSP0000H2FOZD");
    b.name = "Lumbar Z force";
    b.data = lumbar;
    write_mme(dir, "sled42", {{"Laboratory name", "crushpad"}, {"Comments", "a: b"}}, {a, b});

    const MmeTest test = read_mme(dir);
    EXPECT_EQ(test.test_number, "sled42");
    EXPECT_EQ(test.field("Data format"), "ISO-MME");
    EXPECT_EQ(test.field("Comments"), "a: b");
    ASSERT_EQ(test.channel_list.size(), 2u);
    const MmeChannel ra = read_mme_channel(test, "11HEAD0000H2ACXA");
    EXPECT_EQ(ra.name, "Head X acceleration");
    EXPECT_EQ(ra.data.unit, "g");
    ASSERT_EQ(ra.data.size(), head.size());
    for (std::size_t i = 0; i < head.size(); ++i) {
        EXPECT_NEAR(ra.data.t[i], head.t[i], 1e-15);
        if (std::isnan(head.y[i])) {
            EXPECT_TRUE(std::isnan(ra.data.y[i]));
        } else {
            EXPECT_EQ(ra.data.y[i], head.y[i]);  // bit exact
        }
    }
    int units = 0;
    for (const auto& [k, v] : ra.fields) units += k == "Unit";
    EXPECT_EQ(units, 1);  // the stale copy was replaced
    const MmeChannel rb = read_mme_channel(test, 2);
    EXPECT_EQ(rb.data.unit, "N");
    EXPECT_EQ(rb.data.y, lumbar.y);
    EXPECT_EQ(rb.code.cfc(), 60);
}

TEST_F(MmeTemp, ExplicitReferenceChannelGivesTheTimeBase) {
    fs::create_directories(dir / "Channel");
    std::ofstream(dir / "t.mme") << "Data format :ISO-MME\nVersion\t:1.6\n";
    std::ofstream(dir / "Channel" / "t.chn")
        << "Number of channels :2\nName of channel 001 :11TIRS000000TIRP / time\n"
           "Name of channel 002 :11HEAD0000H3ACXA / head\n";
    std::ofstream(dir / "Channel" / "t.001") << "Channel code :11TIRS000000TIRP\nUnit :ms\n"
                                                "Time of first sample :0\nSampling interval :1\n"
                                                "Number of samples :3\n0\n0.5\n2\n";
    std::ofstream(dir / "Channel" / "t.002") << "Channel code :11HEAD0000H3ACXA\nUnit :m/s**2\n"
                                                "Reference channel :explicit\n"
                                                "Reference channel name :11TIRS000000TIRP\n"
                                                "Number of samples :3\n1\n2\n3\n";
    const MmeTest test = read_mme(dir);
    const MmeChannel c = read_mme_channel(test, 2);
    EXPECT_EQ(c.data.unit, "m/s**2");
    ASSERT_EQ(c.data.size(), 3u);
    EXPECT_DOUBLE_EQ(c.data.t[1], 0.5e-3);
    EXPECT_DOUBLE_EQ(c.data.t[2], 2e-3);
    EXPECT_FALSE(c.data.is_uniform());
}

TEST_F(MmeTemp, MalformedFilesNameFileLineAndField) {
    fs::create_directories(dir / "Channel");
    std::ofstream(dir / "t.mme") << "Data format :ISO-MME\n";
    std::ofstream(dir / "Channel" / "t.chn") << "Number of channels :3\nName of channel 001 :11HEAD0000H3ACXA / a\n"
                                                "Name of channel 002 :11HEAD0000H3ACYA / b\n";
    std::string msg = error_of([&] { read_mme(dir); });
    EXPECT_TRUE(contains(msg, "\"Number of channels\" says 3 but 2 channels are named")) << msg;
    // One number, two channels; a number past the three digits of the channel files.
    std::ofstream(dir / "Channel" / "t.chn") << "Number of channels :2\nName of channel 001 :11HEAD0000H3ACXA / a\n"
                                                "Name of channel 001 :11HEAD0000H3ACYA / b\n";
    msg = error_of([&] { read_mme(dir); });
    EXPECT_TRUE(contains(msg, "channel 001 is named twice")) << msg;
    std::ofstream(dir / "Channel" / "t.chn") << "Number of channels :1\nName of channel 1000 :11HEAD0000H3ACXA / a\n";
    msg = error_of([&] { read_mme(dir); });
    EXPECT_TRUE(contains(msg, "does not end in a channel number (1 to 999)")) << msg;

    std::ofstream(dir / "Channel" / "t.chn") << "Number of channels :3\nName of channel 001 :11HEAD0000H3ACXA / a\n"
                                                "Name of channel 002 :11HEAD0000H3ACYA / b\n"
                                                "Name of channel 003 :11HEAD0000H3ACZA / c\n";
    std::ofstream(dir / "Channel" / "t.001") << "Channel code :11HEAD0000H3ACXA\nTime of first sample :0\n"
                                                "Sampling interval :1e-4\nNumber of samples :2\n1\n2.x\n";
    std::ofstream(dir / "Channel" / "t.002") << "Channel code :11HEAD0000H3ACYA\nTime of first sample :0\n"
                                                "Number of samples :3\n1\n2\n3\n";
    std::ofstream(dir / "Channel" / "t.003") << "Channel code :11HEAD0000H3ACZA\nTime of first sample :0\n"
                                                "Sampling interval :1e-4\nNumber of samples :3\n1\n2\n";
    const MmeTest test = read_mme(dir);
    msg = error_of([&] { read_mme_channel(test, 1); });
    EXPECT_TRUE(contains(msg, "t.001:6: sample \"2.x\" is neither a number nor NOVALUE")) << msg;
    msg = error_of([&] { read_mme_channel(test, 2); });
    EXPECT_TRUE(contains(msg, "\"Sampling interval\" is missing")) << msg;
    msg = error_of([&] { read_mme_channel(test, 3); });
    EXPECT_TRUE(contains(msg, "\"Number of samples\" says 3 but the file has 2 samples")) << msg;

    std::ofstream(dir / "t.mme") << "Data format :ISO-MME\njust text\n";
    msg = error_of([&] { read_mme(dir); });
    EXPECT_TRUE(contains(msg, "t.mme:2: expected a \"Key :value\" line")) << msg;
    std::ofstream(dir / "u.mme") << "Data format :ISO-MME\n";
    msg = error_of([&] { read_mme(dir); });
    EXPECT_TRUE(contains(msg, "exactly one .mme file, it has 2")) << msg;
    msg = error_of([&] { read_mme(dir / "none"); });
    EXPECT_TRUE(contains(msg, "no such test file or directory")) << msg;
}

TEST_F(MmeTemp, WriteRefusesNonUniformChannels) {
    MmeChannel a;
    a.code = ChannelCode::parse("11HEAD0000H3ACXA");
    a.data = TimeSeries("h", "g", {0, 1, 3}, {0, 0, 0});
    const std::string msg = error_of([&] { write_mme(dir, "t", {}, {a}); });
    EXPECT_TRUE(contains(msg, "channel 1 (11HEAD0000H3ACXA) must have at least 2 uniform samples")) << msg;
    EXPECT_TRUE(contains(error_of([&] { write_mme(dir, "a/b", {}, {}); }), "plain file stem"));
}
