// Cushion and webbing presets. The numbers are estimates (no published source gives these laws
// for the seed's seats and webbings); calibration scales them ("<surface>.stiffness_scale",
// "<belt>.stiffness_scale").
#include <cmath>
#include <optional>

#include "core/enum_names.hpp"
#include "core/error.hpp"
#include "occupant/sled_spec.hpp"

namespace crushpad::occupant {

Cushion cushion_preset(const std::string& name, bool child) {
    Cushion c;
    c.name = name;
    // Thickness: 2 in of seat-bottom foam for an adult seat, 1.5 in for an integrated child seat
    // (estimates of typical practice).
    const double thickness = child ? 0.038 : 0.051;
    if (name == "rigid") {
        c.thickness = 0.0;  // iron seat: the dummy's flesh is the only compliance
        return c;
    }
    c.thickness = thickness;
    if (name == "baseline") {
        // Medium-density polyurethane seat foam: linear to ~5% strain, plateau, densification
        // above ~70% (shape of typical flexible-foam compression curves; levels estimated).
        c.stress = Table{{0.0, 0.05, 0.40, 0.65, 0.80, 0.90, 0.95},
                         {0.0, 8e3, 14e3, 30e3, 120e3, 600e3, 2.0e6}};
    } else if (name == "soft") {
        // Low-density comfort foam: about a third of the baseline stresses up to densification.
        c.stress = Table{{0.0, 0.05, 0.40, 0.65, 0.80, 0.90, 0.95},
                         {0.0, 2.5e3, 4.5e3, 9e3, 40e3, 300e3, 2.0e6}};
    } else {
        throw Error("unknown cushion preset '" + name +
                    "': use \"rigid\", \"baseline\" or \"soft\", or give a user stress-strain table");
    }
    return c;
}

Table webbing_preset(const std::string& name) {
    // Force per strand (N) against strain. Polyester restraint webbing stretches about 6-8% at
    // its 2500 lbf (11.1 kN) proof load, nylon about 14-18% (estimates from typical webbing
    // elongation specifications); both stiffen as the weave tightens.
    if (name == "polyester")
        return Table{{0.0, 0.01, 0.03, 0.05, 0.07, 0.10}, {0.0, 500.0, 2800.0, 6500.0, 11000.0, 18000.0}};
    if (name == "nylon")
        return Table{{0.0, 0.02, 0.06, 0.10, 0.15, 0.20}, {0.0, 500.0, 2800.0, 6500.0, 11000.0, 16000.0}};
    throw Error("unknown webbing preset '" + name +
                "': use \"polyester\" or \"nylon\", or \"user\" with a force-strain table");
}

Seat default_seat(const Dummy& dummy, const std::string& cushion) {
    const bool child = dummy.occupant == core::Occupant::Child3yo;
    // Lengths scale with the thigh (hip to knee) of the occupant against the adult's 0.42 m.
    const double s = dummy.segments[UpperLeg].length / 0.42;
    const double deg = 3.14159265358979323846 / 180.0;
    Seat seat;
    const Cushion c = cushion_preset(cushion, child);
    // Seat pan through the seat reference point (origin), back reclined 13 deg from the pan's
    // normal (commuter seat) or 15 deg (child seat).
    const double recline = (child ? 15.0 : 13.0) * deg;
    const double back_height = (child ? 0.62 : 0.80) * (child ? 1.0 : s);
    // The child seat's pan reaches the knees (the thighs lie on the cushion, the shanks hang);
    // the commuter seat's ends under the thighs.
    const double pan_front = (child ? 0.60 : 0.45) * s;
    Surface pan{"seat_pan", {-0.05 * s, 0.0}, {pan_front, 0.0}, c, std::nullopt, {Pelvis, UpperLeg}};
    // An integrated child seat's shell is padded whatever its seat cushion: baseline foam on the
    // back (the seed's cushion study changes the seat cushion).
    const Cushion back_cushion = child ? cushion_preset("baseline", true) : c;
    Surface back{"seat_back",
                 {-back_height * std::sin(recline), back_height * std::cos(recline)},
                 {0.0, 0.0}, back_cushion, std::nullopt, {Pelvis, UpperTorso, Head}};
    seat.surfaces = {pan, back};
    if (child) {
        // Integrated child seat: the legs reach past the short pan; no floor within reach.
        seat.restraint.kind = RestraintKind::FivePoint;
        seat.restraint.webbing = "polyester";
    } else {
        seat.surfaces.push_back(Surface{"floor", {-0.3, -0.42}, {1.2, -0.42}, Cushion{}, std::nullopt,
                                        {Foot, LowerLeg}});
        seat.restraint.kind = RestraintKind::LapBelt;
        seat.restraint.webbing = "polyester";
    }
    // Lap belt anchors behind and below the H-point (belt at about 50 deg to the pan); shoulder
    // strap anchor on the back at shoulder height; crotch strap from the seat frame under the pan
    // (below the cushion, so that sinking into the foam does not stretch it).
    seat.restraint.lap_anchor = {0.05 * s, -0.05 * s};
    const double shoulder_height = (child ? 0.40 : 0.64) * (child ? 1.0 : s);
    seat.restraint.shoulder_anchor = {-shoulder_height * std::sin(recline) - 0.02 * s,
                                      shoulder_height * std::cos(recline)};
    seat.restraint.crotch_anchor = {0.22 * s, -0.08 * s};
    return seat;
}

namespace {
constexpr core::EnumName<RestraintKind> restraint_names[] = {{RestraintKind::None, "none"},
                                                             {RestraintKind::LapBelt, "lap_belt"},
                                                             {RestraintKind::FourPoint, "4_point"},
                                                             {RestraintKind::FivePoint, "5_point"}};
}  // namespace

RestraintKind restraint_kind(const std::string& name) {
    if (const std::optional<RestraintKind> kind = core::enum_value(restraint_names, name)) return *kind;
    throw Error("unknown restraint '" + name + "': use \"none\", \"lap_belt\", \"4_point\" or \"5_point\"");
}

std::string restraint_name(RestraintKind kind) { return std::string(core::enum_name(restraint_names, kind, "none")); }

void add_bulkhead(Seat& seat, double distance, std::optional<Table> padding) {
    if (!(distance > 0.2 && distance <= 3.0))
        throw Error("bulkhead distance " + std::to_string(distance) +
                    " m is not valid: give the distance ahead of the seat reference point, (0.2, 3] m");
    if (padding) {
        padding->validate("bulkhead padding");
        if (padding->x.front() != 0.0 || padding->y.front() != 0.0)
            throw Error("bulkhead padding: the force-crush table must start at (0 m, 0 N)");
        for (std::size_t i = 1; i < padding->y.size(); ++i)
            if (!(padding->y[i] > padding->y[i - 1]))
                throw Error("bulkhead padding: forces must increase with crush (point " + std::to_string(i) + ")");
    }
    seat.surfaces.push_back(Surface{"bulkhead", {distance, -1.0}, {distance, 2.0}, Cushion{}, std::move(padding),
                                    {Head, UpperTorso, UpperLeg, LowerLeg}});
}

}  // namespace crushpad::occupant
