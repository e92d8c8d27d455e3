// The sled study kind: every field's bad value is refused before a run with a message that names
// the file, line and key; the occupant library's own checks (yaw, parameter names and ranges) are
// pointed at the study file's line; inputs arrive in SI; a short run writes its results.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "core/units.hpp"
#include "occupant/sled.hpp"
#include "studies/runner/kinds/kind_sled.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/results/results.hpp"
#include "studies/runner/schema/study_file.hpp"
#include "test_support.hpp"

namespace crushpad::studies {
namespace {

const std::string header = "[study]\nname = \"t\"\nkind = \"sled\"\n";
const std::string far19 = "[pulse]\nfar = \"part23_b1_first_row\"\n";
constexpr double g0 = core::standard_gravity;
constexpr double ft = core::foot_in_metre;
constexpr double deg = core::pi / 180.0;

// Expects `body` to be refused with a message holding every one of `parts`.
void expect_refused(const std::string& body, const std::vector<std::string>& parts, const std::string& file = "bad.toml") {
    try {
        load_study_text(header + body, file);
        ADD_FAILURE() << "accepted:\n" << body;
    } catch (const Error& e) {
        const std::string what = e.what();
        for (const std::string& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
    }
}

std::string literal(const KeySpec& key, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    if (key.type == ValueType::Quantity) return std::string("\"") + buf + " " + std::string(core::si_unit(key.dimension)) + "\"";
    if (key.type == ValueType::Integer) return std::to_string(static_cast<long>(std::floor(v)));
    return buf;
}

// A value just outside a key's lower or upper bound, as TOML text.
std::string below_bound(const KeySpec& key) {
    return literal(key, key.lower->inclusive ? key.lower->value - 1.0 : key.lower->value - 0.5 * std::max(1e-3, std::abs(key.lower->value)));
}
std::string above_bound(const KeySpec& key) {
    return literal(key, key.upper->inclusive ? key.upper->value * 1.5 + 1.0 : key.upper->value + 1.0);
}

bool scalar_number(const KeySpec& key) {
    return key.type == ValueType::Number || key.type == ValueType::Quantity || key.type == ValueType::Integer;
}

// "[a]\nb = value" for the dotted path a.b.
std::string assignment(const std::string& path, const std::string& value) {
    const auto dot = path.rfind('.');
    return "[" + path.substr(0, dot) + "]\n" + path.substr(dot + 1) + " = " + value + "\n";
}

TEST(SledKind, EveryBoundedFieldIsRefusedOutsideItsRangeWithFileLineAndKey) {
    const Schema schema = sled_schema();
    int checked = 0;
    for (const KeySpec& key : schema.keys()) {
        if (key.path.find('.') == std::string::npos || !scalar_number(key)) continue;
        SCOPED_TRACE(key.path);
        if (key.lower) {
            expect_refused(assignment(key.path, below_bound(key)), {"bad.toml:5:", "key '" + key.path + "'"});
            ++checked;
        }
        if (key.upper) {
            expect_refused(assignment(key.path, above_bound(key)), {"bad.toml:5:", "key '" + key.path + "'"});
            ++checked;
        }
    }
    EXPECT_GE(checked, 25);
}

// A variant's keys are checked like the study's, numbered from 1 as a user counts [[variants]].
TEST(SledKind, EveryBoundedVariantFieldIsRefusedWithItsVariantIndex) {
    const Schema schema = sled_schema();
    const KeySpec* variants = schema.find("variants");
    ASSERT_NE(variants, nullptr);
    int checked = 0;
    for (const KeySpec& key : variants->item_schema->keys()) {
        if (!key.lower || !scalar_number(key)) continue;
        SCOPED_TRACE(key.path);
        expect_refused("[[variants]]\nname = \"a\"\n[[variants]]\nname = \"b\"\n" + key.path + " = " + below_bound(key) + "\n",
                       {"bad.toml:8:", "key 'variants[2]." + key.path + "'"});
        ++checked;
    }
    EXPECT_GE(checked, 12);
}

TEST(SledKind, BadChoicesUnitsAndNamesAreRefused) {
    expect_refused("[pulse]\nfar = \"part23_b3\"\n", {"bad.toml:5:", "pulse.far", "part23_b1_first_row", "part25_b1"});
    expect_refused(far19 + "[restraint]\nkind = \"3_point\"\n", {"bad.toml:7:", "restraint.kind", "5_point"});
    expect_refused(far19 + "[restraint]\nwebbing = \"kevlar\"\n", {"bad.toml:7:", "restraint.webbing", "nylon"});
    expect_refused(far19 + "[seat]\ncushion = \"memory_foam\"\n", {"bad.toml:7:", "seat.cushion", "baseline"});
    expect_refused(far19 + "[report]\noccupant = \"senior\"\n", {"bad.toml:7:", "report.occupant", "child"});
    expect_refused("[pulse]\npeak = 19\ntime_to_peak = \"50 ms\"\ndelta_v = \"31 ft/s\"\n", {"bad.toml:5:", "pulse.peak"});
    expect_refused("[pulse]\npeak = \"19 furlongs\"\ntime_to_peak = \"50 ms\"\ndelta_v = \"31 ft/s\"\n",
                   {"bad.toml:5:", "pulse.peak", "m/s^2"});
    expect_refused(far19 + "[simulation]\nstpe = \"0.1 ms\"\n", {"bad.toml:7:", "step"});
    expect_refused(far19 + "[[variants]]\nname = \"a b/c\"\n", {"bad.toml:7:", "variants[1].name"});
    expect_refused(far19 + "[[orderings]]\nresponse = \"hick\"\nvariants = [\"a\", \"b\"]\n",
                   {"bad.toml:7:", "orderings[1].response", "hic"});
}

TEST(SledKind, UnknownParameterNameGetsTheNearestNameAndBadValuesTheirRange) {
    expect_refused(far19 + "[[parameters]]\nname = \"lumbar.axial_stifness\"\nvalue = 2e6\n",
                   {"bad.toml:7:", "parameters[1].name", "lumbar.axial_stifness", "did you mean 'lumbar.axial_stiffness'"});
    expect_refused(far19 + "[[parameters]]\nname = \"lumbar.axial_stiffness\"\nvalue = 1.0\n",
                   {"bad.toml:8:", "parameters[1].value", "lumbar.axial_stiffness", "valid: >= 1000 N/m, <= 1000000000 N/m"});
    expect_refused(far19 + "[[parameters]]\nname = \"lap_belt.slack\"\nvalue = 0.01\n[[parameters]]\nname = "
                           "\"lap_belt.slack\"\nvalue = 0.02\n",
                   {"bad.toml:10:", "parameters[2].name", "twice"});
    // A harness-only parameter with a lap belt variant: named with the variant.
    expect_refused(far19 + "[[parameters]]\nname = \"crotch_strap.slack\"\nvalue = 0.01\n[[variants]]\nname = \"lap\"\n"
                           "restraint.kind = \"lap_belt\"\n",
                   {"bad.toml:7:", "parameters[1].name", "variant 'lap'"});
}

TEST(SledKind, AYawedPulseIsRefusedAtItsKeyBecauseTheModelIsPlanar) {
    expect_refused("[pulse]\nfar = \"part25_b2\"\n", {"bad.toml:5:", "pulse.far", "planar"});
    expect_refused("[pulse]\nfar = \"part25_b2\"\nyaw = \"10 deg\"\n", {"bad.toml:6:", "pulse.yaw", "planar", "yaw"});
    expect_refused("[pulse]\npeak = \"16 g\"\ntime_to_peak = \"0.09 s\"\ndelta_v = \"44 ft/s\"\n[[variants]]\nname = "
                   "\"a\"\npulse.yaw = \"-10 deg\"\n",
                   {"bad.toml:10:", "variants[1].pulse.yaw", "planar"});
    // The (b)(2) pulse without its yaw is accepted: its longitudinal component.
    const StudyFile ok = load_study_text(header + "[pulse]\nfar = \"part25_b2\"\nyaw = \"0 deg\"\n", "ok.toml");
    EXPECT_EQ(sled_inputs(ok.values).variants.at(0).spec.yaw, 0.0);
}

TEST(SledKind, PulseDefinitionsMustBeCompleteAndSingle) {
    expect_refused("[pulse]\npeak = \"19 g\"\ntime_to_peak = \"50 ms\"\n", {"bad.toml:5:", "pulse.peak", "pulse.delta_v"});
    expect_refused("[pulse]\nfar = \"part25_b1\"\npeak = \"19 g\"\n", {"bad.toml:6:", "pulse.peak", "one pulse"});
    expect_refused("[pulse]\nfar = \"part25_b1\"\nchannel = \"sled\"\n", {"bad.toml:6:", "pulse.channel", "pulse.file"});
    // A fall time that would be negative: 19 g for 100 ms to peak needs more than 31 ft/s.
    expect_refused("[pulse]\npeak = \"19 g\"\ntime_to_peak = \"150 ms\"\ndelta_v = \"31 ft/s\"\n",
                   {"bad.toml:7:", "pulse.delta_v"});
    expect_refused(far19 + "[simulation]\nstep = \"0.1 ms\"\noutput_interval = \"0.15 ms\"\n",
                   {"bad.toml:8:", "simulation.output_interval", "multiple"});
}

TEST(SledKind, MissingFilesAreRefusedAtTheirKeys) {
    expect_refused("[pulse]\nfile = \"no_such_pulse.csv\"\nchannel = \"sled\"\n", {"bad.toml:5:", "pulse.file", "no_such_pulse.csv"});
    expect_refused("[pulse]\nfile = \"no_such_pulse.csv\"\n", {"bad.toml:5:", "pulse.file", "pulse.channel"});
    expect_refused(far19 + "[occupant]\ndata_set = \"no_such_dummy.toml\"\n", {"bad.toml:7:", "occupant.data_set", "no_such_dummy"});
    expect_refused(far19 + "[bulkhead]\ndistance = \"0.8 m\"\npadding = \"no_such_padding.csv\"\n",
                   {"bad.toml:8:", "bulkhead.padding", "no_such_padding.csv"});
    expect_refused(far19 + "[bulkhead]\npadding = \"p.csv\"\n", {"bad.toml:7:", "bulkhead.padding", "bulkhead.distance"});
}

TEST(SledKind, CrossKeyChecksAreLocated) {
    expect_refused(far19 + "[seat]\ncushion = \"user\"\n", {"bad.toml:7:", "seat.cushion", "cushion_thickness"});
    expect_refused(far19 + "[seat]\ncushion = \"user\"\ncushion_thickness = \"2 in\"\ncushion_strain = [0.0, 0.5, 0.4]\n"
                           "cushion_stress = [\"0 kPa\", \"10 kPa\", \"20 kPa\"]\n",
                   {"bad.toml:9:", "seat.cushion_strain"});
    expect_refused(far19 + "[[variants]]\nname = \"a\"\n[[variants]]\nname = \"a\"\n", {"bad.toml:9:", "variants[2].name", "twice"});
    expect_refused(far19 + "[[variants]]\nname = \"a\"\n[[variants]]\nname = \"b\"\n[[orderings]]\nresponse = \"hic\"\n"
                           "variants = [\"a\", \"c\"]\n",
                   {"bad.toml:12:", "orderings[1].variants", "'c'", "a, b"});
}

TEST(SledKind, InputsAreConvertedToTheSledSpecInSI) {
    const StudyFile study = load_study_text(
        header +
            "[pulse]\npeak = \"19 g\"\ntime_to_peak = \"50 ms\"\ndelta_v = \"31 ft/s\"\npitch = \"60 deg\"\n"
            "[restraint]\nkind = \"lap_belt\"\nwebbing = \"nylon\"\n"
            "[simulation]\nduration = \"120 ms\"\nstep = \"0.05 ms\"\nsettle_time = \"0.2 s\"\n"
            "[reference]\nsource = \"seed\"\nhic = 97.7\nlumbar_load = \"6672 N\"\nhead_excursion = \"0.254 m\"\n"
            "[[parameters]]\nname = \"lumbar.axial_stiffness\"\nvalue = 2.5e6\n"
            "[[variants]]\nname = \"belt\"\n"
            "[[variants]]\nname = \"harness\"\nrestraint.kind = \"5_point\"\nseat.cushion = \"soft\"\npulse.far = \"part25_b1\"\n"
            "reference.hic = 50\n",
        "ok.toml");
    const SledInputs in = sled_inputs(study.values);
    ASSERT_EQ(in.variants.size(), 2u);
    const auto& a = in.variants[0];
    EXPECT_EQ(a.name, "belt");
    ASSERT_TRUE(a.spec.pulse.has_value());
    EXPECT_DOUBLE_EQ(a.spec.pulse->peak, 19 * g0);
    EXPECT_DOUBLE_EQ(a.spec.pulse->time_to_peak, 0.05);
    EXPECT_DOUBLE_EQ(a.spec.pulse->delta_v, 31 * ft);
    EXPECT_NEAR(a.spec.pitch, 60 * deg, 1e-12);
    EXPECT_EQ(a.spec.yaw, 0.0);
    EXPECT_DOUBLE_EQ(a.spec.duration, 0.12);
    EXPECT_DOUBLE_EQ(a.spec.step, 5e-5);
    EXPECT_DOUBLE_EQ(a.spec.settle_time, 0.2);
    EXPECT_EQ(a.spec.seat.restraint.kind, occupant::RestraintKind::LapBelt);
    EXPECT_EQ(a.spec.seat.restraint.webbing, "nylon");
    EXPECT_EQ(a.spec.parameters.at("lumbar.axial_stiffness"), 2.5e6);
    EXPECT_DOUBLE_EQ(*a.reference.hic, 97.7);
    EXPECT_NEAR(*a.reference.lumbar_lb, 6672.0 / core::lbf_in_newton, 1e-9);
    EXPECT_NEAR(*a.reference.head_excursion_in, 10.0, 1e-12);
    EXPECT_EQ(a.reference.source, "seed");
    // The second variant overrides restraint, cushion and pulse (its pitch from the FAR pulse
    // unless the study's pitch overrides it: here it does) and has its own reference.
    const auto& b = in.variants[1];
    EXPECT_EQ(b.spec.seat.restraint.kind, occupant::RestraintKind::FivePoint);
    EXPECT_EQ(b.spec.seat.restraint.webbing, "nylon");
    EXPECT_DOUBLE_EQ(b.spec.pulse->peak, 14 * g0);
    EXPECT_DOUBLE_EQ(b.spec.pulse->delta_v, 35 * ft);
    bool soft = false;
    for (const auto& s : b.spec.seat.surfaces)
        if (s.name == "seat_pan") soft = s.cushion.name == "soft";
    EXPECT_TRUE(soft);
    EXPECT_DOUBLE_EQ(*b.reference.hic, 50.0);
    // Reference values and source the variant leaves out are the study's.
    EXPECT_NEAR(*b.reference.lumbar_lb, 6672.0 / core::lbf_in_newton, 1e-9);
    EXPECT_EQ(b.reference.source, "seed");
    EXPECT_EQ(in.occupant, "adult");
    EXPECT_DOUBLE_EQ(in.agreement_factor, 2.0);

    const StudyFile child = load_study_text(header + "[occupant]\ndata_set = \"child_3yo\"\n[pulse]\nfar = \"part25_b1\"\n", "c.toml");
    const SledInputs c = sled_inputs(child.values);
    EXPECT_EQ(c.occupant, "child");
    EXPECT_EQ(c.variants[0].spec.seat.restraint.kind, occupant::RestraintKind::FivePoint);  // the child seat's

    // Without a pulse: the regulation's for the occupant.
    const SledInputs adult = sled_inputs(load_study_text(header, "d.toml").values);
    EXPECT_DOUBLE_EQ(adult.variants[0].spec.pulse->peak, 19 * g0);
    EXPECT_NEAR(adult.variants[0].spec.pitch, 60 * deg, 1e-12);
    const SledInputs kid = sled_inputs(load_study_text(header + "[occupant]\ndata_set = \"child_3yo\"\n", "d.toml").values);
    EXPECT_DOUBLE_EQ(kid.variants[0].spec.pulse->peak, 14 * g0);
}

TEST(SledKind, MeasuredPulseAndBulkheadPaddingAreReadFromFilesBesideTheStudy) {
    const testing::TempDir dir;
    // A measured pulse in m/s^2 (unit in the header): converted to g.
    std::string csv = "time (s),sled (m/s^2)\n";
    for (int i = 0; i <= 100; ++i) csv += std::to_string(i * 1e-3) + "," + std::to_string(i <= 50 ? 98.0665 : 0.0) + "\n";
    testing::write_text(dir.path() / "pulse.csv", csv);
    // A head_impact force_indentation.csv with loading and rebound: only the loading branch is kept.
    testing::write_text(dir.path() / "padding.csv",
                        "crush (m),force (N),force_lbf (lbf)\n0,0,0\n0.01,2000,0\n0.02,3000,0\n0.015,1000,0\n0.012,0,0\n");
    const std::string study = dir / "s.toml";
    testing::write_text(study, header + "[pulse]\nfile = \"pulse.csv\"\nchannel = \"sled\"\npitch = \"10 deg\"\n"
                                        "[bulkhead]\ndistance = \"0.9 m\"\npadding = \"padding.csv\"\n");
    const SledInputs in = sled_inputs(load_study(study).values);
    const auto& spec = in.variants.at(0).spec;
    ASSERT_TRUE(spec.measured_pulse.has_value());
    EXPECT_FALSE(spec.pulse.has_value());
    EXPECT_EQ(spec.measured_pulse->unit, "g");
    EXPECT_NEAR(spec.measured_pulse->y[10], 10.0, 1e-9);
    EXPECT_NEAR(spec.pitch, 10 * deg, 1e-12);
    const occupant::Surface* bulkhead = nullptr;
    for (const auto& s : spec.seat.surfaces)
        if (s.name == "bulkhead") bulkhead = &s;
    ASSERT_NE(bulkhead, nullptr);
    ASSERT_TRUE(bulkhead->padding.has_value());
    EXPECT_EQ(bulkhead->padding->x, (std::vector<double>{0.0, 0.01, 0.02}));
    EXPECT_EQ(bulkhead->padding->y, (std::vector<double>{0.0, 2000.0, 3000.0}));
    // A padding file in the wrong unit is refused at its key.
    testing::write_text(dir.path() / "padding_in.csv", "crush (in),force (N)\n0,0\n1,2000\n");
    testing::write_text(study, header + far19 + "[bulkhead]\ndistance = \"0.9 m\"\npadding = \"padding_in.csv\"\n");
    EXPECT_THROW(
        {
            try {
                load_study(study);
            } catch (const Error& e) {
                EXPECT_NE(std::string(e.what()).find(":8:"), std::string::npos) << e.what();
                EXPECT_NE(std::string(e.what()).find("give it in m"), std::string::npos) << e.what();
                throw;
            }
        },
        Error);
}

// Two short variants of a child frontal test (lap belt against a harness): every file is written,
// the summary's numbers are those of the occupant model for the same spec, the comparison with
// the references and the ordering verdict follow from them.
// Runs the study with its results written to `out`.
StudyOutcome run_into(const StudyFile& study, const std::filesystem::path& out) {
    ResultDir results(out);
    return study.kind->run(study, results, [](double, std::string_view) {});
}

TEST(SledKind, AShortRunWithTwoVariantsWritesItsResults) {
    const StudyFile study = load_study_text(
        header +
            "[occupant]\ndata_set = \"child_3yo\"\n"
            "[pulse]\npeak = \"16 g\"\ntime_to_peak = \"0.09 s\"\ndelta_v = \"44 ft/s\"\n"
            "[simulation]\nduration = \"80 ms\"\nsettle_time = \"0.1 s\"\nstep = \"0.2 ms\"\noutput_interval = \"0.2 ms\"\n"
            "[[variants]]\nname = \"lap\"\nrestraint.kind = \"lap_belt\"\nreference.hic = 2504\n"
            "reference.head_excursion = \"15.2 in\"\n"
            "[[variants]]\nname = \"harness\"\nrestraint.kind = \"5_point\"\nreference.hic = 108\n"
            "[[orderings]]\nresponse = \"head_excursion_in\"\nvariants = [\"lap\", \"harness\"]\n",
        "small.toml");
    const testing::TempDir dir;
    const auto out = dir.path() / "out";
    const StudyOutcome outcome = run_into(study, out);
    for (const char* f : {"summary.json", "report.md", "histories_lap.csv", "histories_harness.csv", "animation_lap.html",
                          "animation_harness.html", "head_acceleration.svg", "head_acceleration.png", "lumbar_load.png",
                          "head_excursion.png", "belt_loads.png", "sled_pulse.png"})
        EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
    const nlohmann::json summary = nlohmann::json::parse(testing::read_text(out / "summary.json"));
    ASSERT_EQ(summary["variants"].size(), 2u);
    const SledInputs in = sled_inputs(study.values);
    std::vector<double> excursion;
    for (std::size_t i = 0; i < 2; ++i) {
        const nlohmann::json& v = summary["variants"][i];
        const auto direct = occupant::run_sled_test(in.variants[i].spec).responses();
        EXPECT_EQ(v["outputs"]["hic"].get<double>(), direct.at("hic"));
        EXPECT_EQ(v["outputs"]["lumbar_lb"].get<double>(), direct.at("lumbar_lb"));
        EXPECT_GT(direct.at("head_g"), 1.0);
        excursion.push_back(direct.at("head_excursion_in"));
        const double hic = direct.at("hic"), ref = i == 0 ? 2504.0 : 108.0;
        ASSERT_GE(v["compared"].size(), 1u);
        EXPECT_EQ(v["compared"][0]["quantity"], "hic");
        EXPECT_EQ(v["compared"][0]["within_factor"].get<bool>(), hic >= ref / 2 && hic <= ref * 2);
        EXPECT_EQ(v["pass"].get<bool>(), hic <= 1200 && direct.at("lumbar_lb") <= 300 && direct.at("femur_lb") <= 600);
    }
    EXPECT_EQ(summary["orderings"][0]["reproduced"].get<bool>(), excursion[0] > excursion[1]);
    EXPECT_EQ(summary["occupant_limits"], "child");
    const std::string report = testing::read_text(out / "report.md");
    EXPECT_NE(report.find("| lap | HIC |"), std::string::npos);
    EXPECT_NE(report.find("head_excursion_in: lap"), std::string::npos);
    ASSERT_TRUE(outcome.verdict.has_value());
    EXPECT_EQ(outcome.lines.size(), 3u);
}

TEST(SledKind, TheSeedStudiesAreValid) {
    for (const char* name : {"seed_hybrid2_19g_60pitch", "seed_hybrid2_26g_60pitch", "seed_child_frontal_16g",
                             "seed_child_vertical_14g"}) {
        SCOPED_TRACE(name);
        const StudyFile study = load_study(std::string(CRUSHPAD_SOURCE_DIR) + "/studies/" + name + ".toml");
        EXPECT_EQ(study.kind->name, "sled");
        EXPECT_FALSE(sled_inputs(study.values).variants.empty());
    }
}

}  // namespace
}  // namespace crushpad::studies

namespace crushpad::studies {
namespace {

const char* coarse_padding = R"([study]
name = "pad"
kind = "head_impact"
[headform]
kind = "rigid_sphere"
mass = "4.54 kg"
radius = "82.5 mm"
velocity = "30 ft/s"
[padding]
length = "0.2 m"
width = "0.2 m"
element_size = "25 mm"
rigid_backing = true
quarter_symmetry = true
[[padding.layers]]
thickness = "100 mm"
elements = 4
material = "seed_ideal_padding"
[solver]
end_time = "30 ms"
mass_scaling_time_step = "3 us"
)";

// The bulkhead chain: the padding's head_impact run comes first, its force-crush curve is the
// padded variant's head padding, the bare variant strikes the bulkhead through the head's flesh only.
// Run as `crushpad run studies/strike.toml` runs it: the study in its own folder, the results in a
// folder relative to the working directory (the curve must be found from the study's folder too).
TEST(SledKind, ABulkheadPaddingComesFromAHeadImpactRunInTheSameStudy) {
    const testing::TempDir dir;
    std::filesystem::create_directories(dir.path() / "studies");
    testing::write_text(dir.path() / "studies" / "pad.toml", coarse_padding);
    testing::write_text(dir.path() / "studies" / "strike.toml",
                        header + "[pulse]\nfar = \"part25_b2\"\nyaw = \"0 deg\"\n[restraint]\nkind = \"lap_belt\"\n"
                                 "[bulkhead]\ndistance = \"30 in\"\n"
                                 "[simulation]\nduration = \"0.2 s\"\nstep = \"0.2 ms\"\noutput_interval = \"0.2 ms\"\n"
                                 "[[variants]]\nname = \"padded\"\nbulkhead.padding_study = \"pad.toml\"\n"
                                 "[[variants]]\nname = \"bare\"\nbulkhead.padding_study = \"none\"\n");
    const StudyFile study = load_study(dir.path() / "studies" / "strike.toml");
    const std::filesystem::path cwd = std::filesystem::current_path();
    std::filesystem::current_path(dir.path());
    struct Back {
        std::filesystem::path to;
        ~Back() { std::filesystem::current_path(to); }
    } back{cwd};
    ResultDir results(std::filesystem::path("results") / "strike");
    study.kind->run(study, results, [](double, std::string_view) {});
    const auto out = dir.path() / "results" / "strike";
    EXPECT_TRUE(std::filesystem::exists(out / "padding_pad_force_crush.csv"));
    const nlohmann::json summary = nlohmann::json::parse(testing::read_text(out / "summary.json"));
    ASSERT_EQ(summary["padding_runs"].size(), 1u);
    EXPECT_EQ(summary["padding_runs"][0]["study"], "pad.toml");
    EXPECT_EQ(summary["variants"][0]["padding_study"], "pad.toml");
    EXPECT_TRUE(summary["variants"][1]["padding_study"].is_null());
    const auto& padded = summary["variants"][0]["head_strike"];
    const auto& bare = summary["variants"][1]["head_strike"];
    ASSERT_TRUE(padded["struck"].get<bool>());
    ASSERT_TRUE(bare["struck"].get<bool>());
    EXPECT_EQ(padded["what"], "bulkhead/head");
    // The padding spreads the strike: a lower peak force and HIC than the bare bulkhead.
    EXPECT_LT(padded["peak_force_lbf"].get<double>(), bare["peak_force_lbf"].get<double>());
    EXPECT_LT(padded["hic"].get<double>(), bare["hic"].get<double>());
    EXPECT_NE(testing::read_text(out / "report.md").find("## Bulkhead padding"), std::string::npos);
}

TEST(SledKind, APaddingStudyNeedsABulkheadAndAFile) {
    const testing::TempDir dir;
    testing::write_text(dir.path() / "a.toml", header + "[bulkhead]\npadding_study = \"pad.toml\"\n");
    try {
        sled_inputs(load_study(dir.path() / "a.toml").values);
        ADD_FAILURE() << "a padding study without bulkhead.distance was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("bulkhead.padding_study"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("bulkhead.distance"), std::string::npos) << e.what();
    }
    testing::write_text(dir.path() / "b.toml", header + "[bulkhead]\ndistance = \"30 in\"\npadding_study = \"missing.toml\"\n");
    try {
        sled_inputs(load_study(dir.path() / "b.toml").values);
        ADD_FAILURE() << "a missing padding study was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace crushpad::studies

namespace crushpad::studies {
namespace {

TEST(SledKind, AVariantChoosesTheSpineModel) {
    // Bushing and flexible column side by side in one study: each variant's spec carries its own.
    const StudyFile study = load_study_text(header +
                                                "[[variants]]\nname = \"bushing\"\n"
                                                "[[variants]]\nname = \"flexible\"\nlumbar.model = \"flexible\"\n",
                                            "spines.toml");
    const SledInputs in = sled_inputs(study.values);
    ASSERT_EQ(in.variants.size(), 2u);
    EXPECT_EQ(in.variants[0].spec.lumbar_model, occupant::LumbarModel::Bushing);
    EXPECT_EQ(in.variants[1].spec.lumbar_model, occupant::LumbarModel::Flexible);
}

// [[tests]]: a variant that names a test takes the test's pulse and reference under its own keys;
// a study with one test needs no `test` key.
TEST(SledKind, AVariantTakesItsTestsPulseAndReferenceUnderItsOwn) {
    const StudyFile study = load_study_text(
        header +
            "[[tests]]\nname = \"t26\"\npulse.peak = \"26 g\"\npulse.time_to_peak = \"0.05 s\"\npulse.delta_v = \"42 ft/s\"\n"
            "pulse.pitch = \"60 deg\"\nreference.source = \"T1.2\"\nreference.hic = 252\nreference.lumbar_load = \"3327 lbf\"\n"
            "[[tests.codes]]\ncode = \"X\"\nsource = \"T1.2\"\nhic = 381\n"
            "[[tests]]\nname = \"t19\"\npulse.far = \"part23_b1_first_row\"\nreference.hic = 97.7\n"
            "[[variants]]\nname = \"a\"\ntest = \"t26\"\n"
            "[[variants]]\nname = \"b\"\ntest = \"t26\"\nlumbar.model = \"flexible\"\nreference.hic = 250\n"
            "[[variants]]\nname = \"c\"\ntest = \"t19\"\n",
        "tests.toml");
    const SledInputs in = sled_inputs(study.values);
    ASSERT_EQ(in.variants.size(), 3u);
    ASSERT_EQ(in.tests.size(), 2u);
    EXPECT_EQ(in.variants[0].test, "t26");
    ASSERT_TRUE(in.variants[0].spec.pulse.has_value());
    EXPECT_DOUBLE_EQ(in.variants[0].spec.pulse->peak, 26 * g0);
    EXPECT_DOUBLE_EQ(in.variants[0].spec.pulse->delta_v, 42 * ft);
    EXPECT_NEAR(in.variants[0].spec.pitch, 60 * deg, 1e-12);
    EXPECT_EQ(in.variants[0].reference.hic, 252.0);
    EXPECT_NEAR(*in.variants[0].reference.lumbar_lb, 3327.0, 1e-9);
    EXPECT_EQ(in.variants[1].reference.hic, 250.0);  // the variant's own on top
    EXPECT_EQ(in.variants[1].spec.lumbar_model, occupant::LumbarModel::Flexible);
    ASSERT_TRUE(in.variants[2].spec.pulse.has_value());
    EXPECT_DOUBLE_EQ(in.variants[2].spec.pulse->peak, 19 * g0);
    EXPECT_DOUBLE_EQ(in.variants[2].spec.pulse->delta_v, 31 * ft);
    EXPECT_EQ(in.tests[0].codes.size(), 1u);
    EXPECT_EQ(in.tests[0].codes[0].hic, 381.0);
    EXPECT_FALSE(in.tests[0].codes[0].lumbar_lb.has_value());
    EXPECT_EQ(in.tests[0].reference.hic, 252.0);  // the test's own, not a variant's

    const SledInputs one = sled_inputs(load_study_text(header + far19 +
                                                           "[[tests]]\nname = \"only\"\nreference.hic = 97.7\n"
                                                           "[[variants]]\nname = \"a\"\n[[variants]]\nname = \"b\"\n"
                                                           "lumbar.model = \"flexible\"\n",
                                                       "one.toml")
                                           .values);
    EXPECT_EQ(one.variants[1].test, "only");
    EXPECT_EQ(one.variants[1].reference.hic, 97.7);
}

TEST(SledKind, TestsAndGrowthAreRefusedWhereTheyAreWrong) {
    const std::string two = far19 + "[[tests]]\nname = \"x\"\n[[tests]]\nname = \"y\"\n";
    expect_refused(two + "[[variants]]\nname = \"a\"\ntest = \"x\"\n[[variants]]\nname = \"b\"\ntest = \"z\"\n",
                   {"bad.toml:", "variants[2].test", "no test named 'z'", "x, y"});
    expect_refused(two + "[[variants]]\nname = \"a\"\ntest = \"x\"\n[[variants]]\nname = \"b\"\n",
                   {"variants[2].name", "name the test", "2 [[tests]]"});
    expect_refused(two + "[[variants]]\nname = \"a\"\ntest = \"x\"\n[[variants]]\nname = \"b\"\ntest = \"x\"\n",
                   {"variants[2].name", "same spine model (bushing)"});
    expect_refused(two + "[[variants]]\nname = \"a\"\ntest = \"x\"\n", {"tests[2].name", "no variant runs test 'y'"});
    expect_refused(two, {"tests[1].name", "[[variants]]"});
    expect_refused(far19 + "[[variants]]\nname = \"a\"\ntest = \"x\"\n", {"variants[1].test", "no [[tests]]"});
    expect_refused(far19 + "[report]\ngrowth = [\"x\", \"q\"]\n[[tests]]\nname = \"x\"\n[[variants]]\nname = \"a\"\n",
                   {"report.growth", "no test named 'q'"});
    expect_refused(two + "[report]\ngrowth = [\"x\", \"x\"]\n[[variants]]\nname = \"a\"\ntest = \"x\"\n"
                         "[[variants]]\nname = \"b\"\ntest = \"y\"\n",
                   {"report.growth", "two different tests"});
    expect_refused(far19 + "[[tests]]\nname = \"x\"\n[[tests.codes]]\ncode = \"c\"\nsource = \"s\"\nhic = -1\n"
                           "[[variants]]\nname = \"a\"\n",
                   {"tests[1].codes[1].hic"});
}

// Two tests, each with both spine models: the report and summary set each spine model beside the
// test and the codes, give the growth from one test to the other for every model named in both,
// and the per-test charts are written.
TEST(SledKind, SpineModelsBesideTheTestAndTheCodesWithTheirGrowth) {
    const StudyFile study = load_study_text(
        header +
            "[simulation]\nduration = \"120 ms\"\nsettle_time = \"0.1 s\"\n"
            "[report]\ngrowth = [\"lo\", \"hi\"]\n"
            "[[tests]]\nname = \"lo\"\npulse.far = \"part23_b1_first_row\"\nreference.source = \"T1.1\"\n"
            "reference.hic = 97.7\nreference.lumbar_load = \"1500 lbf\"\n"
            "[[tests.codes]]\ncode = \"TA\"\nsource = \"T1.1\"\nhic = 157.7\nlumbar_load = \"2356 lbf\"\n"
            "[[tests.codes]]\ncode = \"FEA\"\nsource = \"2.2\"\nhic = 101.1\nlumbar_shear = \"1500 lbf\"\n"
            "[[tests]]\nname = \"hi\"\npulse.peak = \"26 g\"\npulse.time_to_peak = \"0.05 s\"\npulse.delta_v = \"42 ft/s\"\n"
            "pulse.pitch = \"60 deg\"\nreference.hic = 252\nreference.lumbar_load = \"3327 lbf\"\n"
            "[[tests.codes]]\ncode = \"TA\"\nsource = \"T1.2\"\nhic = 381\nlumbar_load = \"2755 lbf\"\n"
            "[[variants]]\nname = \"lo_b\"\ntest = \"lo\"\n"
            "[[variants]]\nname = \"lo_f\"\ntest = \"lo\"\nlumbar.model = \"flexible\"\n"
            "[[variants]]\nname = \"hi_b\"\ntest = \"hi\"\n"
            "[[variants]]\nname = \"hi_f\"\ntest = \"hi\"\nlumbar.model = \"flexible\"\n",
        "growth.toml");
    const testing::TempDir dir;
    const auto out = dir.path() / "out";
    const StudyOutcome outcome = run_into(study, out);
    for (const std::string t : {"lo", "hi"})
        for (const std::string c : {"lumbar_axial_", "lumbar_shear_", "accelerations_"})
            for (const std::string ext : {".png", ".svg"})
                EXPECT_TRUE(std::filesystem::exists(out / (c + t + ext))) << c << t << ext;
    const nlohmann::json summary = nlohmann::json::parse(testing::read_text(out / "summary.json"));
    std::map<std::string, nlohmann::json> outputs;
    for (const nlohmann::json& v : summary["variants"]) outputs[v["name"]] = v["outputs"];

    const nlohmann::json& lo = summary["comparison"]["tests"][0];
    ASSERT_EQ(lo["name"], "lo");
    ASSERT_EQ(lo["rows"].size(), 5u);  // two spine models, the test, two codes
    EXPECT_EQ(lo["rows"][0]["model"], "crushpad, bushing spine");
    EXPECT_EQ(lo["rows"][1]["model"], "crushpad, flexible spine");
    EXPECT_EQ(lo["rows"][1]["hic"].get<double>(), outputs["lo_f"]["hic"].get<double>());
    EXPECT_EQ(lo["rows"][1]["lumbar_lb"].get<double>(), outputs["lo_f"]["lumbar_lb"].get<double>());
    EXPECT_EQ(lo["rows"][1]["lumbar_shear_lb"].get<double>(), outputs["lo_f"]["lumbar_shear_lb"].get<double>());
    EXPECT_EQ(lo["rows"][2]["model"], "test");
    EXPECT_NEAR(lo["rows"][2]["lumbar_lb"].get<double>(), 1500.0, 1e-9);
    EXPECT_EQ(lo["rows"][4]["model"], "FEA");
    EXPECT_TRUE(lo["rows"][4]["lumbar_lb"].is_null());
    EXPECT_NEAR(lo["rows"][4]["lumbar_shear_lb"].get<double>(), 1500.0, 1e-9);

    const nlohmann::json& growth = summary["comparison"]["growth"];
    EXPECT_EQ(growth["from"], "lo");
    std::map<std::string, nlohmann::json> rows;
    for (const nlohmann::json& r : growth["rows"]) rows[r["model"]] = r;
    ASSERT_EQ(rows.size(), 5u);  // bushing, flexible, test, TA, FEA
    EXPECT_DOUBLE_EQ(rows["crushpad, flexible spine"]["lumbar_growth"].get<double>(),
                     outputs["hi_f"]["lumbar_lb"].get<double>() / outputs["lo_f"]["lumbar_lb"].get<double>());
    EXPECT_DOUBLE_EQ(rows["crushpad, bushing spine"]["hic_growth"].get<double>(),
                     outputs["hi_b"]["hic"].get<double>() / outputs["lo_b"]["hic"].get<double>());
    EXPECT_NEAR(rows["test"]["lumbar_growth"].get<double>(), 3327.0 / 1500.0, 1e-12);
    EXPECT_NEAR(rows["TA"]["hic_growth"].get<double>(), 381.0 / 157.7, 1e-12);
    EXPECT_TRUE(rows["FEA"]["hic_growth"].is_null());  // given for one test only

    const std::string report = testing::read_text(out / "report.md");
    EXPECT_NE(report.find("## Test lo: spine models beside the test and other codes"), std::string::npos);
    EXPECT_NE(report.find("## Growth from test lo to test hi"), std::string::npos);
    EXPECT_NE(report.find("| test | 97.7 | 1.00 | 1500 | 1.00 | - | T1.1 |"), std::string::npos);
    EXPECT_NE(report.find("| TA | 157.7 | 1.61 | 2356 | 1.57 | - | T1.1 |"), std::string::npos);
    EXPECT_NE(report.find("| test | 97.7 | 252.0 | 2.58 | 1500 | 3327 | 2.22 |"), std::string::npos);
    bool console = false;
    for (const std::string& line : outcome.lines)
        console = console || line.rfind("growth lo to hi, crushpad, flexible spine: HIC x", 0) == 0;
    EXPECT_TRUE(console);
}

}  // namespace
}  // namespace crushpad::studies
