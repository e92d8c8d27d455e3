#include "fe_head/sphere_mesh.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace crushpad::fe {

namespace {

// Equiangular coordinate tan(pi/4 xi) of lattice line i of n; exact at -1, 0 and 1 so that the
// nodes on the cube's edges and on the symmetry planes come out identical from every face.
double equiangular(int i, int n) {
    if (2 * i == n) return 0.0;
    if (i == 0) return -1.0;
    if (i == n) return 1.0;
    return std::tan(0.25 * std::numbers::pi * (2.0 * i - n) / n);
}

// The six shells: the cube face idx[axis] == side (0 or n), and the two in-face lattice axes
// a, b ordered so that e_a x e_b is the outward normal (positive hex Jacobians, zeta radial).
struct Shell {
    int axis;
    bool high;
    int a, b;
};
constexpr Shell shells[6] = {{0, true, 1, 2}, {0, false, 2, 1}, {1, true, 2, 0},
                             {1, false, 0, 2}, {2, true, 0, 1}, {2, false, 1, 0}};

}  // namespace

SphereMesh sphere_mesh(double radius, int elements_radius, bool quarter) {
    if (!(radius > 0.0))
        throw Error("sphere_mesh: radius " + std::to_string(radius) + " m must be > 0");
    if (elements_radius < 2)
        throw Error("sphere_mesh: elements_radius " + std::to_string(elements_radius) +
                    " must be >= 2 (an inner cube and at least one shell layer)");
    const int h = elements_radius / 2;
    const int n = 2 * h;                  // inner cube elements a side
    const int layers = elements_radius - h;  // shell layers
    const double half = radius * 0.8 * h / elements_radius;  // inner cube half-size

    // Nodes keyed by lattice point (i, j, k) of the cube and layer l: l = 0 is the cube (every
    // lattice point), l >= 1 the shells (surface lattice points only).
    const int side = n + 1;
    std::vector<std::int32_t> index(static_cast<std::size_t>(side * side * side * (layers + 1)), -1);
    Mesh full;
    auto node = [&](int i, int j, int k, int l) {
        auto& slot = index[static_cast<std::size_t>(((l * side + k) * side + j) * side + i)];
        if (slot >= 0) return slot;
        const int lat[3] = {i, j, k};
        double cube[3], dir[3], norm = 0.0;
        for (int d = 0; d < 3; ++d) {
            cube[d] = half * (2.0 * lat[d] - n) / n;
            dir[d] = equiangular(lat[d], n);
            norm += dir[d] * dir[d];
        }
        const double s = static_cast<double>(l) / layers;
        double p[3];
        for (int d = 0; d < 3; ++d)
            p[d] = l == 0 ? cube[d] : (1.0 - s) * cube[d] + s * radius * dir[d] / std::sqrt(norm);
        if (l == layers) {  // on the sphere exactly, whatever the rounding of the blend
            for (int d = 0; d < 3; ++d) p[d] = radius * dir[d] / std::sqrt(norm);
        }
        slot = static_cast<std::int32_t>(full.x.size());
        full.x.push_back(p[0]);
        full.y.push_back(p[1]);
        full.z.push_back(p[2]);
        return slot;
    };

    std::vector<std::array<std::int32_t, 4>> outer;  // outer face of each shell element, or none
    auto add = [&](const std::array<std::int32_t, 8>& c, bool on_surface) {
        full.connectivity.insert(full.connectivity.end(), c.begin(), c.end());
        full.element_material.push_back(0);
        outer.push_back(on_surface ? std::array<std::int32_t, 4>{c[4], c[5], c[6], c[7]}
                                   : std::array<std::int32_t, 4>{-1, -1, -1, -1});
    };
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                add({node(i, j, k, 0), node(i + 1, j, k, 0), node(i + 1, j + 1, k, 0),
                     node(i, j + 1, k, 0), node(i, j, k + 1, 0), node(i + 1, j, k + 1, 0),
                     node(i + 1, j + 1, k + 1, 0), node(i, j + 1, k + 1, 0)},
                    false);
    for (const Shell& sh : shells)
        for (int l = 0; l < layers; ++l)
            for (int q = 0; q < n; ++q)
                for (int p = 0; p < n; ++p) {
                    auto at = [&](int da, int db, int dl) {
                        int lat[3];
                        lat[sh.axis] = sh.high ? n : 0;
                        lat[sh.a] = p + da;
                        lat[sh.b] = q + db;
                        return node(lat[0], lat[1], lat[2], l + dl);
                    };
                    add({at(0, 0, 0), at(1, 0, 0), at(1, 1, 0), at(0, 1, 0), at(0, 0, 1),
                         at(1, 0, 1), at(1, 1, 1), at(0, 1, 1)},
                        l == layers - 1);
                }

    SphereMesh out;
    if (!quarter) {
        out.mesh = std::move(full);
        for (const auto& f : outer)
            if (f[0] >= 0) out.surface_faces.push_back(f);
        return out;
    }
    // Quarter x >= 0, y >= 0: the elements whose centre lies there (no element straddles the
    // planes: they are lattice planes, i = n/2 and j = n/2), nodes renumbered in ascending order.
    const std::size_t ne = full.num_elements();
    std::vector<char> keep(ne, 0);
    std::vector<std::int32_t> renumber(full.num_nodes(), -1);
    for (std::size_t e = 0; e < ne; ++e) {
        double cx = 0.0, cy = 0.0;
        for (int k = 0; k < 8; ++k) {
            const auto v = static_cast<std::size_t>(full.connectivity[8 * e + static_cast<std::size_t>(k)]);
            cx += full.x[v];
            cy += full.y[v];
        }
        keep[e] = cx > 0.0 && cy > 0.0;
        if (keep[e])
            for (int k = 0; k < 8; ++k)
                renumber[static_cast<std::size_t>(full.connectivity[8 * e + static_cast<std::size_t>(k)])] = 0;
    }
    Mesh& m = out.mesh;
    for (std::size_t v = 0; v < full.num_nodes(); ++v) {
        if (renumber[v] < 0) continue;
        renumber[v] = static_cast<std::int32_t>(m.x.size());
        m.x.push_back(full.x[v]);
        m.y.push_back(full.y[v]);
        m.z.push_back(full.z[v]);
    }
    for (std::size_t e = 0; e < ne; ++e) {
        if (!keep[e]) continue;
        for (int k = 0; k < 8; ++k)
            m.connectivity.push_back(renumber[static_cast<std::size_t>(full.connectivity[8 * e + static_cast<std::size_t>(k)])]);
        m.element_material.push_back(0);
        if (outer[e][0] >= 0) {
            std::array<std::int32_t, 4> f{};
            for (int k = 0; k < 4; ++k)
                f[static_cast<std::size_t>(k)] = renumber[static_cast<std::size_t>(outer[e][static_cast<std::size_t>(k)])];
            out.surface_faces.push_back(f);
        }
    }
    return out;
}

}  // namespace crushpad::fe
