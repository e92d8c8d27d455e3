// validate(HeadImpactSpec) and the study-file names of the enums.
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "fe_head/head_impact.hpp"
#include "fe_head/invalid_input.hpp"

namespace crushpad::fe {

namespace {

std::string num(double v) { return message_number(v); }

[[noreturn]] void bad(const std::string& key, const std::string& value, const std::string& why) {
    refuse(key, value, why);
}

void require(bool ok, const std::string& key, double value, const std::string& why) {
    if (!ok || !std::isfinite(value)) bad(key, num(value), why);
}

std::string indexed(const std::string& key, std::size_t i) {
    std::ostringstream out;
    out << key << '[' << i << ']';
    return out.str();
}

constexpr long max_elements = 2'000'000;

}  // namespace

HeadformKind headform_kind_from_string(const std::string& name) {
    if (name == "rigid_sphere") return HeadformKind::RigidSphere;
    if (name == "rigid_ellipsoid") return HeadformKind::RigidEllipsoid;
    if (name == "flat_plate") return HeadformKind::FlatPlate;
    if (name == "deformable_sphere") return HeadformKind::DeformableSphere;
    throw Error("headform kind \"" + name +
                "\" is not known: use rigid_sphere, rigid_ellipsoid, flat_plate or deformable_sphere");
}

HourglassForm hourglass_form_from_string(const std::string& name) {
    if (name == "stiffness") return HourglassForm::Stiffness;
    if (name == "viscous") return HourglassForm::Viscous;
    throw Error("hourglass form \"" + name + "\" is not known: use stiffness or viscous");
}

ElementFormulation element_formulation_from_string(const std::string& name) {
    if (name == "one_point") return ElementFormulation::OnePoint;
    if (name == "selective_reduced") return ElementFormulation::SelectiveReduced;
    throw Error("element formulation \"" + name +
                "\" is not known: use one_point or selective_reduced");
}

EdgeCondition edge_condition_from_string(const std::string& name) {
    if (name == "free") return EdgeCondition::Free;
    if (name == "fixed") return EdgeCondition::Fixed;
    throw Error("edge condition \"" + name + "\" is not known: use free or fixed");
}

void validate(const HeadImpactSpec& spec) {
    const PaddingSpec& p = spec.padding;
    require(p.length > 0.0, "padding.length", p.length, "the block length must be > 0 m");
    require(p.width > 0.0, "padding.width", p.width, "the block width must be > 0 m");
    require(p.element_size > 0.0, "padding.element_size", p.element_size,
            "the element size must be > 0 m");
    require(p.elements_length >= 0, "padding.elements_length", p.elements_length,
            "the element count must be >= 0 (0: from element_size)");
    require(p.elements_width >= 0, "padding.elements_width", p.elements_width,
            "the element count must be >= 0 (0: from element_size)");
    require(p.grading >= 1.0 && p.grading <= 50.0, "padding.grading", p.grading,
            "the grading (largest / smallest element) must be in [1, 50]");
    if (p.layers.empty())
        bad("padding.layers", "an empty list", "the padding needs at least one layer");
    double thickness = 0.0;
    long nz = 0;
    for (std::size_t i = 0; i < p.layers.size(); ++i) {
        const std::string key = indexed("padding.layers", i);
        const PaddingLayer& layer = p.layers[i];
        require(layer.thickness > 0.0, key + ".thickness", layer.thickness,
                "a layer's thickness must be > 0 m");
        require(layer.elements >= 0, key + ".elements", layer.elements,
                "the element count must be >= 0 (0: from padding.element_size)");
        validate(layer.material, key + ".material");
        thickness += layer.thickness;
        nz += layer.elements > 0 ? layer.elements
                                 : std::max(1L, std::lround(std::ceil(layer.thickness / p.element_size - 1e-9)));
    }
    const long nx = p.elements_length > 0 ? p.elements_length
                                          : std::max(1L, std::lround(std::ceil(p.length / p.element_size - 1e-9)));
    const long ny = p.elements_width > 0 ? p.elements_width
                                         : std::max(1L, std::lround(std::ceil(p.width / p.element_size - 1e-9)));
    if (nx * ny * nz > max_elements)
        bad("padding", std::to_string(nx * ny * nz) + " elements",
            "the block may have at most " + std::to_string(max_elements) +
                " elements: use a larger element_size, grading or quarter_symmetry");

    const HeadformSpec& h = spec.headform;
    require(h.mass > 0.0, "headform.mass", h.mass, "the head mass must be > 0 kg");
    const bool deformable = h.kind == HeadformKind::DeformableSphere;
    if (h.kind == HeadformKind::RigidSphere || deformable)
        require(h.radius > 0.0, "headform.radius", h.radius, "the radius must be > 0 m");
    if (deformable) {
        require(h.elements_radius >= 2 && h.elements_radius <= 40, "headform.elements_radius",
                h.elements_radius,
                "the deformable head needs 2 to 40 elements from its centre to its surface");
        validate(h.material, "headform.material");
        // 8 m^3 + 24 m^2 (n - m) elements, m = n / 2 (sphere_mesh.hpp).
        const long n = h.elements_radius, m = n / 2;
        if (nx * ny * nz + 8 * m * m * m + 24 * m * m * (n - m) > max_elements)
            bad("headform.elements_radius", std::to_string(n),
                "the padding and the head may have at most " + std::to_string(max_elements) +
                    " elements together: use fewer head elements or a coarser padding");
    }
    if (h.kind == HeadformKind::RigidEllipsoid)
        for (std::size_t i = 0; i < 3; ++i)
            require(h.semi_axes[i] > 0.0, indexed("headform.semi_axes", i), h.semi_axes[i],
                    "each semi-axis must be > 0 m");
    for (std::size_t i = 0; i < 3; ++i)
        require(std::isfinite(h.velocity[i]), indexed("headform.velocity", i), h.velocity[i],
                "the velocity must be finite");
    require(h.velocity[2] < 0.0, "headform.velocity[2]", h.velocity[2],
            "the head must move toward the padding (vz < 0 m/s; the impact face looks up +z)");
    require(std::abs(h.impact_point[0]) < 0.5 * p.length, "headform.impact_point[0]",
            h.impact_point[0], "the impact point must lie inside the face, |x| < length / 2 = " +
                                   num(0.5 * p.length) + " m");
    require(std::abs(h.impact_point[1]) < 0.5 * p.width, "headform.impact_point[1]",
            h.impact_point[1], "the impact point must lie inside the face, |y| < width / 2 = " +
                                   num(0.5 * p.width) + " m");
    if (p.quarter_symmetry) {
        if (h.impact_point[0] != 0.0 || h.impact_point[1] != 0.0)
            bad("padding.quarter_symmetry", "true",
                "quarter symmetry needs a central impact (headform.impact_point = [0, 0])");
        if (h.velocity[0] != 0.0 || h.velocity[1] != 0.0)
            bad("padding.quarter_symmetry", "true",
                "quarter symmetry needs a velocity along -z only (headform.velocity = [0, 0, vz])");
    }

    const SolverSpec& s = spec.solver;
    require(s.end_time > 0.0 && s.end_time <= 1.0, "solver.end_time", s.end_time,
            "the end time must be in (0, 1] s");
    require(s.stop_after_separation >= 0.0, "solver.stop_after_separation",
            s.stop_after_separation, "must be >= 0 s (0: run to end_time)");
    require(s.time_step_safety > 0.0 && s.time_step_safety <= 1.0, "solver.time_step_safety",
            s.time_step_safety, "the safety factor must be in (0, 1]");
    require(s.hourglass_coefficient >= 0.0 && s.hourglass_coefficient <= 0.5,
            "solver.hourglass_coefficient", s.hourglass_coefficient,
            "the hourglass coefficient must be in [0, 0.5]");
    require(s.bulk_viscosity_linear >= 0.0 && s.bulk_viscosity_linear <= 1.0,
            "solver.bulk_viscosity_linear", s.bulk_viscosity_linear,
            "the linear bulk viscosity must be in [0, 1]");
    require(s.bulk_viscosity_quadratic >= 0.0 && s.bulk_viscosity_quadratic <= 4.0,
            "solver.bulk_viscosity_quadratic", s.bulk_viscosity_quadratic,
            "the quadratic bulk viscosity must be in [0, 4]");
    require(s.penalty_scale > 0.0 && s.penalty_scale <= 10.0, "solver.penalty_scale",
            s.penalty_scale, "the penalty scale must be in (0, 10]");
    require(s.friction >= 0.0 && s.friction <= 1.0, "solver.friction", s.friction,
            "the friction coefficient must be in [0, 1]");
    require(s.min_time_step > 0.0, "solver.min_time_step", s.min_time_step,
            "the time-step threshold must be > 0 s");
    require(s.mass_scaling_time_step >= 0.0 && s.mass_scaling_time_step <= 1e-3,
            "solver.mass_scaling_time_step", s.mass_scaling_time_step,
            "the mass-scaling step must be in [0, 1e-3] s (0: off)");

    const OutputSpec& o = spec.output;
    require(o.cfc >= 0.0, "output.cfc", o.cfc, "the CFC class must be >= 0 (0: unfiltered)");
    require(o.rate >= 1000.0 && o.rate >= 3.3 * o.cfc, "output.rate", o.rate,
            "the output rate must be >= 1000 Hz and >= 3.3 x CFC (" + num(3.3 * o.cfc) +
                " Hz: the filter's -3 dB point, 1.65 x CFC, must stay below Nyquist)");
    require(s.end_time * o.rate >= 10.0, "solver.end_time", s.end_time,
            "the run must span at least 10 output samples (" + num(10.0 / o.rate) + " s)");
}

}  // namespace crushpad::fe
