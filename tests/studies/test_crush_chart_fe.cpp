// FE minimum-crush curves (crush_chart's [fe] part): the root search over thickness finds a
// padding whose FE HIC sits at the limit, more than the ideal crush and growing with velocity; a
// rerun repeats no FE run; a material that cannot meet the limit says so; bad [fe] input is
// refused naming its key.
#include <gtest/gtest.h>

#include <cmath>

#include "core/crush.hpp"
#include "fe_head/head_impact.hpp"
#include "studies/runner/kinds/fe_crush_curves.hpp"
#include "studies/runner/kinds/kind_head_impact.hpp"
#include "studies/runner/kinds/model_study.hpp"
#include "studies/runner/schema/study_file.hpp"
#include "test_support.hpp"

namespace crushpad::studies {
namespace {

using testing::TempDir;
using testing::write_text;

// A flat plate onto a densifying crushable foam: the thinner the pad, the more it densifies and
// the higher the HIC. Tens of elements: each run takes a few milliseconds.
std::string foam_model(const std::string& plateau) {
    return R"([study]
name = "foam_model"
kind = "head_impact"

[headform]
kind = "flat_plate"
mass = "5 kg"
velocity = "5 m/s"

[padding]
length = "0.1 m"
width = "0.1 m"
element_size = "25 mm"
quarter_symmetry = true

[[padding.layers]]
thickness = "0.05 m"
elements = 4
material = "custom"
model = "crushable_foam"
rho = "30 kg/m^3"
E = "20 MPa"
nu = 0.0
foam_strain = [0.0, 0.5, 0.7, 0.9]
foam_stress = [")" + plateau + R"(", ")" + plateau + R"(", "4 MPa", "40 MPa"]
tension_cutoff = "0.1 MPa"

[solver]
end_time = "60 ms"
)";
}

FeCrushSpec spec_for(const TempDir& dir, const std::string& plateau) {
    write_text(dir / "foam.toml", foam_model(plateau));
    FeCrushSpec spec;
    spec.materials = {{"foam", dir.path() / "foam.toml"}};
    spec.limits = {{"adult", 1000.0}};
    spec.velocities = {6.0, 9.0};
    spec.thickness_min = 0.005;
    spec.thickness_max = 0.5;
    spec.cache = dir.path() / "fe_runs.csv";
    return spec;
}

double hic_at(const FeCrushSpec& spec, double thickness, double velocity) {
    const ModelStudy model = load_model_study(spec.materials[0].model);
    core::ParameterPoint point;
    point.numbers = {{spec.thickness_key, thickness}, {spec.velocity_key, velocity}};
    return model.model->evaluate(point).scalars.at("hic");
}

TEST(FeCrushCurves, TheThicknessFoundHoldsHicAtTheLimitAndARerunReusesEveryRun) {
    TempDir dir;
    const FeCrushSpec spec = spec_for(dir, "0.2 MPa");
    const FeCrushResult r = compute_fe_crush_curves(spec);
    ASSERT_EQ(r.curves.size(), 1u);
    const FeCrushCurve& c = r.curves[0];
    ASSERT_EQ(c.points.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const doe::RootResult& p = c.points[i];
        ASSERT_TRUE(p.converged) << p.message;
        std::printf("foam at %.1f m/s: thickness %.4f m (ideal crush %.4f m), HIC %.1f, %d FE runs\n", c.velocity[i],
                    p.x, c.ideal_crush[i], p.value, p.evaluations);
        // An independent run at the thickness found gives the HIC the search reported, at the limit.
        const double hic = hic_at(spec, p.x, c.velocity[i]);
        EXPECT_DOUBLE_EQ(hic, p.value);
        // This smooth material has a thickness with HIC within the tolerance of the limit.
        EXPECT_NEAR(hic / 1000.0, 1.0, spec.hic_tolerance) << p.message;
        EXPECT_GT(p.x, c.ideal_crush[i]);
        EXPECT_DOUBLE_EQ(c.ideal_crush[i], core::min_crush_ideal(c.velocity[i], 1000.0, spec.gravity));
    }
    EXPECT_GT(c.points[1].x, c.points[0].x);
    EXPECT_GT(r.runs, 0);
    EXPECT_EQ(r.reused, 0);

    const FeCrushResult again = compute_fe_crush_curves(spec);
    EXPECT_EQ(again.runs, 0);
    EXPECT_EQ(again.reused, r.runs);
    EXPECT_EQ(again.curves[0].points[0].x, c.points[0].x);
    EXPECT_EQ(again.curves[0].points[1].x, c.points[1].x);

    // A change of text alone (a blank line) reuses the runs; runs of another version of a
    // material's model (another value) are never reused.
    write_text(dir / "foam.toml", foam_model("0.2 MPa") + "\n");
    EXPECT_EQ(compute_fe_crush_curves(spec).runs, 0);
    write_text(dir / "foam.toml", foam_model("0.25 MPa"));
    EXPECT_THROW(compute_fe_crush_curves(spec), Error);
}

TEST(FeCrushCurves, AMaterialThatCannotMeetTheLimitSaysSo) {
    TempDir dir;
    // A plateau of 2 MPa on the plate's 0.01 m^2 is 20 kN, 400 g for 5 kg: no thickness helps.
    FeCrushSpec spec = spec_for(dir, "2 MPa");
    spec.velocities = {9.0};
    const FeCrushResult r = compute_fe_crush_curves(spec);
    const doe::RootResult& p = r.curves[0].points[0];
    EXPECT_FALSE(p.converged);
    EXPECT_FALSE(p.message.empty());
    EXPECT_GT(p.value, 1000.0);
}

// A verdict is only as good as its run: with an energy-balance limit no run can meet, every run is
// INVALID and no thickness is reported as a result; the point says why.
TEST(FeCrushCurves, APointWhoseRunIsInvalidIsNotAResult) {
    TempDir dir;
    FeCrushSpec spec = spec_for(dir, "0.2 MPa");
    write_text(dir / "foam.toml", foam_model("0.2 MPa") + "\n[quality]\nmax_energy_error = 0.0\n");
    spec.velocities = {6.0};
    const FeCrushResult r = compute_fe_crush_curves(spec);
    const doe::RootResult& p = r.curves[0].points[0];
    EXPECT_FALSE(p.converged);
    EXPECT_NE(p.message.find("INVALID, not a result"), std::string::npos) << p.message;
    EXPECT_NE(p.message.find("energy"), std::string::npos) << p.message;
    EXPECT_EQ(r.invalid, 1);
    // The same search with the default limits converges (the runs are valid).
    write_text(dir / "foam.toml", foam_model("0.2 MPa"));
    std::filesystem::remove_all(dir.path() / "fe_runs.csv");
    std::filesystem::remove_all(dir.path() / "fe_models.fingerprint");
    const FeCrushResult ok = compute_fe_crush_curves(spec);
    EXPECT_TRUE(ok.curves[0].points[0].converged) << ok.curves[0].points[0].message;
    EXPECT_EQ(ok.invalid, 0);
}

TEST(FeCrushCurves, BadFeInputIsRefusedNamingTheKey) {
    TempDir dir;
    write_text(dir / "foam.toml", foam_model("0.2 MPa"));
    const std::string head = "[study]\nname = \"c\"\nkind = \"crush_chart\"\n";
    auto refused = [&](const std::string& body, const std::vector<std::string>& parts) {
        write_text(dir / "chart.toml", head + body);
        try {
            load_study(dir / "chart.toml");
            ADD_FAILURE() << "accepted:\n" << body;
        } catch (const Error& e) {
            for (const auto& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    refused("[[fe.materials]]\nname = \"foam\"\nmodel = \"missing.toml\"\n", {"chart.toml:", "fe.materials[1]", "model", "missing.toml"});
    refused("[fe]\nthickness_key = \"padding.layers[1].thicknes\"\n[[fe.materials]]\nname = \"foam\"\nmodel = \"foam.toml\"\n",
            {"fe.materials[1]", "did you mean 'padding.layers[1].thickness'"});
    refused("[fe]\nthickness_min = \"0.5 m\"\nthickness_max = \"0.1 m\"\n", {"fe.thickness_max", "above fe.thickness_min"});
    refused("[fe]\nlimits = [\"adults\"]\n", {"fe.limits", "adults"});
    refused("[fe]\nresponse = \"hic30\"\n", {"fe.response", "hic15"});
    refused("[[fe.materials]]\nname = \"foam\"\nmodel = \"foam.toml\"\n[[fe.materials]]\nname = \"foam\"\nmodel = \"foam.toml\"\n",
            {"fe.materials[2]", "names two materials"});
}

}  // namespace
}  // namespace crushpad::studies
