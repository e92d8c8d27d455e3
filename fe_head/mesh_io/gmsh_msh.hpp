#pragma once
// Reader of Gmsh meshes, MSH format 4.1 ASCII ($MeshFormat, $PhysicalNames, $Entities, $Nodes,
// $Elements; other sections skipped and listed in ImportedMesh::ignored_keywords).
//
// 8-node hexahedra (type 5) are the elements, in Gmsh's node order, which is hex8.hpp's. Physical
// groups become sets: of volumes -> element sets; of surfaces -> surfaces (each quadrangle, type
// 3, matched to the face of the hexahedron it lies on, oriented outward) and node sets; of curves
// and points -> node sets. Elements of dimension < 3 in no physical group are ignored.
// Refused with a message: other 3-D elements (tetrahedra, prisms, pyramids, 20/27-node hexahedra),
// non-quadrangles in a physical surface, binary files, versions other than 4.1.
#include <filesystem>

#include "fe_head/mesh_io/imported_mesh.hpp"

namespace crushpad::fe::mesh_io {

ImportedMesh read_gmsh_msh(const std::filesystem::path& file, const ReadOptions& options = {});

}  // namespace crushpad::fe::mesh_io
