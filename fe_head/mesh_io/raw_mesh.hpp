#pragma once
// What a mesh reader collects before validation (internal to mesh_io): nodes, elements and set
// members by the file's ids, each with the file and line it came from; build_mesh checks them
// all and turns them into an ImportedMesh of dense indices.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "fe_head/mesh_io/imported_mesh.hpp"

namespace crushpad::fe::mesh_io::detail {

struct Location {
    std::int32_t file = 0;  ///< index into RawMesh::files
    std::int64_t line = 0;
};

struct Member {
    std::int64_t id;
    Location at;
};

struct RawSurface {
    struct ElementFace {
        std::int64_t element;
        int face;  ///< 0..5, the face of hex8::faces
        Location at;
    };
    struct Quad {
        std::array<std::int64_t, 4> nodes;  ///< a face given by its nodes (Gmsh)
        Location at;
    };
    std::vector<ElementFace> element_faces;
    std::vector<Quad> quads;
    std::vector<Member> nodes;  ///< a node surface
    Location at;                ///< where it is defined
};

struct RawMesh {
    std::vector<std::filesystem::path> files;  ///< files[0] is the one the caller named
    std::vector<std::int64_t> node_id;
    std::vector<double> coordinates;  ///< 3 per node, in the file's unit
    std::vector<Location> node_at;
    std::vector<std::int64_t> element_id;
    std::vector<std::int64_t> element_nodes;  ///< 8 node ids per element, hex8 order
    std::vector<Location> element_at;
    std::vector<std::uint8_t> element_type;
    std::vector<std::string> element_type_names;
    std::map<std::string, std::vector<Member>> node_sets, element_sets;
    std::map<std::string, Location> node_set_at, element_set_at;  ///< first definition
    std::map<std::string, RawSurface> surfaces;
    std::vector<std::string> ignored_keywords;
    std::vector<std::string> warnings;
    /// Hint after "no elements" (what the file had instead), set by the reader.
    std::string no_elements_hint;

    std::string where(Location at) const;
    /// The index of an element type name, added when new.
    std::uint8_t type_index(const std::string& name);
    void ignore(const std::string& keyword);
};

/// Validates everything (ids, references, coordinates, element shapes, sets, surfaces) and
/// returns the dense mesh, coordinates multiplied by length_scale. Throws Error naming the file,
/// line and id of the first problem.
ImportedMesh build_mesh(const RawMesh& raw, double length_scale);

/// Throws unless length_scale is finite and > 0.
void check_length_scale(double length_scale, const std::filesystem::path& file);

}  // namespace crushpad::fe::mesh_io::detail
