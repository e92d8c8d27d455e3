#include "fe_head/head_impact_parameters.hpp"

#include <string>

namespace crushpad::fe {
namespace {

using core::Dimension;

// A preset whose field is overridden says so in reports ("seed_rigid_foam (modified)").
void mark_modified(Material& m) {
    static const std::string tag = " (modified)";
    if (m.name != "custom" && (m.name.size() < tag.size() || m.name.compare(m.name.size() - tag.size(), tag.size(), tag) != 0))
        m.name += tag;
}

// The preset a material started from ("seed_rigid_foam (modified)" -> "seed_rigid_foam"); a
// material made in code under another name is a custom one.
std::string preset_of(const Material& m) {
    const std::size_t at = m.name.find(" (modified)");
    const std::string name = at == std::string::npos ? m.name : m.name.substr(0, at);
    for (const std::string& p : material_preset_names())
        if (p == name) return name;
    return "custom";
}

Material preset_or_custom(const std::string& name) {
    if (name != "custom") return material_preset(name);
    Material m;
    m.name = "custom";
    m.kind = MaterialKind::Unset;
    return m;
}

// A material field: optional (the preset gives it), marking the material modified when set.
template <class T>
using Field = T Material::*;

core::ParameterTable<Material> make_material_parameters() {
    core::ParameterTable<Material> t(preset_or_custom("custom"));
    std::vector<std::string> models;
    for (const auto& k : material_kinds()) models.emplace_back(k.name);
    t.choice("model", "material model, overriding the preset's: " + material_kind_list(", "), models,
             [](Material& m, const std::string& v) {
                 m.kind = material_kind_from_string(v);
                 mark_modified(m);
             },
             [](const Material& m) { return std::string(to_string(m.kind)); })
        .make_optional();
    auto number = [&t](const char* key, Dimension d, const char* doc, Field<double> f) -> core::ParameterInfo& {
        return t.quantity(key, d, doc,
                          [f](Material& m, double v) {
                              m.*f = v;
                              mark_modified(m);
                          },
                          [f](const Material& m) { return m.*f; })
            .make_optional();
    };
    number("rho", Dimension::Density, "density", &Material::density).above(0.0).at_most(30000.0);
    number("E", Dimension::Pressure, "Young's modulus (all models but ideal_padding)", &Material::youngs_modulus)
        .above(0.0)
        .log_scaled();
    number("nu", Dimension::Dimensionless, "Poisson's ratio; crushable foams [0, 0.3]", &Material::poissons_ratio)
        .at_least(0.0)
        .below(0.5);
    number("yield_stress", Dimension::Pressure, "j2_plastic: initial yield stress (the seed's Sy)", &Material::yield_stress)
        .above(0.0)
        .log_scaled();
    number("tangent_modulus", Dimension::Pressure, "j2_plastic: slope of the bilinear curve after yield, [0, E)",
           &Material::tangent_modulus)
        .at_least(0.0);
    auto table = [&t](const char* key, Dimension d, const char* doc, Field<std::vector<double>> f) -> core::ParameterInfo& {
        return t.quantities(key, d, doc,
                            [f](Material& m, const std::vector<double>& v) {
                                m.*f = v;
                                mark_modified(m);
                            },
                            [f](const Material& m) { return m.*f; })
            .make_optional()
            .items(2, 32);
    };
    table("foam_strain", Dimension::Dimensionless,
          "crushable_foam: volumetric strains 1 - V/V0 of the yield table, increasing from 0",
          &Material::foam_volumetric_strain)
        .at_least(0.0)
        .below(1.0);
    table("foam_stress", Dimension::Pressure, "crushable_foam: yield stresses at foam_strain, non-decreasing",
          &Material::foam_yield_stress)
        .above(0.0);
    number("tension_cutoff", Dimension::Pressure, "crushable_foam: largest principal tension", &Material::tension_cutoff)
        .at_least(0.0);
    number("crush_stress", Dimension::Pressure, "ideal_padding: constant crush stress sigma_c", &Material::crush_stress)
        .above(0.0)
        .log_scaled();
    number("elastic_strain", Dimension::Dimensionless,
           "ideal_padding: strain at which crushing starts (E = sigma_c / it), (0, 0.1]", &Material::elastic_strain)
        .above(0.0)
        .at_most(0.1);
    number("lockup_strain", Dimension::Dimensionless, "ideal_padding: volumetric strain at which it locks up, [0.3, 0.95]",
           &Material::lockup_strain)
        .at_least(0.3)
        .at_most(0.95);
    return t;
}

core::ParameterTable<SolverControls> make_solver_parameters() {
    core::ParameterTable<SolverControls> t;
    using S = SolverControls;
    t.quantity("end_time", Dimension::Time, "simulated time at most", [](S& s, double v) { s.end_time = v; },
               [](const S& s) { return s.end_time; })
        .above(0.0)
        .at_most(1.0)
        .shown_in("ms");
    t.number("time_step_safety", "fraction of the stable time step taken, (0, 1]",
             [](S& s, double v) { s.time_step_safety = v; }, [](const S& s) { return s.time_step_safety; })
        .above(0.0)
        .at_most(1.0);
    t.choice("element",
             "hexahedron: one_point (Flanagan-Belytschko hourglass control), selective_reduced (2 x 2 x 2 points, "
             "mean-dilatation volumetric part: no hourglass modes, the hourglass keys are ignored, about 3 x the cost) "
             "or fully_integrated (2 x 2 x 2 points without mean dilatation, CalculiX's C3D8: locks as nu -> 0.5, "
             "for comparing with other codes)",
             {"one_point", "selective_reduced", "fully_integrated"}, [](S& s, const std::string& v) { s.element = element_formulation_from_string(v); },
             [](const S& s) { return to_string(s.element); });
    t.choice("hourglass_form", "Flanagan-Belytschko hourglass control: stiffness or viscous", {"stiffness", "viscous"},
             [](S& s, const std::string& v) { s.hourglass_form = hourglass_form_from_string(v); },
             [](const S& s) { return to_string(s.hourglass_form); });
    t.number("hourglass_coefficient", "hourglass coefficient, [0, 0.5]", [](S& s, double v) { s.hourglass_coefficient = v; },
             [](const S& s) { return s.hourglass_coefficient; })
        .at_least(0.0)
        .at_most(0.5);
    t.number("bulk_viscosity_linear", "linear bulk viscosity coefficient, [0, 1]",
             [](S& s, double v) { s.bulk_viscosity_linear = v; }, [](const S& s) { return s.bulk_viscosity_linear; })
        .at_least(0.0)
        .at_most(1.0);
    t.number("bulk_viscosity_quadratic", "quadratic bulk viscosity coefficient, [0, 4]",
             [](S& s, double v) { s.bulk_viscosity_quadratic = v; }, [](const S& s) { return s.bulk_viscosity_quadratic; })
        .at_least(0.0)
        .at_most(4.0);
    t.quantity("min_time_step", Dimension::Time, "a time step below this stops the run with an error",
               [](S& s, double v) { s.min_time_step = v; }, [](const S& s) { return s.min_time_step; })
        .above(0.0)
        .at_most(1e-3);
    t.quantity("mass_scaling_time_step", Dimension::Time,
               "selective mass scaling: crushed elements get just enough added mass to keep this step "
               "(reported; a warning above 2% of the head mass); 0 s: off",
               [](S& s, double v) { s.mass_scaling_time_step = v; }, [](const S& s) { return s.mass_scaling_time_step; })
        .at_least(0.0)
        .at_most(1e-3);
    t.integer("threads", "threads of one run's parallel loops; 0: OpenMP's default (OMP_NUM_THREADS, else every core). "
                         "A run inside a doe or mesh_convergence sweep is single-threaded (the sweep runs cases side by side)",
              [](S& s, std::int64_t v) { s.threads = static_cast<int>(v); }, [](const S& s) { return std::int64_t{s.threads}; })
        .at_least(0)
        .at_most(1024);
    t.boolean("adaptive_threads",
              "measure the run's speed with its threads and with one every second or so and use the faster (a busy process "
              "beside the run can make a second thread a penalty); the results are the same bits either way",
              [](S& s, bool v) { s.adaptive_threads = v; }, [](const S& s) { return s.adaptive_threads; });
    return t;
}

core::ParameterTable<ContactControls> make_contact_parameters() {
    core::ParameterTable<ContactControls> t;
    using C = ContactControls;
    t.number("penalty_scale", "contact penalty stiffness over the faces' stiffness, (0, 10]",
             [](C& c, double v) { c.penalty_scale = v; }, [](const C& c) { return c.penalty_scale; })
        .above(0.0)
        .at_most(10.0);
    t.number("friction", "Coulomb friction coefficient head-padding, [0, 1]", [](C& c, double v) { c.friction = v; },
             [](const C& c) { return c.friction; })
        .at_least(0.0)
        .at_most(1.0);
    return t;
}

core::ParameterTable<PaddingLayer> make_layer_parameters() {
    core::ParameterTable<PaddingLayer> t;
    using L = PaddingLayer;
    t.quantity("thickness", Dimension::Length, "layer thickness", [](L& l, double v) { l.thickness = v; },
               [](const L& l) { return l.thickness; })
        .make_required()
        .above(0.0)
        .at_most(2.0);
    t.integer("elements", "elements through the layer (0: from padding.element_size)",
              [](L& l, std::int64_t v) { l.elements = static_cast<int>(v); }, [](const L& l) { return std::int64_t{l.elements}; })
        .at_least(0)
        .at_most(1000);
    // Optional: a layer left without it keeps the default preset, seed_rigid_foam (a material
    // built in code may be none of the presets).
    t.choice("material",
             "material preset the layer starts from: seed_rigid_foam (the default), seed_ideal_padding, seed_head, "
             "steel, or custom (then give model and its parameters)",
             material_choices(), [](L& l, const std::string& v) { l.material = preset_or_custom(v); },
             [](const L& l) { return preset_of(l.material); })
        .make_optional();
    t.include("", material_parameters(), std::function<Material&(L&)>([](L& l) -> Material& { return l.material; }));
    return t;
}

core::ParameterTable<QualityLimits> make_quality_parameters();

core::ParameterTable<HeadImpactSpec> make_head_impact_parameters() {
    core::ParameterTable<HeadImpactSpec> t;
    using S = HeadImpactSpec;
    // Headform.
    t.choice("headform.kind",
             "rigid_sphere, rigid_ellipsoid, flat_plate (a rigid impactor wider than the block) or deformable_sphere "
             "(a ball of hexahedra in node-to-surface contact with the padding, as the seed modelled its head)",
             {"rigid_sphere", "rigid_ellipsoid", "flat_plate", "deformable_sphere"},
             [](S& s, const std::string& v) { s.headform.kind = headform_kind_from_string(v); },
             [](const S& s) { return to_string(s.headform.kind); });
    t.quantity("headform.mass", Dimension::Mass, "head mass (default 4.54 kg = 10 lb [EST]: the seed gives none; 10 lb is the Hybrid III 50th head, the occupant's Hybrid II data set takes 11.2 lb = 5.08 kg [EST])",
               [](S& s, double v) { s.headform.mass = v; }, [](const S& s) { return s.headform.mass; })
        .above(0.0)
        .at_most(1000.0);
    t.quantity("headform.radius", Dimension::Length,
               "rigid_sphere and deformable_sphere radius (default: an estimate of the Hybrid II forehead curvature; the "
               "seed gives none)",
               [](S& s, double v) { s.headform.radius = v; }, [](const S& s) { return s.headform.radius; })
        .above(0.0)
        .at_most(10.0);
    t.quantities("headform.semi_axes", Dimension::Length, "rigid_ellipsoid semi-axes along x, y, z",
                 [](S& s, const std::vector<double>& v) { std::copy(v.begin(), v.end(), s.headform.semi_axes.begin()); },
                 [](const S& s) { return std::vector<double>(s.headform.semi_axes.begin(), s.headform.semi_axes.end()); })
        .above(0.0)
        .items(3, 3);
    t.integer("headform.elements_radius",
              "deformable_sphere: elements from the centre to the surface (an inner cube and mapped shells)",
              [](S& s, std::int64_t v) { s.headform.elements_radius = static_cast<int>(v); },
              [](const S& s) { return std::int64_t{s.headform.elements_radius}; })
        .at_least(2)
        .at_most(40);
    t.choice("headform.material",
             "deformable_sphere: material preset of the head, seed_head (the default: the seed's E 6.5 GPa, nu 0.22), "
             "steel, seed_rigid_foam or seed_ideal_padding; its density is replaced by the one that makes the meshed "
             "ball weigh headform.mass",
             {"seed_head", "steel", "seed_rigid_foam", "seed_ideal_padding"},
             [](S& s, const std::string& v) { s.headform.material = material_preset(v); },
             [](const S& s) { return preset_of(s.headform.material); })
        .make_optional();
    t.quantity("headform.E", Dimension::Pressure, "deformable_sphere: Young's modulus, overriding the preset's",
               [](S& s, double v) {
                   s.headform.material.youngs_modulus = v;
                   mark_modified(s.headform.material);
               },
               [](const S& s) { return s.headform.material.youngs_modulus; })
        .make_optional()
        .above(0.0)
        .log_scaled();
    t.number("headform.nu", "deformable_sphere: Poisson's ratio, overriding the preset's",
             [](S& s, double v) {
                 s.headform.material.poissons_ratio = v;
                 mark_modified(s.headform.material);
             },
             [](const S& s) { return s.headform.material.poissons_ratio; })
        .make_optional()
        .at_least(0.0)
        .below(0.5);
    t.quantity("headform.velocity", Dimension::Velocity, "impact speed normal to the padding face (toward it)",
               [](S& s, double v) { s.headform.velocity[2] = -v; }, [](const S& s) { return -s.headform.velocity[2]; })
        .above(0.0)
        .at_most(100.0)
        .shown_in("ft/s");
    t.quantity("headform.tangential_velocity", Dimension::Velocity, "velocity along the face (x), for oblique impacts",
               [](S& s, double v) { s.headform.velocity[0] = v; }, [](const S& s) { return s.headform.velocity[0]; })
        .at_least(-100.0)
        .at_most(100.0);
    t.quantities("headform.impact_point", Dimension::Length, "x, y of the first contact on the face (0, 0: its centre)",
                 [](S& s, const std::vector<double>& v) { s.headform.impact_point = {v[0], v[1]}; },
                 [](const S& s) { return std::vector<double>{s.headform.impact_point[0], s.headform.impact_point[1]}; })
        .items(2, 2);
    // Padding.
    t.quantity("padding.length", Dimension::Length, "block length (x)", [](S& s, double v) { s.padding.length = v; },
               [](const S& s) { return s.padding.length; })
        .above(0.0)
        .at_most(10.0);
    t.quantity("padding.width", Dimension::Length, "block width (y)", [](S& s, double v) { s.padding.width = v; },
               [](const S& s) { return s.padding.width; })
        .above(0.0)
        .at_most(10.0);
    t.quantity("padding.element_size", Dimension::Length, "element edge used where a count is 0",
               [](S& s, double v) { s.padding.element_size = v; }, [](const S& s) { return s.padding.element_size; })
        .above(0.0)
        .at_most(1.0)
        .shown_in("mm");
    t.integer("padding.elements_length", "elements over the length (0: from element_size)",
              [](S& s, std::int64_t v) { s.padding.elements_length = static_cast<int>(v); },
              [](const S& s) { return std::int64_t{s.padding.elements_length}; })
        .at_least(0)
        .at_most(2000);
    t.integer("padding.elements_width", "elements over the width (0: from element_size)",
              [](S& s, std::int64_t v) { s.padding.elements_width = static_cast<int>(v); },
              [](const S& s) { return std::int64_t{s.padding.elements_width}; })
        .at_least(0)
        .at_most(2000);
    t.number("padding.grading", "largest over smallest in-plane element, the smallest at the impact point, [1, 50]",
             [](S& s, double v) { s.padding.grading = v; }, [](const S& s) { return s.padding.grading; })
        .at_least(1.0)
        .at_most(50.0);
    t.boolean("padding.rigid_backing", "back face fixed (the seed's rigid backing)",
              [](S& s, bool v) { s.padding.rigid_backing = v; }, [](const S& s) { return s.padding.rigid_backing; });
    t.choice("padding.edges", "lateral faces free or fixed", {"free", "fixed"},
             [](S& s, const std::string& v) { s.padding.edges = edge_condition_from_string(v); },
             [](const S& s) { return to_string(s.padding.edges); });
    t.boolean("padding.quarter_symmetry", "model a quarter with symmetry planes (central normal impact only)",
              [](S& s, bool v) { s.padding.quarter_symmetry = v; }, [](const S& s) { return s.padding.quarter_symmetry; });
    static const core::ParameterTable<PaddingLayer> layers = make_layer_parameters();
    t.group("padding.layers", "the layers, backing first, impact face last, one [[padding.layers]] each", layers,
            std::function<std::vector<PaddingLayer>&(S&)>([](S& s) -> std::vector<PaddingLayer>& { return s.padding.layers; }))
        .items(1, 16);
    // Solver and contact.
    t.include("solver.", solver_parameters(), std::function<SolverControls&(S&)>([](S& s) -> SolverControls& { return s.solver; }));
    t.quantity("solver.stop_after_separation", Dimension::Time,
               "stop this long after the head leaves the padding (0: run to end_time)",
               [](S& s, double v) { s.stop_after_separation = v; }, [](const S& s) { return s.stop_after_separation; })
        .at_least(0.0)
        .at_most(1.0)
        .shown_in("ms");
    t.include("solver.", contact_parameters(),
              std::function<ContactControls&(S&)>([](S& s) -> ContactControls& { return s.contact; }));
    // Output.
    t.quantity("output.rate", Dimension::Frequency, "sampling rate of the histories (at least 3.3 x the CFC)",
               [](S& s, double v) { s.output.rate = v; }, [](const S& s) { return s.output.rate; })
        .at_least(1000.0)
        .at_most(1e7)
        .shown_in("kHz");
    t.number("output.cfc", "CFC class of the acceleration channels before HIC (SAE J211; 0: unfiltered)",
             [](S& s, double v) { s.output.cfc = v; }, [](const S& s) { return s.output.cfc; })
        .at_least(0.0)
        .at_most(10000.0);
    // Quality limits.
    t.include("quality.", make_quality_parameters(),
              std::function<QualityLimits&(S&)>([](S& s) -> QualityLimits& { return s.quality; }));
    return t;
}

core::ParameterTable<QualityLimits> make_quality_parameters() {
    core::ParameterTable<QualityLimits> t;
    using Q = QualityLimits;
    t.number("bottoming_fraction",
             "a crush deeper than this fraction of the padding's thickness is a strike on the backing (its HIC is set by "
             "the contact penalty): the run is invalid",
             [](Q& q, double v) { q.bottoming_fraction = v; }, [](const Q& q) { return q.bottoming_fraction; })
        .above(0.0)
        .at_most(1.0);
    t.number("max_hourglass_share", "largest hourglass over internal energy at the end of a valid run (one-point element)",
             [](Q& q, double v) { q.max_hourglass_share = v; }, [](const Q& q) { return q.max_hourglass_share; })
        .at_least(0.0)
        .at_most(1.0);
    t.number("max_energy_error", "largest energy-balance error of a valid run, fraction of the initial energy",
             [](Q& q, double v) { q.max_energy_error = v; }, [](const Q& q) { return q.max_energy_error; })
        .at_least(0.0)
        .at_most(1.0);
    t.number("max_added_mass", "largest mass added by mass scaling in a valid run, fraction of the head mass",
             [](Q& q, double v) { q.max_added_mass = v; }, [](const Q& q) { return q.max_added_mass; })
        .at_least(0.0)
        .at_most(1.0);
    t.number("end_force_fraction",
             "the impact is over at the end time when the head moves away or its contact force is below this fraction of "
             "the peak; else the run ended mid-contact and is invalid",
             [](Q& q, double v) { q.end_force_fraction = v; }, [](const Q& q) { return q.end_force_fraction; })
        .at_least(0.0)
        .at_most(1.0);
    return t;
}

}  // namespace

std::vector<std::string> material_choices() {
    std::vector<std::string> names = material_preset_names();
    names.emplace_back("custom");
    return names;
}

namespace {
// Each table is built once, on first use (thread-safe static initialisation).
template <class Input, core::ParameterTable<Input> (*make)()>
const core::ParameterTable<Input>& built_once() {
    static const core::ParameterTable<Input> table = make();
    return table;
}
}  // namespace

const core::ParameterTable<Material>& material_parameters() { return built_once<Material, make_material_parameters>(); }
const core::ParameterTable<SolverControls>& solver_parameters() { return built_once<SolverControls, make_solver_parameters>(); }
const core::ParameterTable<ContactControls>& contact_parameters() { return built_once<ContactControls, make_contact_parameters>(); }
const core::ParameterTable<HeadImpactSpec>& head_impact_parameters() {
    return built_once<HeadImpactSpec, make_head_impact_parameters>();
}

namespace {

// The controls' own checks name their keys as a head-impact study does (solver.<key>).
template <class Controls>
void check_controls(const core::ParameterTable<Controls>& table, const Controls& c) {
    try {
        table.check(c);
    } catch (const core::ParameterError& e) {
        throw core::ParameterError("solver." + e.key(), e.problem());
    }
}

}  // namespace

void SolverControls::validate() const { check_controls(solver_parameters(), *this); }
void ContactControls::validate() const { check_controls(contact_parameters(), *this); }

}  // namespace crushpad::fe
