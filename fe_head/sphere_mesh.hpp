#pragma once
// A ball meshed with hexahedra as a cubed sphere ("butterfly" mesh): an inner cube and six shells
// mapped from its faces to the sphere, so no element is degenerate (a polar sphere mesh would
// collapse wedges at the poles and the centre). The shells' outer nodes lie on the sphere on an
// equiangular grid (tan mapping), their inner nodes on the cube's faces; the radial lines blend
// linearly between them.
#include <array>
#include <cstdint>
#include <vector>

#include "fe_head/mesh.hpp"

namespace crushpad::fe {

struct SphereMesh {
    Mesh mesh;  ///< centred at the origin, every element of material 0
    /// Faces on the sphere (4 node indices, outward normal by the right-hand rule): the contact
    /// surface. Under quarter symmetry the faces on the planes x = 0 and y = 0 are not in it.
    std::vector<std::array<std::int32_t, 4>> surface_faces;
};

/// Ball of `radius` (m) with `elements_radius` elements from the centre to the surface along
/// each axis (>= 2): the inner cube has 2h elements a side, h = elements_radius / 2 (rounded
/// down), and each shell elements_radius - h layers; the cube's half-size is 0.8 h / n of the
/// radius (0.4 R for even n), which keeps the shell elements at the cube's corners 0.3 R / (n - h)
/// thick. 8 h^3 + 24 h^2 (n - h) elements (n = elements_radius). With quarter, only the part
/// x >= 0, y >= 0 (a quarter of the elements; nodes on both planes exist, so symmetry
/// conditions can be put on them). Error when elements_radius < 2 or radius <= 0.
SphereMesh sphere_mesh(double radius, int elements_radius, bool quarter);

}  // namespace crushpad::fe
