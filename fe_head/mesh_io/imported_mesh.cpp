#include "fe_head/mesh_io/imported_mesh.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "fe_head/mesh_io/abaqus_inp.hpp"
#include "fe_head/mesh_io/gmsh_msh.hpp"
#include "fe_head/mesh_io/text_input.hpp"

namespace crushpad::fe::mesh_io {
namespace {

std::int32_t index_of(const std::vector<std::int64_t>& ids, std::int64_t id, const char* what,
                      const std::filesystem::path& file) {
    const auto it = std::find(ids.begin(), ids.end(), id);
    if (it == ids.end())
        throw Error(file.string() + " defines no " + what + " " + std::to_string(id));
    return static_cast<std::int32_t>(it - ids.begin());
}

template <class Map>
const typename Map::mapped_type& named(const Map& map, const std::string& name, const char* what,
                                       const std::filesystem::path& file) {
    const auto it = map.find(name);
    if (it != map.end()) return it->second;
    std::string names;
    for (const auto& [n, v] : map) names += (names.empty() ? "\"" : ", \"") + n + "\"";
    throw Error(file.string() + " defines no " + what + " \"" + name + "\"; its " + what + "s are " +
                (names.empty() ? std::string("none") : names));
}

}  // namespace

std::int32_t ImportedMesh::node_index(std::int64_t id) const { return index_of(node_ids, id, "node", file); }

std::int32_t ImportedMesh::element_index(std::int64_t id) const {
    return index_of(element_ids, id, "element", file);
}

const std::vector<std::int32_t>& ImportedMesh::node_set(const std::string& name) const {
    return named(node_sets, name, "node set", file);
}

const std::vector<std::int32_t>& ImportedMesh::element_set(const std::string& name) const {
    return named(element_sets, name, "element set", file);
}

const Surface& ImportedMesh::surface(const std::string& name) const {
    return named(surfaces, name, "surface", file);
}

ImportedMesh read_mesh(const std::filesystem::path& file, const ReadOptions& options) {
    const std::string ext = detail::upper(file.extension().string());
    if (ext == ".INP") return read_abaqus_inp(file, options);
    if (ext == ".MSH") return read_gmsh_msh(file, options);
    throw Error("mesh file " + file.string() + ": unknown extension \"" + file.extension().string() +
                "\"; crushpad reads Abaqus/CalculiX decks (.inp) and Gmsh meshes (.msh, version 4.1 ASCII)");
}

std::vector<std::int32_t> nodes_of_elements(const Mesh& mesh, const std::vector<std::int32_t>& elements) {
    std::vector<std::int32_t> nodes;
    nodes.reserve(8 * elements.size());
    for (const std::int32_t e : elements) {
        const auto* c = &mesh.connectivity[8 * static_cast<std::size_t>(e)];
        nodes.insert(nodes.end(), c, c + 8);
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    return nodes;
}

}  // namespace crushpad::fe::mesh_io
