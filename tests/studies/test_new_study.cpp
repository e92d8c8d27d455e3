// crushpad new KIND NAME: every kind gets a starting study that loads as that kind, with its model
// and other study files renamed after NAME and the references rewritten; the quick ones run; bad
// kinds and names, and existing files, are refused.
#include <gtest/gtest.h>

#include "studies/runner/cli/shipped_studies.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "test_support.hpp"

namespace crushpad::studies {
namespace {

using testing::cli;
using testing::read_text;
using testing::TempDir;

TEST(NewStudy, EveryKindStartsFromItsShippedExampleAndLoadsAsThatKind) {
    TempDir dir;
    std::vector<std::string> kinds;
    for (const auto& [kind, example] : starting_examples()) {
        kinds.push_back(kind);
        const auto r = cli({"new", kind, "my_" + kind, "--dir", dir / "s"});
        ASSERT_EQ(r.code, 0) << kind << ": " << r.err;
        const StudyFile study = load_study(dir.path() / "s" / ("my_" + kind + ".toml"));
        EXPECT_EQ(study.kind->name, kind) << example;
        EXPECT_EQ(study.name, "my_" + kind);
        EXPECT_NE(r.out.find("run it: crushpad run"), std::string::npos) << r.out;
        const std::string text = read_text(dir.path() / "s" / ("my_" + kind + ".toml"));
        EXPECT_EQ(text.rfind("# Written by `crushpad new " + kind + " my_" + kind + "`", 0), 0u) << text.substr(0, 200);
        // No reference to a shipped file is left: each was copied and renamed.
        for (const ShippedStudy& s : shipped_studies())
            EXPECT_EQ(text.find("\"" + s.file + "\""), std::string::npos) << kind << " still names " << s.file;
    }
    // Every kind the runner knows can be started.
    for (const StudyKind& k : study_kinds()) EXPECT_NE(std::find(kinds.begin(), kinds.end(), k.name), kinds.end()) << k.name;
    // A study whose model files were copied runs from its new folder.
    const auto run = cli({"run", dir / "s/my_seat_sled.toml", "--out", dir / "out"});
    EXPECT_EQ(run.code, 0) << run.err;
}

TEST(NewStudy, BadKindsNamesAndExistingFilesAreRefused) {
    TempDir dir;
    auto refused = [&](const std::vector<std::string>& args, const std::string& part) {
        const auto r = cli(args);
        EXPECT_NE(r.code, 0);
        EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    };
    refused({"new", "hed_impact", "x", "--dir", dir / "a"}, "did you mean \"head_impact\"");
    refused({"new", "sled", "my sled", "--dir", dir / "a"}, "letters, digits");
    ASSERT_EQ(cli({"new", "sled", "x", "--dir", dir / "a"}).code, 0);
    const std::string before = read_text(dir.path() / "a/x.toml");
    refused({"new", "sled", "x", "--dir", dir / "a"}, "overwrites nothing");
    EXPECT_EQ(read_text(dir.path() / "a/x.toml"), before);
}

}  // namespace
}  // namespace crushpad::studies
