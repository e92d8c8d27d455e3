// A doe study over a model whose runs bottom out in part of the box: the invalid cases are counted
// and never fitted, the minimum is searched where cases are valid and confirmed by a run, the
// report and console lead with the confirmed value, the mesh check runs at that minimum, the
// kriging nugget and the child's HIC limit are study keys.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "studies/runner/kinds/doe_inputs.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/kinds/model_study.hpp"
#include "studies/runner/results/results.hpp"
#include "studies/runner/schema/study_file.hpp"
#include "test_support.hpp"

namespace crushpad::studies {
namespace {

using testing::TempDir;
using testing::read_text;
using testing::write_text;

// A flat plate at 6 m/s onto ideal padding: the crush is m v^2 / (2 sigma A), 9 mm / sigma[MPa],
// so thin, soft padding bottoms out (invalid) while HIC falls with sigma: the surface's own
// minimum lies beyond the bottoming-out cliff.
std::string model_text(const std::string& extra = "") {
    return R"([study]
name = "cliff_model"
kind = "head_impact"

[headform]
kind = "flat_plate"
mass = "5 kg"
velocity = "6 m/s"

[padding]
length = "0.1 m"
width = "0.1 m"
element_size = "20 mm"
quarter_symmetry = true

[[padding.layers]]
thickness = "0.05 m"
material = "seed_ideal_padding"

[solver]
end_time = "50 ms"
)" + extra;
}

std::string doe_text(const std::string& extra = "") {
    return R"([study]
name = "cliff_doe"
kind = "doe"

[model]
study = "model.toml"

[[factors]]
name = "crush"
key = "padding.layers[1].crush_stress"
min = "0.12 MPa"
max = "0.4 MPa"
scale = "log"

[[factors]]
name = "t"
key = "padding.layers[1].thickness"
min = "0.03 m"
max = "0.075 m"

[design]
kind = "full_factorial"
levels = [4]

[responses]
names = ["hic", "max_crush_m", "bottomed_out"]

[surfaces]
responses = ["hic"]
models = ["quadratic", "kriging_matern52"]
kriging_nugget = true
confirm_budget = 4
cliff_distance = 0.1

[mesh_check]
keys = ["padding.element_size"]
factor = 0.8
)" + extra;
}

TEST(DoeTrust, InvalidCasesAreCountedNotFittedAndTheConfirmedMinimumLeads) {
    TempDir dir;
    write_text(dir / "model.toml", model_text());
    write_text(dir / "doe.toml", doe_text());
    const StudyFile study = load_study(dir / "doe.toml");
    StudyOutcome outcome;
    {
        ResultDir results(dir.path() / "out");
        outcome = study.kind->run(study, results, [](double, std::string_view) {});
    }
    const nlohmann::json summary = nlohmann::json::parse(read_text(dir.path() / "out" / "summary.json"));
    // Counted: valid + invalid + failed = the design, and every invalid case left out of each fit.
    const int invalid = summary["invalid"];
    ASSERT_GT(invalid, 0) << "the box should reach the bottoming-out cliff";
    EXPECT_EQ(summary["valid"].get<int>() + invalid + summary["failed"].get<int>(), 16);
    EXPECT_EQ(summary["invalid_cases"].size(), static_cast<std::size_t>(invalid));
    EXPECT_GT(summary["invalid_reasons"]["bottomed out"].get<int>(), 0);
    for (const auto& s : summary["surfaces"]) {
        EXPECT_GE(s["excluded_cases"].get<int>(), invalid);
        // Refitted in every fold; the error of a log10 fit is a factor on HIC.
        EXPECT_GT(s["cv_error_factor"].get<double>(), 1.0);
        EXPECT_EQ(s["cv_error"].get<std::string>().rfind("a factor ", 0), 0u) << s["cv_error"];
    }
    EXPECT_EQ(summary["surfaces"][1]["cv_method"], "leave-one-out, refitted");
    // The kriging nugget is fitted when the study asks for it.
    EXPECT_NE(summary["surfaces"][1]["surface"].get<std::string>().find("with nugget"), std::string::npos);
    EXPECT_GT(summary["surfaces"][1]["nugget"].get<double>(), 1e-10);
    // A confirmed minimum, from a valid run, inside the budget.
    const auto& best = summary["best_confirmed"]["hic"];
    ASSERT_FALSE(best.is_null()) << summary.dump(1);
    EXPECT_LE(summary["confirm"]["runs"].get<int>(), 4);
    bool found = false;
    for (const auto& s : summary["surfaces"])
        if (!s["confirmed"].is_null() && s["confirmed"] == best["confirmed"]) {
            found = true;
            EXPECT_EQ(s["confirmed_quality"], "valid");
        }
    EXPECT_TRUE(found);
    // Where the padding does not bottom out: 9 mm/MPa / sigma below 90% of the thickness.
    const double sigma = best["at"][0].get<double>() / 1e6, t = best["at"][1].get<double>();
    EXPECT_LT(0.009 / sigma, 0.9 * t) << "the confirmed minimum lies past the cliff";
    // The mesh check ran there, not at the box centre.
    EXPECT_EQ(summary["mesh_check"]["at"], best["at"]);
    EXPECT_EQ(summary["mesh_check"]["where"].get<std::string>().rfind("the best confirmed minimum", 0), 0u);
    // Its verdict on the fitted response: the relative change against mesh_check.tolerance (10%),
    // said in the lead line either way.
    const auto& mesh = summary["mesh_check"];
    EXPECT_EQ(mesh["response"], "hic");
    const double on_model = mesh["model_mesh"]["hic"], on_changed = mesh["changed_mesh"]["hic"];
    EXPECT_NEAR(mesh["change"].get<double>(), (on_changed - on_model) / on_model, 1e-12);
    const bool converged = std::abs(mesh["change"].get<double>()) <= 0.1 && mesh["model_mesh_quality"] == "valid" &&
                           mesh["changed_mesh_quality"] == "valid";
    EXPECT_EQ(mesh["converged"].get<bool>(), converged);
    // Console and report lead with the confirmed value; a prediction says it is one.
    ASSERT_FALSE(outcome.lines.empty());
    EXPECT_EQ(outcome.lines[0].rfind("hic: best confirmed ", 0), 0u) << outcome.lines[0];
    EXPECT_NE(outcome.lines[0].find(converged ? "(mesh-converged: " : "(NOT mesh-converged: "), std::string::npos)
        << outcome.lines[0];
    const std::string report = read_text(dir.path() / "out" / "report.md");
    const auto result = report.find("## Result"), confirmed = report.find("best confirmed");
    ASSERT_NE(result, std::string::npos);
    EXPECT_LT(confirmed, report.find("## Design and run"));
    EXPECT_LT(result, confirmed);
    for (const char* part : {"invalid", "never fitted", "(predicted)", "limit line", "Mesh check"})
        EXPECT_NE(report.find(part), std::string::npos) << part;
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "hic_kriging_matern52_contour.png"));
    const std::string cases = read_text(dir.path() / "out" / "cases.csv");
    EXPECT_NE(cases.find("invalid: bottomed out"), std::string::npos);
}

TEST(DoeTrust, TheChildsHicLimitAndTheNewKeysComeFromTheStudy) {
    TempDir dir;
    write_text(dir / "model.toml", model_text("\n[report]\noccupant = \"child\"\n"));
    write_text(dir / "doe.toml", doe_text());
    const StudyFile study = load_study(dir / "doe.toml");
    const ModelStudy model = load_model(study);
    const DoeInputs in = doe_inputs(study, model);
    EXPECT_EQ(in.hic_limit, 1200.0);
    EXPECT_TRUE(in.kriging_nugget);
    EXPECT_EQ(in.confirm_budget, 4);
    EXPECT_EQ(in.cliff_distance, 0.1);
    EXPECT_TRUE(surrogate_spec("kriging_gaussian", true).kriging.estimate_nugget);
    EXPECT_FALSE(surrogate_spec("kriging_gaussian").kriging.estimate_nugget);
    write_text(dir / "model.toml", model_text());
    const StudyFile adult = load_study(dir / "doe.toml");
    EXPECT_EQ(doe_inputs(adult, load_model(adult)).hic_limit, 1000.0);
    // Out-of-range values are refused at load.
    std::string bad = doe_text();
    bad.replace(bad.find("cliff_distance = 0.1"), 20, "cliff_distance = 2.0");
    write_text(dir / "doe.toml", bad);
    EXPECT_THROW(load_study(dir / "doe.toml"), Error);
}

}  // namespace
}  // namespace crushpad::studies
