#include "fe_head/mesh_io/gmsh_msh.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "fe_head/mesh_io/raw_mesh.hpp"
#include "fe_head/mesh_io/text_input.hpp"

namespace crushpad::fe::mesh_io {
namespace {
namespace fs = std::filesystem;
using namespace detail;

struct ElementKind {
    int type, nodes;
    const char* name;
};
// Gmsh's element types (gmsh manual, "MSH file format"), the ones a hex mesh's file may hold.
constexpr ElementKind kinds[] = {
    {1, 2, "2-node line"},          {2, 3, "3-node triangle"},       {3, 4, "4-node quadrangle"},
    {4, 4, "4-node tetrahedron"},   {5, 8, "8-node hexahedron"},     {6, 6, "6-node prism"},
    {7, 5, "5-node pyramid"},       {8, 3, "3-node line"},           {9, 6, "6-node triangle"},
    {10, 9, "9-node quadrangle"},   {11, 10, "10-node tetrahedron"}, {12, 27, "27-node hexahedron"},
    {13, 18, "18-node prism"},      {14, 14, "14-node pyramid"},     {15, 1, "point"},
    {16, 8, "8-node quadrangle"},   {17, 20, "20-node hexahedron"},  {18, 15, "15-node prism"},
    {19, 13, "13-node pyramid"},
};

const ElementKind* kind_of(std::int64_t type) {
    for (const auto& k : kinds)
        if (k.type == type) return &k;
    return nullptr;
}

std::string type_text(std::int64_t type) {
    const ElementKind* k = kind_of(type);
    return "element type " + std::to_string(type) + (k ? std::string(" (") + k->name + ")" : "");
}

using DimTag = std::pair<int, std::int64_t>;

class MshReader {
public:
    MshReader(RawMesh& raw, const fs::path& file) : raw_(raw), file_(file), in_(file) {
        if (!in_) throw Error("cannot open mesh file " + file.string());
    }

    void read() {
        auto first = next_line_or_eof();
        if (!first || trim(*first) != "$MeshFormat") {
            throw Error(file_.string() + ": not a Gmsh mesh: the first line must be $MeshFormat");
        }
        mesh_format();
        while (auto line = next_line_or_eof()) {
            const std::string name(trim(*line));
            if (!name.starts_with("$") || name.starts_with("$End")) {
                throw Error(here() + ": expected a section ($Nodes, $Elements, ...), found \"" + name + "\"");
            }
            const std::string section = name.substr(1);
            if (section == "PhysicalNames") physical_names();
            else if (section == "Entities") entities();
            else if (section == "Nodes") nodes();
            else if (section == "Elements") elements();
            else {
                skip_section(section);
                continue;
            }
            expect_end(section);
        }
        if (in_.bad()) throw Error("error while reading " + file_.string());
        for (const auto& [key, name] : names_) {
            if (!used_groups_.count(key)) {
                raw_.warnings.push_back("physical group \"" + name + "\" (dimension " +
                                        std::to_string(key.first) + ") has no elements");
            }
        }
        if (raw_.element_id.empty() && max_dim_ >= 0 && max_dim_ < 3) {
            raw_.no_elements_hint = "the file has elements of dimension " + std::to_string(max_dim_) +
                                    " at most: mesh the volumes with hexahedra (gmsh -3 with "
                                    "recombination), and if physical groups are defined, put the "
                                    "volumes in one too or set Mesh.SaveAll = 1 (Gmsh saves only "
                                    "the elements of physical groups when there are any)";
        }
    }

private:
    RawMesh& raw_;
    fs::path file_;
    std::ifstream in_;
    std::string text_;
    std::int64_t line_ = 0;
    std::string section_ = "$MeshFormat";
    std::map<DimTag, std::string> names_;           // physical (dim, tag) -> name
    std::map<DimTag, std::vector<std::int64_t>> groups_;  // entity (dim, tag) -> physical tags
    std::set<DimTag> used_groups_;
    bool have_entities_ = false;
    int max_dim_ = -1;

    std::string here() const { return where(file_, line_); }
    Location at() const { return {0, line_}; }

    std::optional<std::string_view> next_line_or_eof() {
        while (std::getline(in_, text_)) {
            ++line_;
            if (!trim(text_).empty()) return std::string_view(text_);
        }
        return std::nullopt;
    }

    std::string_view next_line(const char* expecting) {
        const auto line = next_line_or_eof();
        if (!line) {
            throw Error(where(file_, line_) + ": the file ends inside " + section_ + " while " +
                        expecting + " was expected (a truncated file?)");
        }
        return *line;
    }

    std::vector<std::string_view> tokens(const char* expecting, std::size_t at_least) {
        const auto t = split_blanks(next_line(expecting));
        if (t.size() < at_least) {
            throw Error(here() + ": " + std::to_string(t.size()) + " fields where " + expecting +
                        " (" + std::to_string(at_least) + " fields) was expected in " + section_);
        }
        return t;
    }

    std::int64_t count(std::string_view t, const char* what) { return parse_count(t, here(), what); }

    std::int64_t id(std::string_view t, const char* what) const {
        if (const auto v = to_id(t)) return *v;  // the message is built only on failure
        return parse_id(t, here(), what);
    }

    void expect_end(const std::string& section) {
        const std::string end = "$End" + section;
        const auto line = trim(next_line(end.c_str()));
        if (line != end) {
            throw Error(here() + ": expected " + end + ", found \"" + std::string(line.substr(0, 40)) +
                        "\" (the counts in the section's header do not match its contents?)");
        }
    }

    void mesh_format() {
        const auto t = tokens("version file-type data-size", 3);
        if (t[1] != "0") {
            throw Error(here() + ": a binary .msh file (file-type " + std::string(t[1]) +
                        "): crushpad reads ASCII only; save it as ASCII (gmsh -format msh41 "
                        "-save, or Mesh.Binary = 0)");
        }
        if (t[0] != "4.1") {
            throw Error(here() + ": MSH version " + std::string(t[0]) + ": crushpad reads version 4.1 "
                        "(gmsh 4.2 and later write it; convert with gmsh file.msh -format msh41 -save "
                        "or set Mesh.MshFileVersion = 4.1)");
        }
        expect_end("MeshFormat");
    }

    void skip_section(const std::string& section) {
        raw_.ignore("$" + section);
        section_ = "$" + section;
        const std::string end = "$End" + section;
        while (trim(next_line(end.c_str())) != end) {
        }
    }

    void physical_names() {
        section_ = "$PhysicalNames";
        const std::int64_t n = count(tokens("the number of names", 1)[0], "number of physical names");
        for (std::int64_t i = 0; i < n; ++i) {
            const std::string_view line = next_line("dimension tag \"name\"");
            const auto t = split_blanks(line);
            const std::size_t open = line.find('"'), close = line.rfind('"');
            if (t.size() < 3 || open == std::string_view::npos || close <= open)
                throw Error(here() + ": a physical name line is: dimension tag \"name\"");
            const std::int64_t dim = count(t[0], "dimension");
            const std::int64_t tag = parse_id(t[1], here(), "physical tag");
            names_[{static_cast<int>(dim), tag}] = std::string(line.substr(open + 1, close - open - 1));
        }
    }

    void entities() {
        section_ = "$Entities";
        have_entities_ = true;
        const auto head = tokens("numPoints numCurves numSurfaces numVolumes", 4);
        std::int64_t n[4];
        for (int d = 0; d < 4; ++d) n[d] = count(head[static_cast<std::size_t>(d)], "number of entities");
        for (int d = 0; d < 4; ++d) {
            const std::size_t physical_at = d == 0 ? 4 : 7;  // tag, x y z | tag, box of 6 numbers
            for (std::int64_t i = 0; i < n[d]; ++i) {
                const auto t = tokens("an entity", physical_at + 1);
                const std::int64_t tag = parse_id(t[0], here(), "entity tag");
                const std::int64_t np = count(t[physical_at], "number of physical tags");
                if (t.size() < physical_at + 1 + static_cast<std::size_t>(np))
                    throw Error(here() + ": the entity lists fewer physical tags than its count " + std::to_string(np));
                auto& phys = groups_[{d, tag}];
                for (std::int64_t p = 0; p < np; ++p) {
                    const auto v = to_integer(t[physical_at + 1 + static_cast<std::size_t>(p)]);
                    if (!v) throw Error(here() + ": a physical tag is not a whole number");
                    phys.push_back(*v < 0 ? -*v : *v);
                }
            }
        }
    }

    // Reads `n` whitespace-separated tokens over as many lines as they take.
    template <class F>
    void each_token(std::int64_t n, const char* what, F&& f) {
        std::int64_t done = 0;
        while (done < n) {
            const auto t = split_blanks(next_line(what));
            if (done + static_cast<std::int64_t>(t.size()) > n)
                throw Error(here() + ": more values than the block's count where " + what + " was expected");
            for (const auto& tok : t) f(tok, done++);
        }
    }

    void nodes() {
        section_ = "$Nodes";
        const auto head = tokens("numEntityBlocks numNodes minNodeTag maxNodeTag", 4);
        const std::int64_t blocks = count(head[0], "number of entity blocks");
        const std::int64_t total = count(head[1], "number of nodes");
        std::int64_t seen = 0;
        for (std::int64_t b = 0; b < blocks; ++b) {
            const auto t = tokens("entityDim entityTag parametric numNodesInBlock", 4);
            const std::int64_t dim = count(t[0], "entity dimension");
            const bool parametric = t[2] != "0";
            const std::int64_t n = count(t[3], "number of nodes in the block");
            const std::size_t first = raw_.node_id.size();
            each_token(n, "a node tag", [&](std::string_view tok, std::int64_t) {
                raw_.node_id.push_back(id(tok, "node tag"));
                raw_.node_at.push_back(at());
            });
            const std::int64_t per_node = 3 + (parametric ? dim : 0);
            each_token(n * per_node, "node coordinates", [&](std::string_view tok, std::int64_t k) {
                const std::int64_t c = k % per_node;
                if (c >= 3) return;  // parametric coordinates
                const std::size_t node = first + static_cast<std::size_t>(k / per_node);
                const auto v = to_real(tok);  // the message is built only on failure
                raw_.coordinates.push_back(
                    v ? *v : parse_real(tok, here(), std::string(1, "xyz"[c]) + " coordinate of node " +
                                                         std::to_string(raw_.node_id[node])));
            });
            seen += n;
        }
        if (seen != total) {
            throw Error(here() + ": the $Nodes header says " + std::to_string(total) +
                        " nodes but its blocks hold " + std::to_string(seen));
        }
    }

    std::string group_name(int dim, std::int64_t tag) {
        used_groups_.insert({dim, tag});
        const auto it = names_.find({dim, tag});
        return it != names_.end() ? it->second : std::to_string(tag);
    }

    void elements() {
        section_ = "$Elements";
        if (!names_.empty() && !have_entities_) {
            raw_.warnings.push_back("the file has $PhysicalNames but no $Entities, so its elements "
                                    "cannot be assigned to physical groups");
        }
        const auto head = tokens("numEntityBlocks numElements minElementTag maxElementTag", 4);
        const std::int64_t blocks = count(head[0], "number of entity blocks");
        const std::int64_t total = count(head[1], "number of elements");
        std::int64_t seen = 0;
        const std::uint8_t hex = raw_.type_index("hexahedron");
        for (std::int64_t b = 0; b < blocks; ++b) {
            const auto t = tokens("entityDim entityTag elementType numElementsInBlock", 4);
            const std::int64_t dim = count(t[0], "entity dimension");
            const std::int64_t entity = parse_id(t[1], here(), "entity tag");
            const auto type = to_integer(t[2]);
            const std::int64_t n = count(t[3], "number of elements in the block");
            if (!type) throw Error(here() + ": the element type \"" + std::string(t[2]) + "\" is not a number");
            if (dim > 3) throw Error(here() + ": entity dimension " + std::to_string(dim) + " (0..3)");
            max_dim_ = std::max(max_dim_, static_cast<int>(dim));
            const auto g = groups_.find({static_cast<int>(dim), entity});
            const std::vector<std::int64_t> none;
            const auto& phys = g != groups_.end() ? g->second : none;
            const ElementKind* kind = kind_of(*type);
            if (dim == 3 && *type != 5) {
                throw Error(here() + ": " + type_text(*type) + " in volume " + std::to_string(entity) +
                            ": crushpad reads 8-node hexahedra only (Gmsh type 5); mesh the volume "
                            "with hexahedra (transfinite + recombine, or subdivide with "
                            "Mesh.SubdivisionAlgorithm = 2)");
            }
            if (dim == 2 && !phys.empty() && *type != 3) {
                throw Error(here() + ": " + type_text(*type) + " in the physical surface \"" +
                            group_name(2, phys.front()) + "\": a surface must be made of quadrangles "
                            "(type 3), the faces of the hexahedra");
            }
            std::vector<std::int64_t> node_tags;
            for (std::int64_t e = 0; e < n; ++e) {
                const auto f = split_blanks(next_line("an element line: tag node ..."));
                if (kind && f.size() != static_cast<std::size_t>(kind->nodes) + 1) {
                    throw Error(here() + ": " + std::to_string(f.size()) + " fields for an element of " +
                                type_text(*type) + ", which needs its tag and " +
                                std::to_string(kind->nodes) + " nodes");
                }
                if (dim < 3 && phys.empty()) continue;  // in no physical group: ignored
                const std::int64_t tag = id(f[0], "element tag");
                node_tags.clear();
                for (std::size_t k = 1; k < f.size(); ++k) node_tags.push_back(id(f[k], "node tag"));
                element(static_cast<int>(dim), tag, node_tags, phys, hex);
            }
            seen += n;
        }
        if (seen != total) {
            throw Error(here() + ": the $Elements header says " + std::to_string(total) +
                        " elements but its blocks hold " + std::to_string(seen));
        }
    }

    void element(int dim, std::int64_t tag, const std::vector<std::int64_t>& nodes,
                 const std::vector<std::int64_t>& phys, std::uint8_t hex) {
        if (dim == 3) {
            raw_.element_id.push_back(tag);
            raw_.element_nodes.insert(raw_.element_nodes.end(), nodes.begin(), nodes.end());
            raw_.element_at.push_back(at());
            raw_.element_type.push_back(hex);
            for (const auto p : phys) {
                const std::string name = group_name(3, p);
                raw_.element_set_at.try_emplace(name, at());
                raw_.element_sets[name].push_back({tag, at()});
            }
            return;
        }
        for (const auto p : phys) {
            const std::string name = group_name(dim, p);
            raw_.node_set_at.try_emplace(name, at());
            auto& set = raw_.node_sets[name];
            for (const auto n : nodes) set.push_back({n, at()});
            if (dim == 2) {
                RawSurface& s = raw_.surfaces[name];
                if (s.quads.empty()) s.at = at();
                s.quads.push_back({{nodes[0], nodes[1], nodes[2], nodes[3]}, at()});
            }
        }
    }
};

}  // namespace

ImportedMesh read_gmsh_msh(const std::filesystem::path& file, const ReadOptions& options) {
    check_length_scale(options.length_scale, file);
    RawMesh raw;
    raw.files.push_back(file);
    MshReader(raw, file).read();
    if (raw.no_elements_hint.empty()) raw.no_elements_hint = "no $Elements block of 8-node hexahedra (type 5)";
    return build_mesh(raw, options.length_scale);
}

}  // namespace crushpad::fe::mesh_io
