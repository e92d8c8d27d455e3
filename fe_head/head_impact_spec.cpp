// validate(HeadImpactSpec) and the study-file names of the enums. The range of every field is
// declared once, in head_impact_parameters(); this file adds the checks that involve several.
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/parameters.hpp"
#include "fe_head/head_impact.hpp"
#include "fe_head/head_impact_parameters.hpp"

namespace crushpad::fe {

namespace {

std::string num(double v) { return core::message_number(v); }

[[noreturn]] void refuse(const std::string& key, const std::string& problem) { throw core::ParameterError(key, problem); }

// Elements from a count or a size, in double so that no product of user numbers can wrap.
double cells(int count, double extent, double size) {
    return count > 0 ? count : std::max(1.0, std::ceil(extent / size - 1e-9));
}

constexpr double max_elements = 2'000'000;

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
    if (name == "fully_integrated") return ElementFormulation::FullyIntegrated;
    throw Error("element formulation \"" + name + "\" is not known: use one_point, selective_reduced or fully_integrated");
}

EdgeCondition edge_condition_from_string(const std::string& name) {
    if (name == "free") return EdgeCondition::Free;
    if (name == "fixed") return EdgeCondition::Fixed;
    throw Error("edge condition \"" + name + "\" is not known: use free or fixed");
}

std::string to_string(HeadformKind kind) {
    switch (kind) {
        case HeadformKind::RigidSphere: return "rigid_sphere";
        case HeadformKind::RigidEllipsoid: return "rigid_ellipsoid";
        case HeadformKind::FlatPlate: return "flat_plate";
        case HeadformKind::DeformableSphere: return "deformable_sphere";
    }
    return "?";
}
std::string to_string(HourglassForm form) { return form == HourglassForm::Stiffness ? "stiffness" : "viscous"; }
std::string to_string(ElementFormulation element) {
    switch (element) {
        case ElementFormulation::OnePoint: return "one_point";
        case ElementFormulation::SelectiveReduced: return "selective_reduced";
        case ElementFormulation::FullyIntegrated: return "fully_integrated";
    }
    return "?";
}
std::string to_string(EdgeCondition edges) { return edges == EdgeCondition::Free ? "free" : "fixed"; }

void validate(const HeadImpactSpec& spec) {
    head_impact_parameters().check(spec);

    const PaddingSpec& p = spec.padding;
    double nz = 0.0;
    for (std::size_t i = 0; i < p.layers.size(); ++i) {
        const PaddingLayer& layer = p.layers[i];
        validate(layer.material, "padding.layers[" + std::to_string(i + 1) + "].");
        nz += cells(layer.elements, layer.thickness, p.element_size);
    }
    const double nx = cells(p.elements_length, p.length, p.element_size);
    const double ny = cells(p.elements_width, p.width, p.element_size);
    const double padding_elements = nx * ny * nz;
    if (padding_elements > max_elements)
        refuse("padding.element_size", num(padding_elements) + " elements are not valid: the block may have at most " + num(max_elements) +
                                           " elements; use a larger element_size, grading or quarter_symmetry");

    const HeadformSpec& h = spec.headform;
    if (h.kind == HeadformKind::DeformableSphere) {
        validate(h.material, "headform.");
        // 8 m^3 + 24 m^2 (n - m) elements, m = n / 2 (sphere_mesh.hpp).
        const double n = h.elements_radius, m = std::floor(n / 2);
        if (padding_elements + 8 * m * m * m + 24 * m * m * (n - m) > max_elements)
            refuse("headform.elements_radius", std::to_string(h.elements_radius) + " is not valid: the padding and the head may "
                   "have at most " + num(max_elements) + " elements together; use fewer head elements or a coarser padding");
    }
    if (!std::isfinite(h.velocity[1]) || !std::isfinite(h.velocity[0]))
        refuse("headform.tangential_velocity", "the velocity along the face must be finite");
    if (!(std::abs(h.impact_point[0]) < 0.5 * p.length))
        refuse("headform.impact_point", "x = " + num(h.impact_point[0]) + " m is not valid: the impact point must lie inside "
               "the face, |x| < length / 2 = " + num(0.5 * p.length) + " m");
    if (!(std::abs(h.impact_point[1]) < 0.5 * p.width))
        refuse("headform.impact_point", "y = " + num(h.impact_point[1]) + " m is not valid: the impact point must lie inside "
               "the face, |y| < width / 2 = " + num(0.5 * p.width) + " m");
    if (p.quarter_symmetry) {
        if (h.impact_point[0] != 0.0 || h.impact_point[1] != 0.0)
            refuse("padding.quarter_symmetry", "quarter symmetry needs a central impact (headform.impact_point = [0, 0])");
        if (h.velocity[0] != 0.0 || h.velocity[1] != 0.0)
            refuse("padding.quarter_symmetry", "quarter symmetry needs a velocity along -z only (no tangential velocity)");
    }

    const OutputSpec& o = spec.output;
    if (o.cfc > 0.0 && o.rate < 3.3 * o.cfc)
        refuse("output.rate", num(o.rate) + " Hz is too slow for CFC " + num(o.cfc) + "; sample at least 3.3 x the CFC (" +
                                  num(3.3 * o.cfc) + " Hz: the filter's -3 dB point, 1.65 x CFC, must stay below Nyquist)");
    if (spec.solver.end_time * o.rate < 10.0)
        refuse("solver.end_time", num(spec.solver.end_time) + " s is not valid: the run must span at least 10 output samples (" +
                                      num(10.0 / o.rate) + " s)");
}

}  // namespace crushpad::fe
