#pragma once
// A mesh read from a user's file (Abaqus/CalculiX .inp, Gmsh .msh 4.1): crushpad's Mesh, the
// named sets and surfaces of the file, and the file's ids of the nodes and elements so messages
// can name them as the user's pre-processor does. Readers: abaqus_inp.hpp, gmsh_msh.hpp; read_mesh
// picks one by the file's extension. Every reader validates what it returns (hex_check.hpp):
// a mesh it returns has finite coordinates and elements with a positive Jacobian at all corners.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "fe_head/contact_search.hpp"
#include "fe_head/mesh.hpp"

namespace crushpad::fe::mesh_io {

/// A named surface: faces of elements (TYPE=ELEMENT, a Gmsh physical surface) or nodes only
/// (TYPE=NODE). A contact master needs the faces, a slave the nodes.
struct Surface {
    /// 4 node indices each, ordered so that the right-hand rule gives the element's outward
    /// normal (as hex8::faces). Empty for a node surface.
    std::vector<Face> faces;
    std::vector<std::int32_t> face_element;  ///< the element of each face (dense index)
    std::vector<std::int32_t> nodes;         ///< node indices of the surface, ascending, unique
};

struct ImportedMesh {
    /// Coordinates in m (scaled on read), connectivity in crushpad's hex8 order (hex8.hpp),
    /// element_material all 0 (the caller assigns materials by element set).
    Mesh mesh;
    std::vector<std::int64_t> node_ids;     ///< the file's id of each node (dense index -> id)
    std::vector<std::int64_t> element_ids;  ///< the file's id of each element
    /// Element type of each element, an index into element_type_names ("C3D8", "C3D8R",
    /// "hexahedron" for Gmsh).
    std::vector<std::uint8_t> element_type;
    std::vector<std::string> element_type_names;
    /// Sets by name, dense indices ascending and unique. Abaqus names are upper-cased (Abaqus
    /// and CalculiX treat them case-insensitively); Gmsh names are kept as written, and a
    /// physical group without a name is named by its tag ("3").
    std::map<std::string, std::vector<std::int32_t>> node_sets;
    std::map<std::string, std::vector<std::int32_t>> element_sets;
    std::map<std::string, Surface> surfaces;
    /// Keywords or sections skipped because they define no geometry ("*MATERIAL", "$NodeData"),
    /// each once, in the order met; a caller may warn that they were not used.
    std::vector<std::string> ignored_keywords;
    /// Things a user may want to know that do not stop the read (nodes used by no element,
    /// empty sets).
    std::vector<std::string> warnings;
    std::filesystem::path file;  ///< the file read (for messages)

    /// Dense index of a node or element by the file's id; throws Error naming the file when the
    /// id is not in the mesh.
    std::int32_t node_index(std::int64_t id) const;
    std::int32_t element_index(std::int64_t id) const;
    /// The named set or surface; throws Error listing the names the file defines.
    const std::vector<std::int32_t>& node_set(const std::string& name) const;
    const std::vector<std::int32_t>& element_set(const std::string& name) const;
    const Surface& surface(const std::string& name) const;
};

struct ReadOptions {
    /// Metres per length unit of the file: 1 for m, 0.001 for a deck in mm. Applied on read.
    double length_scale = 1.0;
};

/// Reads a .inp (Abaqus/CalculiX) or .msh (Gmsh 4.1 ASCII) file, by its extension (any case).
ImportedMesh read_mesh(const std::filesystem::path& file, const ReadOptions& options = {});

/// The nodes of a set of elements, ascending and unique.
std::vector<std::int32_t> nodes_of_elements(const Mesh& mesh, const std::vector<std::int32_t>& elements);

}  // namespace crushpad::fe::mesh_io
