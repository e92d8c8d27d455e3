#include "occupant/dummy.hpp"

#include <cmath>
#include <sstream>

#include <toml++/toml.h>

#include "occupant/data_reader.hpp"

#include "core/error.hpp"
#include "core/units.hpp"

namespace crushpad::occupant {

namespace {

constexpr double deg = core::pi / 180.0;

const std::array<const char*, segment_count> segment_names = {
    "pelvis", "lumbar_spine", "upper_torso", "neck", "head",
    "upper_arm", "lower_arm", "upper_leg", "lower_leg", "foot"};

const std::array<const char*, 9> joints = {"lumbar", "lumbar_thoracic", "neck", "head_neck",
                                           "shoulder", "elbow", "hip", "knee", "ankle"};

const std::array<const char*, 10> joint_properties = {
    "flexion_stiffness", "extension_stiffness", "cubic_stiffness", "flexion_damping",
    "extension_damping", "friction", "flexion_limit", "extension_limit", "stop_stiffness",
    "stop_damping"};

struct PropertyRule {
    const char* unit;
    double min, max;
    bool degrees;  // given in degrees in the file (key "<property>_deg")
};

PropertyRule joint_rule(const std::string& property) {
    if (property == "cubic_stiffness") return {"N m/rad^3", 0.0, 1e6, false};
    if (property.find("stiffness") != std::string::npos) return {"N m/rad", 0.0, 1e7, false};
    if (property.find("damping") != std::string::npos) return {"N m s/rad", 0.0, 1e4, false};
    if (property == "friction") return {"N m", 0.0, 1e4, false};
    return {"rad", 0.0, core::pi, true};  // limits
}

// Reads keys of one data file with messages naming the file and the key.
using Reader = DataReader;

SegmentData read_segment(const Reader& r, const std::string& name, bool needs_length) {
    const std::string p = "segments." + name + ".";
    SegmentData s;
    s.mass = r.number(p + "mass", 1e-3, 100.0, "kg");
    s.inertia = r.number(p + "inertia", 1e-6, 10.0, "kg m^2");
    s.length = r.number(p + "length", needs_length ? 1e-3 : 0.0, 2.0, "m");
    s.com = r.pair(p + "com", 2.0, "m");
    s.contact.center = r.pair(p + "contact_center", 2.0, "m");
    s.contact.semi_axes = r.pair(p + "contact_semi_axes", 1.0, "m");
    if (!(s.contact.semi_axes[0] > 0.0 && s.contact.semi_axes[1] > 0.0))
        r.fail(p + "contact_semi_axes", "both semi-axes must be > 0 m");
    s.contact.angle = r.number(p + "contact_angle_deg", -360.0, 360.0, "deg") * deg;
    s.contact_area = r.number(p + "contact_area", 0.0, 1.0, "m^2");
    s.flesh.x = r.numbers(p + "flesh_penetration");
    s.flesh.y = r.numbers(p + "flesh_force");
    try {
        s.flesh.validate("flesh law");
    } catch (const Error& e) {
        r.fail(p + "flesh_penetration", e.what());
    }
    if (s.flesh.x.front() != 0.0 || s.flesh.y.front() != 0.0)
        r.fail(p + "flesh_penetration", "the flesh law must start at (0 m, 0 N)");
    for (std::size_t i = 1; i < s.flesh.y.size(); ++i)
        if (!(s.flesh.y[i] > s.flesh.y[i - 1]))
            r.fail(p + "flesh_force", "forces must increase with penetration");
    s.posture_angle = r.number(p + "posture_angle_deg", -360.0, 360.0, "deg") * deg;
    return s;
}

// Segments whose distal joint (at their length) carries another segment.
bool has_child_at_end(int segment) {
    return segment == LumbarSpine || segment == UpperTorso || segment == Neck ||
           segment == UpperArm || segment == UpperLeg || segment == LowerLeg;
}

}  // namespace

const char* segment_name(int segment) { return segment_names.at(static_cast<std::size_t>(segment)); }
const std::array<const char*, 9>& joint_names() { return joints; }
const std::array<const char*, 10>& joint_property_names() { return joint_properties; }

double Dummy::total_mass() const {
    double m = 0.0;
    for (const auto& s : segments) m += s.mass;
    return m;
}

Dummy load_dummy(const std::filesystem::path& file) {
    const Reader r(file);
    Dummy d;
    d.file = file;
    d.name = r.text("name");
    const std::string kind = r.text("occupant");
    if (kind == "adult") d.occupant = core::Occupant::Adult50th;
    else if (kind == "child") d.occupant = core::Occupant::Child3yo;
    else r.fail("occupant", "'" + kind + "' is not valid: use \"adult\" or \"child\"");

    for (int i = 0; i < segment_count; ++i)
        d.segments[static_cast<std::size_t>(i)] =
            read_segment(r, segment_names[static_cast<std::size_t>(i)],
                         has_child_at_end(i));

    d.lumbar_base = r.pair("points.lumbar_base", 1.0, "m");
    d.shoulder = r.pair("points.shoulder", 1.0, "m");
    d.lap_belt_point = r.pair("points.lap_belt", 1.0, "m");
    d.shoulder_belt_point = r.pair("points.shoulder_belt", 1.0, "m");
    d.crotch_point = r.pair("points.crotch", 1.0, "m");

    const double stated = r.number("total_mass_lb", 1.0, 500.0, "lb") * core::lbm_in_kg;
    if (std::abs(d.total_mass() - stated) > 0.01 * stated) {
        std::ostringstream s;
        s << "segment masses sum to " << d.total_mass() / core::lbm_in_kg
          << " lb, more than 1% away from the stated total; fix the segment masses or the total";
        r.fail("total_mass_lb", s.str());
    }

    for (const char* joint : joints) {
        r.table(std::string("joints.") + joint);
        for (const char* property : joint_properties) {
            const PropertyRule rule = joint_rule(property);
            const std::string key = std::string("joints.") + joint + "." + property +
                                    (rule.degrees ? "_deg" : "");
            double v = rule.degrees ? r.number(key, 0.0, 180.0, "deg") * deg
                                    : r.number(key, rule.min, rule.max, rule.unit);
            d.parameters.add(std::string(joint) + "." + property, v, rule.min, rule.max, rule.unit,
                             std::string("joint property, default from ") + file.filename().string());
        }
    }
    struct LumbarRule { const char* key; const char* unit; double min, max; };
    const LumbarRule lumbar[] = {{"axial_stiffness", "N/m", 1e3, 1e9},
                                 {"axial_damping", "N s/m", 0.0, 1e6},
                                 {"shear_stiffness", "N/m", 1e3, 1e9},
                                 {"shear_damping", "N s/m", 0.0, 1e6}};
    for (const auto& l : lumbar)
        d.parameters.add(std::string("lumbar.") + l.key, r.number(std::string("lumbar.") + l.key, l.min, l.max, l.unit),
                         l.min, l.max, l.unit,
                         std::string("lumbar spine column, default from ") + file.filename().string());
    if (r.has("lumbar.column")) {
        d.lumbar_column = r.text("lumbar.column");
        if (d.lumbar_column.empty() || d.lumbar_column.find('/') != std::string::npos ||
            d.lumbar_column.find("..") != std::string::npos)
            r.fail("lumbar.column", "must name a column data set beside this file (e.g. \"lumbar_hybrid2\")");
        if (!std::filesystem::exists(file.parent_path() / (d.lumbar_column + ".toml")))
            r.fail("lumbar.column", "no column data set '" + d.lumbar_column + ".toml' beside this file");
    }
    return d;
}

std::filesystem::path builtin_data_dir() { return CRUSHPAD_OCCUPANT_DATA_DIR; }

Dummy load_builtin_dummy(const std::string& name) {
    const std::filesystem::path file = builtin_data_dir() / (name + ".toml");
    if (!std::filesystem::exists(file))
        throw Error("no built-in occupant data set '" + name +
                    "': use \"hybrid2_50th\" or \"child_3yo\", or give a data file path");
    return load_dummy(file);
}

}  // namespace crushpad::occupant
