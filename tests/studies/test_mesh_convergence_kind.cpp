// The mesh_convergence kind: a refinement series per variant run through the CLI and resumed,
// each series judged (Richardson's order, extrapolation and GCI against a closed form; an invalid
// or failed finest run is never "converged"), and bad variants, values and responses refused at
// the study file's line.
#include <gtest/gtest.h>

#include <cmath>

#include "doe/case_table.hpp"
#include "studies/runner/kinds/mesh_convergence_series.hpp"
#include "test_support.hpp"

namespace crushpad::studies {
namespace {

using testing::cli;
using testing::read_text;
using testing::TempDir;
using testing::write_text;

// A flat plate onto ideal padding: each run takes a fraction of a second.
const char* model_text = R"([study]
name = "small_model"
kind = "head_impact"

[headform]
kind = "flat_plate"
mass = "5 kg"
velocity = "5 m/s"

[padding]
length = "0.1 m"
width = "0.1 m"
element_size = "20 mm"
quarter_symmetry = true

[[padding.layers]]
thickness = "0.08 m"
material = "seed_ideal_padding"

[solver]
end_time = "40 ms"
)";

std::string study_text(const std::string& variants = R"([[variants]]
name = "one_point"
set = ["solver.element = one_point"]

[[variants]]
name = "b_bar"
label = "B-bar"
set = ["solver.element = selective_reduced", "solver.hourglass_coefficient = 0.05"]
)", const std::string& values = R"(["25 mm", "12.5 mm", "50 mm"])", const std::string& responses = R"(["max_crush_m", "hic"])") {
    return R"([study]
name = "small_convergence"
kind = "mesh_convergence"

[model]
study = "model.toml"

[refinement]
values = )" + values + R"(

[convergence]
responses = )" + responses + "\n\n" + variants;
}

TEST(MeshConvergenceKind, RunsEverySeriesJudgesItAndResumes) {
    TempDir dir;
    write_text(dir / "model.toml", model_text);
    write_text(dir / "study.toml", study_text());
    const auto r = cli({"run", dir / "study.toml", "--out", dir / "out"});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    const auto summary = nlohmann::json::parse(read_text(dir.path() / "out/summary.json"));
    ASSERT_EQ(summary["series"].size(), 2u);
    EXPECT_EQ(summary["refinement"]["values"], nlohmann::json({0.05, 0.025, 0.0125}));  // coarsest first
    for (const auto& s : summary["series"]) {
        ASSERT_EQ(s["runs"].size(), 3u);
        const std::string verdict = s["verdict"];
        EXPECT_EQ(verdict.rfind(s["converged"].get<bool>() ? "converged" : "NOT converged", 0), 0u) << verdict;
        EXPECT_NE(r.out.find(verdict), std::string::npos) << r.out;
        for (const auto& run : s["runs"])
            if (run["ok"].get<bool>()) {
                EXPECT_TRUE(run["responses"]["max_crush_m"].is_number());
            }
    }
    EXPECT_EQ(summary["series"][1]["label"], "B-bar");
    const std::string report = read_text(dir.path() / "out/report.md");
    EXPECT_NE(report.find("## Verdicts"), std::string::npos);
    EXPECT_NE(report.find("| 12.5 mm |"), std::string::npos) << report;
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out/convergence_max_crush_m.png"));
    EXPECT_EQ(summary["cases"]["computed"], 6);
    // A rerun computes nothing and says the same.
    const auto again = cli({"run", dir / "study.toml", "--out", dir / "out"});
    ASSERT_EQ(again.code, 0) << again.err;
    const auto summary2 = nlohmann::json::parse(read_text(dir.path() / "out/summary.json"));
    EXPECT_EQ(summary2["cases"]["computed"], 0);
    EXPECT_EQ(summary2["cases"]["reused"], 6);
    EXPECT_EQ(summary2["series"], summary["series"]);
}

doe::CaseRecord record(double value, bool valid = true) {
    doe::CaseRecord c;
    c.responses.scalars["hic"] = value;
    if (!valid) c.responses.quality.invalidate("bottomed out");
    return c;
}

// f(h) = 100 + 5000 h^2 on h = 40, 20, 10 mm: order 2, extrapolated 100, GCI 1.25 |e21 / f1| / 3.
TEST(MeshConvergenceKind, RichardsonGivesTheClosedFormsOrderAndLimit) {
    ConvergenceInputs in;
    in.sizes = {0.04, 0.02, 0.01};
    in.responses = {"hic"};
    in.tolerance = 0.05;
    in.variants = {{"smooth", "smooth", {}, {}}, {"bottomed", "bottomed", {}, {}}, {"wavy", "wavy", {}, {}}};
    auto f = [](double h) { return 100.0 + 5000.0 * h * h; };
    const std::vector<doe::CaseRecord> cases = {record(f(0.04)), record(f(0.02)), record(f(0.01)),
                                                record(f(0.04)), record(f(0.02)), record(f(0.01), false),
                                                record(120.0),   record(100.0),   record(110.0)};
    const auto s = analyse_series(in, cases);
    ASSERT_EQ(s.size(), 3u);
    ASSERT_TRUE(s[0].order && s[0].extrapolated && s[0].gci);
    EXPECT_NEAR(*s[0].order, 2.0, 1e-9);
    EXPECT_NEAR(*s[0].extrapolated, 100.0, 1e-9);
    EXPECT_NEAR(*s[0].gci, 1.25 * 1.5 / 100.5 / 3.0, 1e-12);
    EXPECT_NEAR(*s[0].change, -1.5 / 102.0, 1e-12);
    EXPECT_TRUE(s[0].converged) << s[0].verdict;
    // An invalid finest run: never converged, and the verdict says why.
    EXPECT_FALSE(s[1].converged);
    EXPECT_FALSE(s[1].order.has_value());
    EXPECT_NE(s[1].verdict.find("invalid (invalid: bottomed out)"), std::string::npos) << s[1].verdict;
    // Oscillating: no order; +10% between the two finest is beyond 5%.
    EXPECT_FALSE(s[2].order.has_value());
    EXPECT_FALSE(s[2].converged);
    EXPECT_NEAR(*s[2].change, 0.1, 1e-12);
    EXPECT_EQ(s[2].verdict.rfind("NOT converged", 0), 0u) << s[2].verdict;
}

void expect_refused(const std::string& study, const std::vector<std::string>& parts) {
    TempDir dir;
    write_text(dir / "model.toml", model_text);
    write_text(dir / "study.toml", study);
    const auto r = cli({"run", dir / "study.toml", "--out", dir / "out"});
    EXPECT_NE(r.code, 0) << study;
    for (const std::string& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << "'" << p << "' not in: " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "out/cases.csv")) << "a refused study wrote cases";
}

TEST(MeshConvergenceKind, BadVariantsValuesAndResponsesAreRefusedAtTheirLine) {
    expect_refused(study_text(R"([[variants]]
name = "a"
set = ["solver.elemnt = one_point"]
)"), {"study.toml:16:", "solver.elemnt"});
    expect_refused(study_text(R"([[variants]]
name = "a"
set = ["solver.element one_point"]
)"), {"study.toml:16:", "is not \"key = value\""});
    expect_refused(study_text(R"([[variants]]
name = "a"
set = ["solver.element = two_point"]
)"), {"study.toml:16:", "two_point"});
    expect_refused(study_text(R"([[variants]]
name = "a"
set = ["padding.layers[1].nu = 0.5"]
)"), {"study.toml:16:", "padding.layers[1].nu"});
    expect_refused(study_text(R"([[variants]]
name = "a"
)", R"(["25 mm", "25 mm"])"), {"refinement.values", "twice"});
    expect_refused(study_text(R"([[variants]]
name = "a"
)", R"(["25 mm", "-5 mm"])"), {"refinement.values", "above 0"});
    expect_refused(study_text(R"([[variants]]
name = "a"
)", R"(["25 mm", "12.5 mm"])", R"(["max_crush"])"), {"convergence.responses", "did you mean \"max_crush_m\""});
}

}  // namespace
}  // namespace crushpad::studies
