// The calibrate study kind, on a short sled run (0.05 s settling, 0.1 s of a 19 g pulse): a fit to
// the model's own lumbar history at a known stiffness returns it and writes the report, summary,
// overlay charts and the calibrated parameter file; a sled study loads that file through
// model.parameter_file (its own [[parameters]] on top); bad input is refused before anything runs,
// at the file, line and key that caused it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/csv.hpp"
#include "studies/runner/kinds/kind_sled.hpp"
#include "studies/runner/kinds/model_study.hpp"
#include "studies/runner/schema/study_file.hpp"
#include "test_support.hpp"

namespace crushpad::studies {
namespace {

using testing::TempDir;

const std::string model_study = R"([study]
name = "m"
kind = "sled"
[pulse]
peak = "19 g"
time_to_peak = "0.05 s"
delta_v = "31 ft/s"
pitch = "60 deg"
[simulation]
duration = "0.1 s"
settle_time = "0.05 s"
)";

constexpr double truth_factor = 1.3;
const std::string key = "lumbar.axial_stiffness";

// m.toml and test.csv: the model's lumbar load and HIC at 1.3 times its lumbar stiffness.
struct Fixture {
    double base = 0.0, truth = 0.0, hic = 0.0;
};

Fixture write_model_and_test(const TempDir& dir) {
    testing::write_text(dir / "m.toml", model_study);
    const ModelStudy m = load_model_study(dir / "m.toml");
    Fixture f;
    f.base = m.model->base_value(key);
    f.truth = truth_factor * f.base;
    core::ParameterPoint p;
    p.numbers = {{key, f.truth}};
    const core::ModelOutput out = m.model->evaluate(p);
    core::TimeSeries lumbar = out.history("lumbar_compression_lbf");
    lumbar.name = "lumbar";
    core::write_csv_channels(dir / "test.csv", {lumbar});
    f.hic = out.scalars.at("hic");
    return f;
}

std::string calibrate_study(const Fixture& f, const std::string& extra_parameter = "", const std::string& channel = "",
                            const std::string& fits = "") {
    return R"([study]
name = "c"
kind = "calibrate"

[[parameters]]
key = "lumbar.axial_stiffness"
scale = "log"
min = "2e5 N/m"
max = "2e7 N/m"
truth = ")" + core::message_number(f.truth) + R"( N/m"
)" + extra_parameter + R"(
[[experiments]]
name = "t19"
model = "m.toml"
test_file = "test.csv"

[[experiments.channels]]
name = "lumbar"
test_channel = "lumbar"
history = "lumbar_compression_lbf"
)" + channel + R"(
[[experiments]]
name = "p19"
model = "m.toml"

[[experiments.targets]]
response = "hic"
value = )" + core::message_number(f.hic) + R"(

[[experiments.targets.codes]]
code = "other"
value = 1.5
)" + fits;
}

// Expects the calibrate study `text` to be refused with every one of `parts` in the message.
void expect_refused(const TempDir& dir, const std::string& text, const std::vector<std::string>& parts) {
    testing::write_text(dir / "bad.toml", text);
    try {
        load_study(dir / "bad.toml");
        ADD_FAILURE() << "accepted:\n" << text;
    } catch (const Error& e) {
        const std::string what = e.what();
        for (const std::string& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
    }
}

TEST(CalibrateKind, FitsTheTruthWritesItsResultsAndASledStudyLoadsTheParameterFile) {
    TempDir dir;
    const Fixture f = write_model_and_test(dir);
    // A second parameter that fit "a" leaves out ([[fits]].parameters) and fit "b" fits: "a" does
    // not fit it, and the report's table says so.
    testing::write_text(dir / "c.toml",
                        calibrate_study(f, "[[parameters]]\nkey = \"lumbar.axial_damping\"\nmin = \"100 N s/m\"\nmax = \"1e5 N s/m\"\n", "",
                                        "[[fits]]\nname = \"a\"\nfit = [\"t19\"]\nparameters = [\"lumbar.axial_stiffness\"]\n"
                                        "[[fits]]\nname = \"b\"\nfit = [\"t19\"]\n"));
    const testing::CliResult r = testing::cli({"run", dir / "c.toml", "--out", dir / "out"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::filesystem::path out = dir.path() / "out";
    for (const char* file : {"report.md", "summary.json", "calibrated_a.toml", "a_fit_t19_lumbar.png", "a_fit_t19_lumbar.svg"})
        EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
    const nlohmann::json s = nlohmann::json::parse(testing::read_text(out / "summary.json"));
    const nlohmann::json& fit = s.at("fits").at(0);
    EXPECT_EQ(fit.at("predict"), nlohmann::json::array({"p19"}));
    ASSERT_EQ(fit.at("parameters").size(), 1u);
    EXPECT_EQ(fit.at("parameters").at(0).at("name"), key);
    EXPECT_EQ(s.at("fits").at(1).at("parameters").size(), 2u);
    const double value = fit.at("parameters").at(0).at("value").get<double>();
    EXPECT_NEAR(value / f.truth, 1.0, 1e-3);
    // The prediction (HIC of a test not fitted to, made at the truth) comes out right too.
    const nlohmann::json& hic = fit.at("predicted").at(0).at("targets").at(0);
    EXPECT_NEAR(hic.at("calibrated_error").get<double>(), 0.0, 1e-3);
    const std::string report = testing::read_text(out / "report.md");
    for (const char* part : {"## Fit `a`", "Known values against the reported intervals", "beside other codes", "a_fit_t19_lumbar.png",
                             "Prediction (tests not fitted to)", "| lumbar.axial_damping | N*s/m | 2000 | not fitted | "})
        EXPECT_NE(report.find(part), std::string::npos) << part;

    // A sled study with the calibrated file gets the calibrated value; its own [[parameters]] win.
    testing::write_text(dir / "s.toml", model_study + "[model]\nparameter_file = \"out/calibrated_a.toml\"\n");
    EXPECT_EQ(sled_inputs(load_study(dir / "s.toml").values).variants.at(0).setup.parameters.at(key), value);
    testing::write_text(dir / "s2.toml", model_study + "[model]\nparameter_file = \"out/calibrated_a.toml\"\n"
                                                      "[[parameters]]\nname = \"lumbar.axial_stiffness\"\nvalue = 1.0e6\n");
    EXPECT_EQ(sled_inputs(load_study(dir / "s2.toml").values).variants.at(0).setup.parameters.at(key), 1.0e6);
}

TEST(CalibrateKind, BadInputIsRefusedAtTheFileLineAndKey) {
    TempDir dir;
    const Fixture f = write_model_and_test(dir);
    const std::string file = (dir / "bad.toml");
    std::string text = calibrate_study(f);
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string t = text;
        t.replace(t.find(from), from.size(), to);
        return t;
    };
    expect_refused(dir, replaced("key = \"lumbar.axial_stiffness\"", "key = \"lumbar.axial_stifness\""),
                   {file + ":6:", "parameters[1].key", "lumbar.axial_stifness", "lumbar.axial_stiffness"});
    expect_refused(dir, replaced("min = \"2e5 N/m\"", "min = \"1 N/m\""), {file + ":8:", "parameters[1].min", "lower bound"});
    expect_refused(dir, replaced("min = \"2e5 N/m\"", "min = \"2e5 N\""), {"parameters[1].min", "N/m"});
    expect_refused(dir, replaced("history = \"lumbar_compression_lbf\"", "history = \"lumbar_compresion_lbf\""),
                   {"experiments[1].channels[1].history", "lumbar_compression_lbf"});
    expect_refused(dir, replaced("test_channel = \"lumbar\"", "test_channel = \"lumbr\""),
                   {"experiments[1].channels[1].test_channel", "lumbr", "test.csv"});
    expect_refused(dir, replaced("test_file = \"test.csv\"", "test_file = \"missing.csv\""), {"experiments[1].test_file", "missing.csv"});
    expect_refused(dir, replaced("model = \"m.toml\"", "model = \"c.toml\""), {"experiments[1].model", "c.toml"});
    expect_refused(dir, replaced("response = \"hic\"", "response = \"hicc\""), {"experiments[2].targets[1].response", "hicc"});
    expect_refused(dir, text + "[[fits]]\nname = \"a\"\nfit = [\"t20\"]\n", {"fits[1].fit", "t20", "experiments: p19, t19"});
    expect_refused(dir, text + "[[fits]]\nname = \"a\"\nfit = [\"t19\"]\npredict = [\"t19\"]\n", {"fits[1].predict", "t19"});
    // A fit's own parameter list names [[parameters]] keys, each of which applies to a fitted test.
    expect_refused(dir, text + "[[fits]]\nname = \"a\"\nfit = [\"t19\"]\nparameters = [\"lumbar.axial_stifness\"]\n",
                   {"fits[1].parameters", "lumbar.axial_stifness", "did you mean 'lumbar.axial_stiffness'"});
    expect_refused(dir, replaced("scale = \"log\"", "scale = \"log\"\nexperiments = [\"p19\"]") +
                            "[[fits]]\nname = \"a\"\nfit = [\"t19\"]\nparameters = [\"lumbar.axial_stiffness\"]\n",
                   {"fits[1].parameters", "applies to none of this fit's experiments (t19)"});
    expect_refused(dir, replaced("name = \"lumbar\"\n", "name = \"lumbar\"\nunit = \"g\"\n"), {"experiments[1].channels[1].unit"});
    expect_refused(dir, replaced("test_channel = \"lumbar\"", "test_channel = \"lumbar\"\ntest_unit = \"g\""),
                   {"experiments[1].channels[1].test_unit", "lbf"});
    // Each refusal of the calibrate library names the field it refused; the kind maps that to the
    // study key, whatever the message's wording.
    expect_refused(dir, replaced("min = \"2e5 N/m\"", "min = \"2e5 N/m\"\nstart = \"3e7 N/m\""),
                   {file + ":9:", "parameters[1].start", "outside its bounds"});
    expect_refused(dir, replaced("history = \"lumbar_compression_lbf\"", "history = \"lumbar_compression_lbf\"\nwindow.end = \"5 s\""),
                   {"experiments[1].channels[1].window.end"});
    expect_refused(dir, replaced("history = \"lumbar_compression_lbf\"", "history = \"lumbar_compression_lbf\"\nweight = 0"),
                   {"experiments[1].channels[1].weight"});
    expect_refused(dir, replaced("response = \"hic\"", "response = \"hic\"\nunit = \"lbf\""), {"experiments[2].targets[1].unit", "lbf"});
    // A parameter of some experiments only names experiments that exist.
    expect_refused(dir, replaced("scale = \"log\"", "scale = \"log\"\nexperiments = [\"t91\"]"),
                   {file + ":8:", "parameters[1].experiments", "t91", "experiments: p19, t19"});

    // A sled study pointing at a parameter file that is not there.
    testing::write_text(dir / "s.toml", model_study + "[model]\nparameter_file = \"nope.toml\"\n");
    try {
        load_study(dir / "s.toml");
        ADD_FAILURE() << "a missing parameter file was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("model.parameter_file"), std::string::npos) << e.what();
    }
}

TEST(CalibrateKind, ASyntheticTestIsWrittenAsIsoMmeAndFittedBack) {
    TempDir dir;
    const Fixture f = write_model_and_test(dir);
    std::string text = calibrate_study(f, "", "", "[[fits]]\nname = \"a\"\nfit = [\"t19\"]\n");
    // The t19 test made by the study itself (no noise: the truth comes back to 1e-3).
    const std::string from = "test_file = \"test.csv\"\n";
    text.replace(text.find(from), from.size(), "synthetic.noise = 0\nsynthetic.offset = \"1 ms\"\noffset.fit = true\n");
    const std::string code = "test_channel = \"lumbar\"";
    text.replace(text.find(code), code.size(), "test_channel = \"11LUSP0000H2FOZ0\"");
    testing::write_text(dir / "c.toml", text);
    const testing::CliResult r = testing::cli({"run", dir / "c.toml", "--out", dir / "out"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::filesystem::path mme = dir.path() / "out" / "test_data" / "t19" / "t19.mme";
    ASSERT_TRUE(std::filesystem::exists(mme));
    EXPECT_NE(testing::read_text(mme).find("SYNTHETIC"), std::string::npos);
    const nlohmann::json s = nlohmann::json::parse(testing::read_text(dir.path() / "out" / "summary.json"));
    const nlohmann::json& fit = s.at("fits").at(0);
    EXPECT_NEAR(fit.at("parameters").at(0).at("value").get<double>() / f.truth, 1.0, 1e-3);
    EXPECT_NEAR(fit.at("parameters").at(1).at("value").get<double>(), 1e-3, 1e-5);  // the time offset found

    // A synthetic test is made at the truth: a parameter without one is refused at its line.
    const std::string truth_line = "truth = \"" + core::message_number(f.truth) + " N/m\"\n";
    std::string no_truth = text;
    no_truth.replace(no_truth.find(truth_line), truth_line.size(), "");
    expect_refused(dir, no_truth, {"parameters[1].truth", "synthetic"});
}

}  // namespace
}  // namespace crushpad::studies
