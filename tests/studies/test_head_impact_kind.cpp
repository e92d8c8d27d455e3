// The head_impact study kind: every field's bad value is refused before a run with a message that
// names the file, line and key; the solver's own checks are pointed at the study file's line; a
// small run writes its results.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "studies/runner/kinds/kind_head_impact.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/results/results.hpp"
#include "studies/runner/schema/study_file.hpp"
#include "test_support.hpp"

namespace crushpad::studies {
namespace {

const std::string header = "[study]\nname = \"t\"\nkind = \"head_impact\"\n";

// Expects `body` to be refused with a message holding every one of `parts`.
void expect_refused(const std::string& body, const std::vector<std::string>& parts) {
    testing::expect_study_refused(header + body, parts);
}

// A value below a key's lower bound, as TOML text (with the SI unit for quantities).
std::string below_bound(const KeySpec& key) {
    const double v = key.lower->inclusive ? key.lower->value - 1.0 : key.lower->value - 0.5;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    if (key.type == ValueType::Quantity) {
        std::string text = "\"";
        text.append(buf).append(" ").append(core::si_unit(key.dimension)).append("\"");
        return text;
    }
    if (key.type == ValueType::Integer) return std::to_string(static_cast<long>(std::floor(v)));
    return buf;
}

// "[a]\nb = value" for the dotted path a.b.
std::string assignment(const std::string& path, const std::string& value) {
    // Built by append: GCC 12 warns falsely (-Wrestrict) on "[" + std::string at -O2.
    const auto dot = path.rfind('.');
    std::string text(1, '[');
    text.append(path, 0, dot).append("]\n").append(path, dot + 1).append(" = ").append(value).append("\n");
    return text;
}

TEST(HeadImpactKind, EveryBoundedFieldIsRefusedBelowItsRangeWithFileLineAndKey) {
    const Schema schema = head_impact_schema();
    int checked = 0;
    for (const KeySpec& key : schema.keys()) {
        if (!key.lower || key.path.find('.') == std::string::npos) continue;
        if (key.type != ValueType::Number && key.type != ValueType::Quantity && key.type != ValueType::Integer) continue;
        SCOPED_TRACE(key.path);
        expect_refused(assignment(key.path, below_bound(key)), {"bad.toml:5:", "key '" + key.path + "'"});
        ++checked;
    }
    EXPECT_GE(checked, 20);
}

// Layers are numbered from 1 in messages, as a user counts the [[padding.layers]] sections.
TEST(HeadImpactKind, EveryBoundedLayerFieldIsRefusedWithItsLayerIndex) {
    const Schema schema = head_impact_schema();
    const KeySpec* layers = schema.find("padding.layers");
    ASSERT_NE(layers, nullptr);
    int checked = 0;
    for (const KeySpec& key : layers->item_schema->keys()) {
        if (!key.lower || key.path == "thickness" || (key.type != ValueType::Number && key.type != ValueType::Quantity))
            continue;
        SCOPED_TRACE(key.path);
        expect_refused("[[padding.layers]]\nthickness = \"0.1 m\"\n[[padding.layers]]\nthickness = \"0.1 m\"\n" + key.path +
                           " = " + below_bound(key) + "\n",
                       {"bad.toml:8:", "key 'padding.layers[2]." + key.path + "'"});
        ++checked;
    }
    EXPECT_GE(checked, 9);
}

TEST(HeadImpactKind, NonPhysicalMaterialsAreRefused) {
    const std::string layer = "[[padding.layers]]\nthickness = \"0.1 m\"\n";
    expect_refused(layer + "nu = 0.5\n", {"bad.toml:6:", "padding.layers[1].nu", "< 0.5"});
    expect_refused(layer + "E = \"0 Pa\"\n", {"bad.toml:6:", "padding.layers[1].E", "> 0"});
    expect_refused(layer + "rho = \"-30 kg/m^3\"\n", {"padding.layers[1].rho"});
    expect_refused("[[padding.layers]]\nthickness = \"-2 in\"\n", {"bad.toml:5:", "padding.layers[1].thickness"});
    // The solver's check, pointed at the line: the tangent modulus must stay below E.
    expect_refused(layer + "tangent_modulus = \"1 MPa\"\n", {"bad.toml:6:", "padding.layers[1].tangent_modulus", "[0, E)"});
    // A crushable foam's Poisson's ratio near zero, and its table in order.
    expect_refused(layer + "model = \"crushable_foam\"\nnu = 0.4\nfoam_strain = [0.0, 0.5]\nfoam_stress = [\"10 kPa\", \"20 kPa\"]\n",
                   {"padding.layers[1].nu", "[0, 0.3]"});
    expect_refused(layer + "model = \"crushable_foam\"\nnu = 0.0\nfoam_strain = [0.0, 0.5]\nfoam_stress = [\"20 kPa\", \"10 kPa\"]\n",
                   {"bad.toml:9:", "padding.layers[1].foam_stress", "must not decrease"});
    expect_refused(layer + "material = \"unobtanium\"\n", {"bad.toml:6:", "unobtanium", "seed_rigid_foam"});
    expect_refused(layer + "material = \"custom\"\n", {"bad.toml:6:", "model"});
    expect_refused(layer + "model = \"rubber\"\n", {"bad.toml:6:", "padding.layers[1].model", "crushable_foam"});
    expect_refused(layer + "Young = \"1 MPa\"\n", {"bad.toml:6:", "Young"});
}

TEST(HeadImpactKind, BadUnitsTypesAndChoicesAreRefused) {
    expect_refused("[headform]\nvelocity = \"36 furlongs\"\n", {"bad.toml:5:", "headform.velocity", "ft/s"});
    expect_refused("[headform]\nmass = \"10 lb\"\n", {"bad.toml:5:", "headform.mass", "lbm"});
    expect_refused("[headform]\nmass = 4.54\n", {"bad.toml:5:", "headform.mass"});
    expect_refused("[headform]\nkind = \"bowling_ball\"\n", {"bad.toml:5:", "headform.kind", "rigid_sphere"});
    expect_refused("[headform]\nvelocty = \"36 ft/s\"\n", {"bad.toml:5:", "velocity"});
    expect_refused("[solver]\nhourglass_form = \"none\"\n", {"bad.toml:5:", "solver.hourglass_form", "stiffness"});
    expect_refused("[solver]\nelement = \"two_point\"\n", {"bad.toml:5:", "solver.element", "selective_reduced"});
    expect_refused("[padding]\nedges = \"clamped\"\n", {"bad.toml:5:", "padding.edges", "fixed"});
}

TEST(HeadImpactKind, UnstableOrUnsafeSolverSettingsAreRefused) {
    expect_refused("[solver]\ntime_step_safety = 1.5\n", {"bad.toml:5:", "solver.time_step_safety", "<= 1"});
    expect_refused("[solver]\ntime_step_safety = 0\n", {"bad.toml:5:", "solver.time_step_safety", "> 0"});
    expect_refused("[solver]\nhourglass_coefficient = 0.8\n", {"solver.hourglass_coefficient", "<= 0.5"});
    expect_refused("[output]\nrate = \"2 kHz\"\ncfc = 1000\n", {"bad.toml:5:", "output.rate", "3.3"});
}

TEST(HeadImpactKind, GeometryChecksOfTheSolverPointAtTheStudyLine) {
    expect_refused("[headform]\nimpact_point = [\"0.2 m\", \"0 m\"]\n", {"bad.toml:5:", "headform.impact_point", "inside the face"});
    expect_refused("[headform]\nimpact_point = [\"0.05 m\", \"0 m\"]\n[padding]\nquarter_symmetry = true\n",
                   {"bad.toml:7:", "padding.quarter_symmetry", "central impact"});
    expect_refused("[headform]\ntangential_velocity = \"1 m/s\"\n[padding]\nquarter_symmetry = true\n",
                   {"padding.quarter_symmetry", "along -z"});
    expect_refused("[padding]\nelement_size = \"0.5 mm\"\n", {"bad.toml:5:", "padding.element_size", "at most"});
    expect_refused("[compare]\nstudies = \"other.toml\"\n", {"bad.toml:5:", "compare.studies"});
}

TEST(HeadImpactKind, DeformableHeadFieldsAreCheckedAndPointAtTheStudyLine) {
    const std::string head = "[headform]\nkind = \"deformable_sphere\"\n";
    expect_refused(head + "elements_radius = 1\n", {"bad.toml:6:", "headform.elements_radius", ">= 2"});
    expect_refused(head + "elements_radius = 41\n", {"bad.toml:6:", "headform.elements_radius", "<= 40"});
    expect_refused(head + "elements_radius = 2.5\n", {"bad.toml:6:", "headform.elements_radius"});
    expect_refused(head + "material = \"unobtanium\"\n", {"bad.toml:6:", "headform.material", "seed_head"});
    expect_refused(head + "E = \"0 Pa\"\n", {"bad.toml:6:", "headform.E", "> 0"});
    expect_refused(head + "E = \"6.5 furlongs\"\n", {"bad.toml:6:", "headform.E"});
    expect_refused(head + "nu = 0.5\n", {"bad.toml:6:", "headform.nu", "< 0.5"});
    expect_refused(head + "nu = -0.1\n", {"bad.toml:6:", "headform.nu", ">= 0"});
    expect_refused(head + "radius = \"0 m\"\n", {"bad.toml:6:", "headform.radius", "> 0"});
    // The solver's check of the element count of padding and head together, at the head's line.
    expect_refused(head + "elements_radius = 40\n[padding]\nelement_size = \"1.9 mm\"\n",
                   {"bad.toml:6:", "headform.elements_radius", "together"});
}

TEST(HeadImpactKind, DeformableHeadInputsAreConverted) {
    const StudyFile study = load_study_text(header +
                                                "[headform]\nkind = \"deformable_sphere\"\nelements_radius = 4\n"
                                                "material = \"seed_head\"\nE = \"1 GPa\"\nradius = \"90 mm\"\n",
                                            "ok.toml");
    const HeadImpactInputs in = head_impact_inputs(study.values);
    EXPECT_EQ(in.spec.headform.kind, fe::HeadformKind::DeformableSphere);
    EXPECT_EQ(in.spec.headform.elements_radius, 4);
    EXPECT_DOUBLE_EQ(in.spec.headform.material.youngs_modulus, 1e9);
    EXPECT_DOUBLE_EQ(in.spec.headform.material.poissons_ratio, 0.22);  // from the preset
    EXPECT_EQ(in.spec.headform.material.name, "seed_head (modified)");
    EXPECT_DOUBLE_EQ(in.spec.headform.radius, 0.09);
    // Without the keys: the defaults (6 elements, the seed's head).
    const StudyFile plain = load_study_text(header + "[headform]\nkind = \"deformable_sphere\"\n", "ok.toml");
    const HeadImpactInputs d = head_impact_inputs(plain.values);
    EXPECT_EQ(d.spec.headform.elements_radius, 6);
    EXPECT_DOUBLE_EQ(d.spec.headform.material.youngs_modulus, 6.5e9);
    EXPECT_EQ(d.spec.headform.material.name, "seed_head");
}

TEST(HeadImpactKind, ASmallDeformableHeadRunReportsItsHead) {
    const StudyFile study = load_study_text(header +
                                                "[headform]\nkind = \"deformable_sphere\"\nelements_radius = 2\n"
                                                "velocity = \"3 m/s\"\nradius = \"50 mm\"\nmass = \"1 kg\"\nE = \"50 MPa\"\n"
                                                "[padding]\nlength = \"0.1 m\"\nwidth = \"0.1 m\"\nelements_length = 4\n"
                                                "elements_width = 4\nquarter_symmetry = true\n"
                                                "[[padding.layers]]\nthickness = \"0.05 m\"\nelements = 3\nmaterial = \"seed_ideal_padding\"\n"
                                                "[solver]\nend_time = \"10 ms\"\n",
                                            "small.toml");
    const auto dir = std::filesystem::temp_directory_path() / ("crushpad_deformable_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    ResultDir results(dir);
    study.kind->run(study, results, [](double, std::string_view) {});
    const nlohmann::json summary = nlohmann::json::parse(testing::read_text((dir / "summary.json").string()));
    const double rho = summary["outputs"]["head_density_kg_m3"].get<double>();
    // 1 kg in the meshed ball of radius 0.05 m, whose 32 elements hold 74% of the sphere's volume.
    EXPECT_GT(rho, 1.0 / (4.0 / 3.0 * 3.14159 * 0.05 * 0.05 * 0.05));
    EXPECT_LT(rho, 1.5 / (4.0 / 3.0 * 3.14159 * 0.05 * 0.05 * 0.05));
    EXPECT_GT(summary["outputs"]["max_crush_m"].get<double>(), 0.0);
    const std::string report = testing::read_text((dir / "report.md").string());
    EXPECT_NE(report.find("deformable hex sphere"), std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST(HeadImpactKind, InputsAreConvertedToTheSolverSpecInSI) {
    const StudyFile study = load_study_text(header +
                                                "[headform]\nmass = \"10 lbm\"\nvelocity = \"36 ft/s\"\nradius = \"3 in\"\n"
                                                "[[padding.layers]]\nthickness = \"2 in\"\nmaterial = \"seed_rigid_foam\"\n"
                                                "yield_stress = \"15 kPa\"\n",
                                            "ok.toml");
    const HeadImpactInputs in = head_impact_inputs(study.values);
    EXPECT_DOUBLE_EQ(in.spec.headform.mass, 10 * 0.45359237);
    EXPECT_DOUBLE_EQ(in.spec.headform.velocity[2], -36 * 0.3048);
    EXPECT_DOUBLE_EQ(in.spec.headform.radius, 3 * 0.0254);
    ASSERT_EQ(in.spec.padding.layers.size(), 1u);
    EXPECT_DOUBLE_EQ(in.spec.padding.layers[0].thickness, 2 * 0.0254);
    EXPECT_DOUBLE_EQ(in.spec.padding.layers[0].material.yield_stress, 15e3);
    EXPECT_DOUBLE_EQ(in.spec.padding.layers[0].material.youngs_modulus, 0.5e6);  // from the preset
    EXPECT_EQ(in.occupant, core::Occupant::Adult50th);
    EXPECT_EQ(in.spec.solver.element, fe::ElementFormulation::OnePoint);  // the default
    const StudyFile sr = load_study_text(header + "[solver]\nelement = \"selective_reduced\"\n", "sr.toml");
    EXPECT_EQ(head_impact_inputs(sr.values).spec.solver.element, fe::ElementFormulation::SelectiveReduced);
}

TEST(HeadImpactKind, ASmallRunWritesItsResults) {
    // A flat plate onto a coarse ideal padding: quick, and its HIC is the rectangular pulse's.
    const StudyFile study = load_study_text(header +
                                                "[headform]\nkind = \"flat_plate\"\nvelocity = \"5 m/s\"\nmass = \"4.54 kg\"\n"
                                                "[padding]\nlength = \"0.1 m\"\nwidth = \"0.1 m\"\nelements_length = 2\n"
                                                "elements_width = 2\nquarter_symmetry = true\n"
                                                "[[padding.layers]]\nthickness = \"0.1 m\"\nelements = 10\nmaterial = \"seed_ideal_padding\"\n"
                                                "[solver]\nend_time = \"40 ms\"\n",
                                            "small.toml");
    const auto dir = std::filesystem::temp_directory_path() / ("crushpad_head_impact_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    ResultDir results(dir);
    const StudyOutcome outcome = study.kind->run(study, results, [](double, std::string_view) {});
    for (const char* f : {"summary.json", "report.md", "histories.csv", "force_indentation.csv", "acceleration.png",
                          "acceleration.svg", "velocity.png", "indentation.png", "force_indentation.png", "energy.png"})
        EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
    const nlohmann::json summary = nlohmann::json::parse(testing::read_text((dir / "summary.json").string()));
    const double hic = summary["outputs"]["hic"]["value"].get<double>();
    const double crush = summary["outputs"]["max_crush_m"].get<double>();
    // Rectangular pulse: F = sigma_c A, A = 0.01 m^2 (the full block); crush = m v^2 / (2 F).
    const double force = 0.2e6 * 0.01, expected_crush = 4.54 * 25.0 / (2.0 * force);
    EXPECT_NEAR(crush, expected_crush, 0.05 * expected_crush);
    const double a_g = force / 4.54 / 9.80665, duration = 5.0 / (a_g * 9.80665);
    EXPECT_NEAR(hic, duration * std::pow(a_g, 2.5), 0.1 * duration * std::pow(a_g, 2.5));
    EXPECT_TRUE(summary["pass"].get<bool>());
    EXPECT_EQ(summary["verdict"], "PASS") << summary["quality"].dump();
    // Which binary made it: git describe at build time and the build type.
    EXPECT_FALSE(summary["crushpad"]["version"].get<std::string>().empty());
    EXPECT_FALSE(summary["crushpad"]["build_type"].get<std::string>().empty());
    ASSERT_TRUE(outcome.verdict.has_value());
    EXPECT_EQ(*outcome.verdict, core::Verdict::Pass);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace crushpad::studies
