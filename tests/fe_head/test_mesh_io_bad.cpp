// The bad-mesh catalogue (bad_meshes/: one small file per defect, its first line or $Comments
// saying which): each is refused, and the message names the file and line of the defect and
// says what is wrong in words a user can act on.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fe_head/mesh_io/imported_mesh.hpp"

namespace crushpad::fe::mesh_io {
namespace {

namespace fs = std::filesystem;

struct BadMesh {
    const char* file;
    int line;  ///< the line the message must name (file:line:), 0 when it names the file only
    std::vector<const char*> words;
};

const BadMesh catalogue[] = {
    // Abaqus/CalculiX .inp
    {"inverted_element.inp", 12, {"element 1", "inverted", "corner 7, node 7 (scaled Jacobian -0.817)"}},
    {"mirrored_element.inp", 12, {"element 1", "negative at all 8 corners", "mirrored", "swap nodes 1-4 with 5-8"}},
    {"repeated_node.inp", 12, {"element 1", "degenerate", "uses node 3 twice"}},
    {"flat_element.inp", 12, {"element 1", "degenerate", "zero volume at corner 1, node 1 (scaled Jacobian 0)"}},
    {"unknown_element_type.inp", 11, {"TYPE=C3D4 is not supported", "C3D8, C3D8R"}},
    {"undefined_node.inp", 12, {"element 1 names node 99", "does not define"}},
    {"duplicate_node_id.inp", 6, {"node 3 is defined twice", "duplicate_node_id.inp:5)"}},
    {"duplicate_element_id.inp", 13, {"element 1 is defined twice", "duplicate_element_id.inp:12)"}},
    {"dangling_set_name.inp", 14, {"\"BACK_FACE\"", "neither a node id nor the name of a node set"}},
    {"undefined_elset_in_surface.inp", 14, {"surface \"CONTACT\"", "element set \"PADDING\"", "not defined"}},
    {"set_names_undefined_node.inp", 14, {"node set \"FIXED\" names node 77", "does not define"}},
    {"set_names_undefined_element.inp", 14, {"element set \"PAD\" names element 2", "does not define"}},
    {"truncated.inp", 12, {"ends inside element 1", "4 of its 8 nodes", "truncated"}},
    {"too_few_nodes.inp", 12, {"element 1 lists 7 nodes", "C3D8 has 8"}},
    {"nan_coordinate.inp", 8, {"y coordinate of node 6", "NaN", "finite"}},
    {"not_a_number.inp", 4, {"x coordinate of node 2", "\"1.0.0\" is not a number"}},
    {"id_out_of_range.inp", 10, {"node id", "3000000000", "outside the range 1..2147483647"}},
    {"two_coordinates.inp", 10, {"node 8 has 2 coordinates", "id, x, y, z"}},
    {"empty.inp", 0, {"defines no nodes"}},
    {"no_elements.inp", 0, {"no 8-node hexahedra", "C3D8"}},
    {"bad_face_id.inp", 14, {"face \"S7\"", "S1..S6"}},
    {"missing_include.inp", 2, {"*INCLUDE", "no such file", "no_such_mesh.inp"}},
    {"part_assembly.inp", 2, {"*PART", "parts and assemblies are not supported"}},
    // Gmsh .msh
    {"version22.msh", 2, {"MSH version 2.2", "version 4.1", "-format msh41"}},
    {"binary.msh", 2, {"binary", "ASCII"}},
    {"not_gmsh.msh", 0, {"not a Gmsh mesh", "$MeshFormat"}},
    {"tetrahedra.msh", 23, {"element type 4 (4-node tetrahedron)", "volume 1", "8-node hexahedra only"}},
    {"prisms.msh", 25, {"6-node prism", "8-node hexahedra only"}},
    {"hex20.msh", 29, {"20-node hexahedron", "8-node hexahedra only"}},
    {"truncated.msh", 24, {"ends inside $Nodes", "truncated"}},
    {"nan_coordinate.msh", 23, {"y coordinate of node 6", "nan", "finite"}},
    {"undefined_node.msh", 30, {"element 1 names node 9", "does not define"}},
    {"mirrored.msh", 30, {"element 1", "mirrored"}},
    {"node_count_mismatch.msh", 25, {"says 9 nodes", "hold 8"}},
    {"not_a_face.msh", 39, {"surface \"CONTACT\"", "not a face of any hexahedron"}},
    {"triangles_in_surface.msh", 38, {"3-node triangle", "physical surface \"CONTACT\"", "quadrangles"}},
    {"interior_face.msh", 47, {"surface \"CONTACT\"", "interior face", "boundary"}},
};

TEST(BadMeshes, EachIsRefusedNamingTheFileLineAndDefect) {
    const fs::path dir = fs::path(CRUSHPAD_SOURCE_DIR) / "tests/fe_head/bad_meshes";
    for (const BadMesh& bad : catalogue) {
        SCOPED_TRACE(bad.file);
        const fs::path file = dir / bad.file;
        ASSERT_TRUE(fs::exists(file));
        std::string message;
        try {
            read_mesh(file, {.length_scale = 1e-3});
            ADD_FAILURE() << bad.file << " was accepted";
            continue;
        } catch (const Error& e) {
            message = e.what();
        }
        const std::string at = file.string() + (bad.line ? ":" + std::to_string(bad.line) + ":" : ":");
        EXPECT_NE(message.find(at), std::string::npos) << "expected \"" << at << "\" in: " << message;
        for (const char* w : bad.words)
            EXPECT_NE(message.find(w), std::string::npos) << "expected \"" << w << "\" in: " << message;
    }
}

TEST(BadMeshes, EveryFileOfTheCatalogueIsInTheTable) {
    // A defect file added without a row would be tested by nobody.
    const fs::path dir = fs::path(CRUSHPAD_SOURCE_DIR) / "tests/fe_head/bad_meshes";
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        bool listed = false;
        for (const BadMesh& bad : catalogue) listed = listed || name == bad.file;
        EXPECT_TRUE(listed) << name << " is in bad_meshes/ but not in the catalogue";
    }
}

}  // namespace
}  // namespace crushpad::fe::mesh_io
