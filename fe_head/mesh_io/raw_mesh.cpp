#include "fe_head/mesh_io/raw_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "core/error.hpp"
#include "fe_head/hex8.hpp"
#include "fe_head/mesh_io/hex_check.hpp"
#include "fe_head/mesh_io/text_input.hpp"

namespace crushpad::fe::mesh_io::detail {
namespace {

using IdMap = std::unordered_map<std::int64_t, std::int32_t>;

IdMap dense_ids(const RawMesh& raw, const std::vector<std::int64_t>& ids,
                const std::vector<Location>& at, const char* what) {
    IdMap map;
    map.reserve(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const auto [it, fresh] = map.emplace(ids[i], static_cast<std::int32_t>(i));
        if (!fresh) {
            throw Error(raw.where(at[i]) + ": " + what + " " + std::to_string(ids[i]) +
                        " is defined twice (first at " +
                        raw.where(at[static_cast<std::size_t>(it->second)]) +
                        "); ids must be unique");
        }
    }
    return map;
}

// "<file>:<line>: " of a set's first definition ("" when unknown).
std::string defined_at(const RawMesh& raw, const std::map<std::string, Location>& at, const std::string& name) {
    const auto it = at.find(name);
    return it == at.end() ? "" : raw.where(it->second) + ": ";
}

void sort_unique(std::vector<std::int32_t>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

std::string short_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

std::string corner_list(const std::int64_t* nodes) {
    std::string s;
    for (int k = 0; k < 8; ++k) {
        if (k) s += ' ';
        s += std::to_string(nodes[k]);
    }
    return s;
}

void check_element_shape(const RawMesh& raw, const ImportedMesh& out, std::size_t e) {
    const std::int32_t* c = &out.mesh.connectivity[8 * e];
    double x[8], y[8], z[8];
    for (int k = 0; k < 8; ++k) {
        x[k] = out.mesh.x[static_cast<std::size_t>(c[k])];
        y[k] = out.mesh.y[static_cast<std::size_t>(c[k])];
        z[k] = out.mesh.z[static_cast<std::size_t>(c[k])];
    }
    const HexShape shape = check_hex(x, y, z);
    if (shape.defect == HexDefect::None) return;
    const std::int64_t* ids = &raw.element_nodes[8 * e];
    const std::string head = raw.where(raw.element_at[e]) + ": element " +
                             std::to_string(raw.element_id[e]) + " (nodes " + corner_list(ids) + ")";
    const int w = shape.worst_corner;
    const std::string corner = "corner " + std::to_string(w + 1) + ", node " + std::to_string(ids[w]) +
                               " (scaled Jacobian " + short_number(shape.scaled_jacobian[w]) + ")";
    switch (shape.defect) {
        case HexDefect::Mirrored:
            throw Error(head + " is inverted: its Jacobian is negative at all 8 corners, so its "
                        "node order is mirrored. An 8-node hexahedron lists nodes 1-4 counter-"
                        "clockwise seen from the side of nodes 5-8, and 5-8 above 1-4 in the same "
                        "turn (Abaqus C3D8 and Gmsh order); swap nodes 1-4 with 5-8, or re-export "
                        "the mesh with outward-oriented elements");
        case HexDefect::Inverted:
            throw Error(head + " is inverted or folded: the Jacobian is negative at " + corner +
                        "; a node lies on the wrong side of the element. Fix the mesh there");
        case HexDefect::Degenerate:
            throw Error(head + " is degenerate: zero volume at " + corner +
                        ": a flat, collapsed or zero-volume hexahedron. crushpad needs 8 distinct "
                        "corners spanning a volume");
        case HexDefect::None: break;
    }
}

std::vector<std::int32_t> resolve_members(const RawMesh& raw, const IdMap& map,
                                          const std::vector<Member>& members, const char* what,
                                          const std::string& set_kind, const std::string& name) {
    std::vector<std::int32_t> out;
    out.reserve(members.size());
    for (const Member& m : members) {
        const auto it = map.find(m.id);
        if (it == map.end()) {
            throw Error(raw.where(m.at) + ": " + set_kind + " \"" + name + "\" names " + what + " " +
                        std::to_string(m.id) + ", which the mesh does not define");
        }
        out.push_back(it->second);
    }
    sort_unique(out);
    return out;
}

// Surface faces from quads (Gmsh): each quad must be a face of exactly one element.
using ElementFace = std::pair<std::int32_t, int>;  // (element, face of hex8::faces)

void add_quads(const RawMesh& raw, const IdMap& node_map, const std::string& name,
               const RawSurface& in, const ImportedMesh& out, std::vector<ElementFace>& faces) {
    if (in.quads.empty()) return;
    using Key = std::array<std::int32_t, 4>;
    struct KeyHash {
        std::size_t operator()(const Key& k) const {
            std::size_t h = 0;
            for (auto v : k) h = h * 1000003u ^ static_cast<std::size_t>(v);
            return h;
        }
    };
    struct Owner {
        std::int32_t element, face, count;
    };
    std::unordered_map<Key, Owner, KeyHash> owners;
    const std::size_t ne = out.mesh.num_elements();
    for (std::size_t e = 0; e < ne; ++e)
        for (int f = 0; f < 6; ++f) {
            Key k;
            for (int i = 0; i < 4; ++i) k[i] = out.mesh.connectivity[8 * e + hex8::faces[f][i]];
            std::sort(k.begin(), k.end());
            auto [it, fresh] = owners.emplace(k, Owner{static_cast<std::int32_t>(e), f, 1});
            if (!fresh) ++it->second.count;
        }
    for (const auto& q : in.quads) {
        Key k;
        for (int i = 0; i < 4; ++i) {
            const auto it = node_map.find(q.nodes[i]);
            if (it == node_map.end()) {
                throw Error(raw.where(q.at) + ": a quadrangle of the surface \"" + name +
                            "\" names node " + std::to_string(q.nodes[i]) +
                            ", which the mesh does not define");
            }
            k[i] = it->second;
        }
        std::sort(k.begin(), k.end());
        const auto it = owners.find(k);
        const std::string nodes = std::to_string(q.nodes[0]) + " " + std::to_string(q.nodes[1]) +
                                  " " + std::to_string(q.nodes[2]) + " " + std::to_string(q.nodes[3]);
        if (it == owners.end()) {
            throw Error(raw.where(q.at) + ": the quadrangle (nodes " + nodes + ") of the surface \"" +
                        name + "\" is not a face of any hexahedron; a surface must lie on the "
                        "elements' faces (mesh the surface and the volume together)");
        }
        if (it->second.count > 1) {
            throw Error(raw.where(q.at) + ": the quadrangle (nodes " + nodes + ") of the surface \"" +
                        name + "\" is an interior face shared by two hexahedra, so it has no "
                        "outward side; a surface must lie on the mesh's boundary");
        }
        faces.emplace_back(it->second.element, it->second.face);
    }
}

}  // namespace

std::string RawMesh::where(Location at) const {
    return detail::where(files[static_cast<std::size_t>(at.file)], at.line);
}

std::uint8_t RawMesh::type_index(const std::string& name) {
    for (std::size_t i = 0; i < element_type_names.size(); ++i)
        if (element_type_names[i] == name) return static_cast<std::uint8_t>(i);
    element_type_names.push_back(name);
    return static_cast<std::uint8_t>(element_type_names.size() - 1);
}

void RawMesh::ignore(const std::string& keyword) {
    if (std::find(ignored_keywords.begin(), ignored_keywords.end(), keyword) == ignored_keywords.end())
        ignored_keywords.push_back(keyword);
}

void check_length_scale(double length_scale, const std::filesystem::path& file) {
    if (!(std::isfinite(length_scale) && length_scale > 0.0)) {
        throw Error("reading " + file.string() + ": the length scale " + std::to_string(length_scale) +
                    " must be a finite number > 0 (metres per unit of the file: 1 for m, 0.001 for mm)");
    }
}

ImportedMesh build_mesh(const RawMesh& raw, double length_scale) {
    const std::filesystem::path& file = raw.files.front();
    check_length_scale(length_scale, file);
    if (raw.node_id.empty())
        throw Error(file.string() + ": the file defines no nodes (an empty or truncated mesh?)");
    if (raw.element_id.empty()) {
        throw Error(file.string() + ": the file defines no 8-node hexahedra" +
                    (raw.no_elements_hint.empty() ? "" : " (" + raw.no_elements_hint + ")"));
    }
    ImportedMesh out;
    out.file = file;
    out.ignored_keywords = raw.ignored_keywords;
    out.warnings = raw.warnings;
    out.node_ids = raw.node_id;
    out.element_ids = raw.element_id;
    out.element_type = raw.element_type;
    out.element_type_names = raw.element_type_names;
    const IdMap node_map = dense_ids(raw, raw.node_id, raw.node_at, "node");
    const IdMap element_map = dense_ids(raw, raw.element_id, raw.element_at, "element");

    const std::size_t nn = raw.node_id.size(), ne = raw.element_id.size();
    Mesh& mesh = out.mesh;
    mesh.x.resize(nn);
    mesh.y.resize(nn);
    mesh.z.resize(nn);
    for (std::size_t i = 0; i < nn; ++i) {
        const double* c = &raw.coordinates[3 * i];
        mesh.x[i] = c[0] * length_scale;
        mesh.y[i] = c[1] * length_scale;
        mesh.z[i] = c[2] * length_scale;
        if (!std::isfinite(mesh.x[i]) || !std::isfinite(mesh.y[i]) || !std::isfinite(mesh.z[i])) {
            throw Error(raw.where(raw.node_at[i]) + ": node " + std::to_string(raw.node_id[i]) +
                        " has a coordinate that overflows once scaled by " + std::to_string(length_scale));
        }
    }
    mesh.connectivity.resize(8 * ne);
    mesh.element_material.assign(ne, 0);
    std::vector<char> used(nn, 0);
    for (std::size_t e = 0; e < ne; ++e) {
        const std::int64_t* ids = &raw.element_nodes[8 * e];
        for (int k = 0; k < 8; ++k) {
            const auto it = node_map.find(ids[k]);
            if (it == node_map.end()) {
                throw Error(raw.where(raw.element_at[e]) + ": element " + std::to_string(raw.element_id[e]) +
                            " names node " + std::to_string(ids[k]) + " (its node " + std::to_string(k + 1) +
                            "), which the mesh does not define");
            }
            for (int j = 0; j < k; ++j) {
                if (ids[j] == ids[k]) {
                    throw Error(raw.where(raw.element_at[e]) + ": element " +
                                std::to_string(raw.element_id[e]) + " (nodes " + corner_list(ids) +
                                ") is degenerate: it uses node " + std::to_string(ids[k]) +
                                " twice (its nodes " + std::to_string(j + 1) + " and " +
                                std::to_string(k + 1) + "); collapsed hexahedra (wedges) are not "
                                "supported, crushpad needs 8 distinct corners");
                }
            }
            mesh.connectivity[8 * e + static_cast<std::size_t>(k)] = it->second;
            used[static_cast<std::size_t>(it->second)] = 1;
        }
        check_element_shape(raw, out, e);
    }
    const auto unused = std::count(used.begin(), used.end(), 0);
    if (unused > 0) {
        out.warnings.push_back(std::to_string(unused) + " of the " + std::to_string(nn) +
                               " nodes belong to no element (they carry no mass)");
    }

    for (const auto& [name, members] : raw.node_sets) {
        out.node_sets[name] = resolve_members(raw, node_map, members, "node", "node set", name);
        if (members.empty()) out.warnings.push_back(defined_at(raw, raw.node_set_at, name) + "node set \"" + name + "\" is empty");
    }
    for (const auto& [name, members] : raw.element_sets) {
        out.element_sets[name] = resolve_members(raw, element_map, members, "element", "element set", name);
        if (members.empty()) out.warnings.push_back(defined_at(raw, raw.element_set_at, name) + "element set \"" + name + "\" is empty");
    }
    for (const auto& [name, in] : raw.surfaces) {
        std::vector<ElementFace> faces;
        for (const auto& f : in.element_faces) {
            const auto it = element_map.find(f.element);
            if (it == element_map.end()) {
                throw Error(raw.where(f.at) + ": surface \"" + name + "\" names element " +
                            std::to_string(f.element) + ", which the mesh does not define");
            }
            faces.emplace_back(it->second, f.face);
        }
        add_quads(raw, node_map, name, in, out, faces);
        std::sort(faces.begin(), faces.end());  // a face named twice counts once
        faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
        Surface surface;
        for (const auto& [element, f] : faces) {
            const auto e = static_cast<std::size_t>(element);
            Face face;
            for (int i = 0; i < 4; ++i) face[i] = mesh.connectivity[8 * e + hex8::faces[f][i]];
            surface.faces.push_back(face);
            surface.face_element.push_back(element);
        }
        surface.nodes = resolve_members(raw, node_map, in.nodes, "node", "surface", name);
        for (const Face& f : surface.faces) surface.nodes.insert(surface.nodes.end(), f.begin(), f.end());
        sort_unique(surface.nodes);
        if (surface.nodes.empty()) out.warnings.push_back(raw.where(in.at) + ": surface \"" + name + "\" is empty");
        out.surfaces[name] = std::move(surface);
    }
    return out;
}

}  // namespace crushpad::fe::mesh_io::detail
