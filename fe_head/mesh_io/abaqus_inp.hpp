#pragma once
// Reader of Abaqus/CalculiX input decks (.inp): the geometry and sets of a deck, everything else
// (materials, steps, output requests) skipped and listed in ImportedMesh::ignored_keywords.
//
// Read: *NODE (id, x, y, z; NSET=), *ELEMENT TYPE=C3D8 or C3D8R (id + 8 nodes, continued on the
// next line after a trailing comma; ELSET=), *NSET and *ELSET (ids and names of earlier sets,
// or GENERATE first, last[, step]), *SURFACE TYPE=ELEMENT (element set or id, face S1..S6) and
// TYPE=NODE (node set or id), *INCLUDE INPUT= (relative to the including file). Keywords and
// parameters in any case, spaces around '=' and ',' allowed, "**" comments.
// Refused with a message: other element types, assemblies (*PART, *INSTANCE), node and element
// generation (*NGEN, *NFILL, *ELGEN, ...), *NODE SYSTEM=, INPUT= on *NODE/*ELEMENT.
// C3D8 face numbering (Abaqus manual, "solid element library"): S1 = 1-2-3-4, S2 = 5-8-7-6,
// S3 = 1-5-6-2, S4 = 2-6-7-3, S5 = 3-7-8-4, S6 = 4-8-5-1; S(k) is hex8::faces[k-1].
#include <filesystem>

#include "fe_head/mesh_io/imported_mesh.hpp"

namespace crushpad::fe::mesh_io {

ImportedMesh read_abaqus_inp(const std::filesystem::path& file, const ReadOptions& options = {});

}  // namespace crushpad::fe::mesh_io
