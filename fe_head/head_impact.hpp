#pragma once
// The head-impact model a study runs: a headform striking a padding block on a rigid backing
// (seed section 3). Build a HeadImpactSpec (every field has a default; units SI), validate() it,
// run_head_impact() it.
//
// Geometry: the block spans x in [-length/2, length/2], y in [-width/2, width/2], z in
// [0, thickness], backing at z = 0, impact face at z = thickness. The headform starts touching the
// impact face at impact_point and moves with its initial velocity (normally -z).
#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/hic.hpp"
#include "core/model.hpp"
#include "core/time_series.hpp"
#include "fe_head/material.hpp"
#include "fe_head/model.hpp"
#include "fe_head/quality_limits.hpp"

namespace crushpad::fe {

struct PaddingLayer {
    double thickness = 0.05;  ///< m, > 0 [thickness]
    int elements = 0;         ///< through the thickness, >= 0; 0 = from element_size [elements]
    Material material = material_preset("seed_rigid_foam");  ///< [material] (a preset name or a table)
};

enum class EdgeCondition { Free, Fixed };

struct PaddingSpec {
    double length = 0.3;              ///< along x, m, > 0 [length]
    double width = 0.3;               ///< along y, m, > 0 [width]
    /// backing (first) to impact face (last) [layers]; default: one 0.15 m layer of the seed's rigid foam
    std::vector<PaddingLayer> layers{PaddingLayer{0.15, 0, material_preset("seed_rigid_foam")}};
    int elements_length = 0;          ///< over the full length, >= 0; 0 = from element_size [elements_length]
    int elements_width = 0;           ///< over the full width, >= 0 [elements_width]
    double element_size = 0.01;       ///< m, > 0, used where a count is 0 [element_size]
    /// Largest over smallest in-plane element size, the smallest at the impact point, [1, 50]
    /// [grading]
    double grading = 1.0;
    bool rigid_backing = true;        ///< back face fixed [rigid_backing]
    EdgeCondition edges = EdgeCondition::Free;  ///< lateral faces free or fixed ["free"/"fixed"] [edges]
    /// Model a quarter with symmetry planes x = 0 and y = 0 (central impact along -z only) [quarter_symmetry]
    bool quarter_symmetry = false;
};

enum class HeadformKind {
    RigidSphere,     ///< ["rigid_sphere"]
    RigidEllipsoid,  ///< axis-aligned ["rigid_ellipsoid"]
    FlatPlate,       ///< a rigid flat impactor wider than the block ["flat_plate"]
    /// A deformable ball of hexahedra (sphere_mesh.hpp) of `radius`, in node-to-surface contact
    /// with the padding (both ways) and with the backing plane ["deformable_sphere"]
    DeformableSphere,
};

struct HeadformSpec {
    HeadformKind kind = HeadformKind::RigidSphere;  ///< [kind]
    /// kg, > 0 [mass]. Default 4.54 kg (10 lb) [EST]: the seed gives no head mass for its head
    /// strikes. 10 lb is the Hybrid III 50th head (572 subpart E); the occupant's Hybrid II data set
    /// takes 11.2 lb = 5.08 kg [EST] (occupant/data/hybrid2_50th.toml). The shipped head-impact
    /// studies keep 4.54 kg so that their results stay comparable with earlier runs; a study of the
    /// Hybrid II's own head sets headform.mass = "5.08 kg".
    double mass = 4.54;
    /// m, > 0 [radius]. Default 0.0825 m: our estimate of a sphere fitted to the Hybrid II
    /// head's forehead (frontal) curvature - the head is about 0.155 m wide and 0.20 m long, and
    /// the frontal profile is rounder than the half-width; the seed gives no head geometry.
    double radius = 0.0825;
    std::array<double, 3> semi_axes{0.0825, 0.0825, 0.0825};  ///< ellipsoid, m, each > 0 [semi_axes]
    /// m/s, vz < 0; default 36 ft/s down [velocity, tangential_velocity]
    std::array<double, 3> velocity{0.0, 0.0, -36.0 * 0.3048};
    std::array<double, 2> impact_point{0.0, 0.0};  ///< x, y on the impact face, m, inside it [impact_point]
    /// deformable_sphere: elements from the centre to the surface, [2, 40] [elements_radius]
    int elements_radius = 6;
    /// deformable_sphere: the head's material [material]. Its density is replaced by the one that
    /// makes the meshed ball weigh `mass` (reported as HeadImpactResult::head_density): the mass
    /// sets the HIC, and the seed's 4.54 kg at 1150 kg/m^3 would need a 0.098 m radius.
    Material material = material_preset("seed_head");
};

struct OutputSpec {
    double rate = 10000.0;  ///< samples per second, Hz, >= 3.3 cfc (and >= 1 kHz) [rate]
    double cfc = 1000.0;    ///< CFC class of the acceleration channels (0 = unfiltered), >= 0 [cfc]
};

/// Every input of a head-impact run. Its keys (the names a study file and a DOE factor use),
/// defaults, ranges and documentation are declared once, in head_impact_parameters().
struct HeadImpactSpec {
    PaddingSpec padding;
    HeadformSpec headform;
    SolverControls solver;   ///< solver.* (end time, element, hourglass, bulk viscosity, ...)
    ContactControls contact; ///< solver.penalty_scale, solver.friction
    /// Stop this long after the head leaves the padding (0 = run to end_time), s, [0, 1]
    /// [solver.stop_after_separation]
    double stop_after_separation = 0.002;
    OutputSpec output;
    QualityLimits quality;   ///< quality.*: when a run is not a result
};

/// Checks a spec built in code: every value against its declaration in head_impact_parameters()
/// and the checks that involve several fields (a material's kind and what it needs, an impact
/// point inside the face, quarter symmetry with a central impact, the element budget, the output
/// rate against the CFC). Throws core::ParameterError with the study key of the first bad field,
/// items numbered from 1: "padding.layers[1].nu: 0.5 is out of range; valid: >= 0, < 0.5".
void validate(const HeadImpactSpec& spec);

/// Contact force (N) against crush (m), sample by sample: the padding's load law for a headform.
struct ForceCrushCurve {
    std::vector<double> crush;
    std::vector<double> force;
};

struct HeadImpactResult {
    // Time histories, uniform at output.rate, full-model values (symmetry undone).
    core::TimeSeries head_dx, head_dy, head_dz;  ///< head displacement from the start, m
    core::TimeSeries head_vx, head_vy, head_vz, head_v;  ///< velocity components, resultant, m/s
    /// Acceleration (g), each the mean over one sample interval centred on the sample (an
    /// anti-alias box), then CFC filtered (output.cfc) component by component.
    core::TimeSeries head_ax, head_ay, head_az, head_a;
    core::TimeSeries head_a_unfiltered;          ///< resultant before the CFC filter, g
    core::TimeSeries contact_force;              ///< resultant on the head (from the padding and, bottomed out, the backing), N
    /// Depth of the head's lowest point (deformable: its lowest node) below the undeformed face,
    /// m (>= 0)
    core::TimeSeries crush;
    core::TimeSeries energy_kinetic, energy_internal, energy_hourglass, energy_contact,
        energy_plastic;                          ///< J
    core::TimeSeries energy_mass_scaling;        ///< kinetic energy given to added mass, J
    core::TimeSeries energy_head_internal;       ///< deformable head's strain energy (part of internal), J
    core::TimeSeries energy_error;               ///< |E(t) - E(0)| / E(0), fraction
    core::TimeSeries time_step;                  ///< s

    core::HicResult hic, hic36, hic15;  ///< of head_a (unlimited, 36 ms, 15 ms windows)
    double peak_g = 0.0;                ///< max of head_a
    double max_crush = 0.0;             ///< m
    double rebound_velocity = 0.0;      ///< final head velocity against the impact direction, m/s
    double velocity_change = 0.0;       ///< |v_end - v_0|, m/s
    double permanent_set = 0.0;         ///< depth of the face node at the impact point at the end, m
    double max_energy_error = 0.0;      ///< fraction
    double hourglass_share = 0.0;       ///< hourglass / internal energy at the end, fraction
    double added_mass = 0.0;            ///< by mass scaling, full model, kg
    /// The head crushed 90% or more of the padding: it bottoms out on the backing, and its HIC is
    /// set by the contact penalty, not by the padding.
    bool bottomed_out = false;
    std::size_t cycles = 0;
    int threads = 1;                    ///< the full team of the run's loops
    long cycles_one_thread = 0;         ///< cycles the tuner ran on one thread (thread_tuner.hpp)
    double wall_time = 0.0;             ///< s
    double end_time = 0.0;              ///< simulated time reached, s
    std::size_t elements = 0, nodes = 0;  ///< of the modelled part (padding and head)
    double head_density = 0.0;          ///< deformable head: its density from the mass, kg/m^3; else 0
    ForceCrushCurve force_crush;
    std::vector<std::string> warnings;  ///< bottoming out, hourglass > 10%, energy error > 5%, ...
    /// valid, or invalid with the reasons (head_impact_quality against spec.quality): an invalid
    /// run's HIC is not a result.
    core::Quality quality;

    /// Every history above, for writing them out.
    std::vector<const core::TimeSeries*> histories() const;
    /// The named scalar responses (head_impact_responses() declares them: name, unit, doc).
    std::map<std::string, double> responses() const;
};

/// Validates, builds the model, runs it. Throws core::ParameterError on bad input (see validate)
/// and crushpad::Error on a failed run (inverted element, NaN, time-step collapse: the message
/// names the element, the time and a likely fix).
HeadImpactResult run_head_impact(const HeadImpactSpec& spec);
/// The same for a spec that has passed validate() (a study checks it when it loads, a model
/// when its parameters are set): runs without checking it again.
HeadImpactResult run_validated_head_impact(const HeadImpactSpec& spec);

/// The solver model run_head_impact builds (for inspection and benchmarks); spec must be valid.
Model build_head_impact_model(const HeadImpactSpec& spec);

/// The responses HeadImpactResult::responses() gives, with their units and documentation.
const std::vector<core::ResponseInfo>& head_impact_responses();
/// The histories a sweep case keeps (head_a, contact_force, crush).
std::vector<core::TimeSeries> head_impact_case_histories(const HeadImpactResult& result);

/// Names used in study files: "rigid_sphere" ..., "stiffness" ..., "one_point" ..., "free" ...;
/// Error otherwise.
HeadformKind headform_kind_from_string(const std::string& name);
HourglassForm hourglass_form_from_string(const std::string& name);
ElementFormulation element_formulation_from_string(const std::string& name);
EdgeCondition edge_condition_from_string(const std::string& name);
/// The inverses.
std::string to_string(HeadformKind kind);
std::string to_string(HourglassForm form);
std::string to_string(ElementFormulation element);
std::string to_string(EdgeCondition edges);

}  // namespace crushpad::fe
