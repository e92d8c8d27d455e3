#pragma once
// Shape check of an 8-node hexahedron for the mesh readers: the Jacobian determinant at each
// corner, scaled by the lengths of its three columns (the "scaled Jacobian" of mesh-quality
// tools: 1 for a cube, 0 for a flat or collapsed corner, negative for an inverted one). The one-
// point element integrates at the centre only, but an element with a negative corner Jacobian
// has a folded shape whose centre gradient no longer describes it: crushpad refuses it on read.
namespace crushpad::fe::mesh_io {

enum class HexDefect {
    None,
    Mirrored,    ///< all 8 corners negative: the node order is the mirror image of hex8.hpp's
    Inverted,    ///< some corners negative: folded or twisted (a node on the wrong side)
    Degenerate,  ///< a corner with (scaled) Jacobian ~0: zero volume, flat or collapsed
};

struct HexShape {
    double scaled_jacobian[8];  ///< at each corner (node order of hex8.hpp)
    double volume;              ///< 8 det J at the centre (m^3 for coordinates in m)
    HexDefect defect;
    int worst_corner;           ///< the corner of the smallest scaled Jacobian (0..7)
};

/// Scaled Jacobians below this are degenerate (a face flattened to 1e-8 of its size).
inline constexpr double degenerate_scaled_jacobian = 1e-8;

HexShape check_hex(const double x[8], const double y[8], const double z[8]);

/// The corner's hint for a message: "mirrored node order", "inverted", "degenerate".
const char* defect_name(HexDefect defect);

}  // namespace crushpad::fe::mesh_io
