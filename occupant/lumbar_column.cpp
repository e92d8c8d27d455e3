#include "occupant/lumbar_column.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include <toml++/toml.h>

#include "occupant/data_reader.hpp"

#include "core/units.hpp"
#include "occupant/dummy.hpp"

namespace crushpad::occupant {

void LumbarColumnGeometry::validate() const {
    auto fail = [](const std::string& what) { throw Error("lumbar column geometry: " + what); };
    if (!(length > 0.0 && length <= 2.0)) fail("length must be in (0, 2] m");
    if (!(std::isfinite(curvature) && std::abs(curvature) * length <= core::pi + 1e-12))
        fail("curvature times length must be within [-pi, pi] (at most a half circle)");
    if (elements < 1 || elements > max_elements) {
        std::ostringstream s;
        s << "elements must be in [1, " << max_elements << "], got " << elements;
        fail(s.str());
    }
    for (double o : load_cell_offset)
        if (!(std::isfinite(o) && std::abs(o) <= 0.5)) fail("load_cell_offset components must be within 0.5 m");
}

LumbarColumnReference reference_shape(const LumbarColumnGeometry& g) {
    g.validate();
    LumbarColumnReference r;
    const int n = g.elements;
    auto point = [&](double s) -> std::array<double, 2> {
        const double k = g.curvature;
        if (std::abs(k * s) < 1e-9) return {s - k * k * s * s * s / 6.0, 0.5 * k * s * s};
        return {std::sin(k * s) / k, (1.0 - std::cos(k * s)) / k};
    };
    for (int i = 0; i <= n; ++i) r.nodes.push_back(point(g.length * i / n));
    for (int e = 0; e < n; ++e) {
        const auto& a = r.nodes[static_cast<std::size_t>(e)];
        const auto& b = r.nodes[static_cast<std::size_t>(e + 1)];
        const double dx = b[0] - a[0], dz = b[1] - a[1];
        const double l = std::hypot(dx, dz);
        r.chord.push_back(l);
        r.direction.push_back({dx / l, dz / l});
        r.polygon_length += l;
    }
    r.top_angle = g.curvature * g.length;
    return r;
}

LumbarLumpedMass lumped_mass(const LumbarColumnGeometry& g, double mass, double radius_of_gyration_sq) {
    g.validate();
    if (!(mass >= 0.0) || !(radius_of_gyration_sq >= 0.0))
        throw Error("lumbar column lumped mass: mass and radius of gyration must be >= 0");
    // The centreline arc as a uniform line of mass (fine midpoint rule), about its centre of mass.
    constexpr int samples = 4000;
    const double k = g.curvature;
    auto point = [&](double s) -> std::array<double, 2> {
        if (std::abs(k * s) < 1e-9) return {s, 0.5 * k * s * s};
        return {std::sin(k * s) / k, (1.0 - std::cos(k * s)) / k};
    };
    double cx = 0.0, cz = 0.0;
    for (int i = 0; i < samples; ++i) {
        const auto p = point(g.length * (i + 0.5) / samples);
        cx += p[0];
        cz += p[1];
    }
    cx /= samples;
    cz /= samples;
    double j = 0.0;
    for (int i = 0; i < samples; ++i) {
        const auto p = point(g.length * (i + 0.5) / samples);
        j += (p[0] - cx) * (p[0] - cx) + (p[1] - cz) * (p[1] - cz);
    }
    const auto top = point(g.length);
    LumbarLumpedMass out;
    out.mass = mass;
    out.com = {cx - top[0], cz - top[1]};
    out.inertia = mass * (j / samples + radius_of_gyration_sq);
    return out;
}

LumbarLumpedMass LumbarColumnData::lumped() const {
    return lumped_mass(geometry, mass, properties.bending_rigidity / properties.axial_rigidity);
}

namespace {

// Reads keys of one column data file with messages naming the file and the key.
using Reader = DataReader;

}  // namespace

LumbarColumnData load_lumbar_column(const std::filesystem::path& file) {
    const Reader r(file);
    LumbarColumnData d;
    d.file = file;
    d.name = r.text("name");
    d.geometry.length = r.number("geometry.length", 0.02, 0.5, "m");
    d.geometry.curvature = r.number("geometry.curvature", -25.0, 25.0, "1/m");
    const double elements = r.number("geometry.elements", 1.0, LumbarColumnGeometry::max_elements, "elements");
    if (elements != std::floor(elements)) r.fail("geometry.elements", "must be a whole number");
    d.geometry.elements = static_cast<int>(elements);
    d.geometry.load_cell_offset = r.pair("load_cell.offset", 0.2, "m");
    if (std::abs(d.geometry.curvature) * d.geometry.length > core::pi)
        r.fail("geometry.curvature", "curvature times length must be within [-pi, pi]");
    d.diameter = r.number("section.diameter", 0.01, 0.3, "m");
    d.bore_diameter = r.number("section.bore_diameter", 0.0, 0.9 * d.diameter, "m (below 0.9 diameter)");
    d.youngs_modulus = r.number("rubber.youngs_modulus", 1e5, 1e9, "Pa");
    d.shear_modulus = r.number("rubber.shear_modulus", 3e4, 5e8, "Pa");
    d.shear_coefficient = r.number("rubber.shear_coefficient", 0.5, 1.0, "");
    d.properties.mooney_ratio = r.number("rubber.mooney_ratio", 0.0, 1.0, "", true);
    d.properties.viscous_time = r.number("rubber.viscous_time", 0.0, 0.1, "s");
    d.properties.cable_stiffness = r.number("cable.stiffness", 0.0, 1e9, "N/m");
    d.properties.cable_pretension = r.number("cable.pretension", 0.0, 1e4, "N");
    d.mass = r.number("mass.total", 0.01, 10.0, "kg");
    const double area = core::pi / 4.0 * (d.diameter * d.diameter - d.bore_diameter * d.bore_diameter);
    const double second_moment =
        core::pi / 64.0 * (std::pow(d.diameter, 4) - std::pow(d.bore_diameter, 4));
    d.properties.axial_rigidity = d.youngs_modulus * area;
    d.properties.bending_rigidity = d.youngs_modulus * second_moment;
    d.properties.shear_rigidity = d.shear_coefficient * d.shear_modulus * area;
    if (d.properties.cable_pretension > 0.0 && d.properties.cable_stiffness <= 0.0)
        r.fail("cable.pretension", "a pretension needs cable.stiffness > 0");
    if (!(d.properties.cable_pretension < 0.25 * d.properties.axial_rigidity))
        r.fail("cable.pretension", "must be below a quarter of E A (the rubber would collapse)");
    return d;
}

LumbarColumnData load_builtin_lumbar_column(const std::string& name) {
    if (name.find('/') != std::string::npos || name.find("..") != std::string::npos)
        throw Error("lumbar column data set '" + name + "': give a built-in name (e.g. lumbar_hybrid2) or use load_lumbar_column(path)");
    const std::filesystem::path file = builtin_data_dir() / (name + ".toml");
    if (!std::filesystem::exists(file))
        throw Error("no built-in lumbar column data set '" + name + "' (" + file.string() + "); shipped: lumbar_hybrid2");
    return load_lumbar_column(file);
}

}  // namespace crushpad::occupant
