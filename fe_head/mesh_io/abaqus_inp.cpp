#include "fe_head/mesh_io/abaqus_inp.hpp"

#include <fstream>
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

constexpr int max_include_depth = 16;
constexpr std::int64_t max_generated = 100'000'000;

struct Keyword {
    std::string name;  // upper case, blanks collapsed: "SOLID SECTION"
    std::vector<std::pair<std::string, std::string>> params;  // KEY (upper, no blanks), value

    const std::string* get(const std::string& key) const {
        for (const auto& [k, v] : params)
            if (k == key) return &v;
        return nullptr;
    }
};

std::string collapse_blanks(std::string_view s) {
    std::string out;
    for (const auto word : split_blanks(s)) {
        if (!out.empty()) out += ' ';
        out += word;
    }
    return out;
}

Keyword parse_keyword(std::string_view line) {
    const auto fields = split(line.substr(1), ',');
    Keyword k;
    k.name = upper(collapse_blanks(fields.front()));
    for (std::size_t i = 1; i < fields.size(); ++i) {
        if (fields[i].empty()) continue;
        const std::size_t eq = fields[i].find('=');
        std::string key = upper(collapse_blanks(fields[i].substr(0, eq)));
        std::string value;
        if (eq != std::string_view::npos) {
            std::string_view v = trim(fields[i].substr(eq + 1));
            if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
            value = std::string(v);
        }
        k.params.emplace_back(std::move(key), std::move(value));
    }
    return k;
}

enum class Block { Skip, Node, Element, NodeSet, ElementSet, Surface };

class InpReader {
public:
    explicit InpReader(RawMesh& raw) : raw_(raw) {}

    void read(std::int32_t file_index, int depth) {
        const fs::path file = raw_.files[static_cast<std::size_t>(file_index)];
        std::ifstream in(file);
        if (!in) throw Error("cannot open mesh file " + file.string());
        std::string text;
        for (std::int64_t number = 1; std::getline(in, text); ++number) {
            const Location at{file_index, number};
            if (text.find('\0') != std::string::npos) {
                throw Error(raw_.where(at) + ": the line holds a NUL byte: " + file.string() +
                            " is not a text file (an Abaqus/CalculiX deck is plain text)");
            }
            const std::string_view line = trim(text);
            if (line.empty() || line.starts_with("**")) continue;
            if (line.front() != '*') {
                data(line, at);
                continue;
            }
            // A keyword line ending in a comma continues on the next line.
            std::string keyword_line(line);
            while (keyword_line.back() == ',' && std::getline(in, text)) {
                ++number;
                keyword_line += trim(text);
            }
            keyword(parse_keyword(keyword_line), at, depth);
        }
        if (in.bad()) throw Error("error while reading " + file.string());
    }

    void finish() {
        if (!pending_.empty()) {
            throw Error(raw_.where(pending_at_) + ": the file ends inside element " +
                        std::to_string(pending_.front()) + ", which lists " +
                        std::to_string(pending_.size() - 1) + " of its 8 nodes (a truncated file?)");
        }
    }

private:
    RawMesh& raw_;
    Block block_ = Block::Skip;
    std::string set_;        // NSET=/ELSET= of *NODE/*ELEMENT, the set of *NSET/*ELSET, the surface
    bool generate_ = false;
    bool node_surface_ = false;
    std::uint8_t type_ = 0;
    std::string type_name_;
    std::vector<std::int64_t> pending_;  // id and nodes of an element continued on the next line
    Location pending_at_;

    [[noreturn]] void refuse(Location at, const std::string& what) const {
        throw Error(raw_.where(at) + ": " + what);
    }

    std::string required(const Keyword& k, const std::string& key, Location at) const {
        const std::string* v = k.get(key);
        if (!v || v->empty()) refuse(at, "*" + k.name + " needs the parameter " + key + "=");
        return *v;
    }

    void refuse_parameter(const Keyword& k, const std::string& key, Location at, const std::string& why) const {
        if (k.get(key)) refuse(at, "*" + k.name + ", " + key + "= is not supported: " + why);
    }

    void keyword(const Keyword& k, Location at, int depth) {
        // An include is textual: the included lines continue the current keyword's data.
        if (k.name == "INCLUDE") return include(required(k, "INPUT", at), at, depth);
        if (!pending_.empty()) {
            refuse(pending_at_, "element " + std::to_string(pending_.front()) + " lists " +
                                    std::to_string(pending_.size() - 1) + " of its 8 nodes and ends "
                                    "with a comma, but the next line is the keyword *" + k.name);
        }
        set_.clear();
        generate_ = false;
        if (k.name == "NODE") {
            refuse_parameter(k, "SYSTEM", at, "give the nodes in Cartesian coordinates");
            refuse_parameter(k, "INPUT", at, "put the nodes in the deck or in an *INCLUDE file");
            if (const auto* s = k.get("NSET")) set_ = define(raw_.node_sets, raw_.node_set_at, *s, at);
            block_ = Block::Node;
        } else if (k.name == "ELEMENT") {
            refuse_parameter(k, "INPUT", at, "put the elements in the deck or in an *INCLUDE file");
            type_name_ = upper(required(k, "TYPE", at));
            if (type_name_ != "C3D8" && type_name_ != "C3D8R") {
                refuse(at, "*ELEMENT TYPE=" + type_name_ + " is not supported: crushpad reads 8-node "
                           "hexahedra only (supported types: C3D8, C3D8R); mesh the part with "
                           "hexahedra or leave these elements out of the deck");
            }
            type_ = raw_.type_index(type_name_);
            if (const auto* s = k.get("ELSET")) set_ = define(raw_.element_sets, raw_.element_set_at, *s, at);
            block_ = Block::Element;
        } else if (k.name == "NSET" || k.name == "ELSET") {
            const bool nodes = k.name == "NSET";
            refuse_parameter(k, "INSTANCE", at, "parts and assemblies are not supported (write the deck flat)");
            if (nodes) refuse_parameter(k, "ELSET", at, "list the nodes, or use the element set itself");
            set_ = nodes ? define(raw_.node_sets, raw_.node_set_at, required(k, "NSET", at), at)
                         : define(raw_.element_sets, raw_.element_set_at, required(k, "ELSET", at), at);
            generate_ = k.get("GENERATE") != nullptr;
            block_ = nodes ? Block::NodeSet : Block::ElementSet;
        } else if (k.name == "SURFACE") {
            const std::string* type = k.get("TYPE");
            const std::string t = type ? upper(*type) : "ELEMENT";
            if (t != "ELEMENT" && t != "NODE") {
                refuse(at, "*SURFACE TYPE=" + t + " is not supported (supported: TYPE=ELEMENT with "
                           "faces S1..S6, TYPE=NODE)");
            }
            node_surface_ = t == "NODE";
            set_ = upper(required(k, "NAME", at));
            auto [it, fresh] = raw_.surfaces.try_emplace(set_);
            if (fresh) it->second.at = at;
            block_ = Block::Surface;
        } else if (k.name == "PART" || k.name == "END PART" || k.name == "ASSEMBLY" ||
                   k.name == "END ASSEMBLY" || k.name == "INSTANCE" || k.name == "END INSTANCE") {
            refuse(at, "*" + k.name + ": parts and assemblies are not supported; write the deck "
                       "flat, as CalculiX decks are (in Abaqus/CAE tick \"Do not use parts and "
                       "assemblies in input files\" in the model's attributes)");
        } else if (k.name == "NGEN" || k.name == "NFILL" || k.name == "NCOPY" || k.name == "NMAP" ||
                   k.name == "ELGEN" || k.name == "ELCOPY" || k.name == "SYSTEM") {
            refuse(at, "*" + k.name + " generates or moves nodes or elements, which crushpad does not "
                       "do; write the nodes and elements out (most pre-processors do)");
        } else {
            raw_.ignore("*" + k.name);
            block_ = Block::Skip;
        }
    }

    std::string define(std::map<std::string, std::vector<Member>>& sets,
                       std::map<std::string, Location>& where, const std::string& name, Location at) {
        const std::string n = upper(name);
        sets.try_emplace(n);
        where.try_emplace(n, at);
        return n;
    }

    void include(const std::string& input, Location at, int depth) {
        const fs::path& from = raw_.files[static_cast<std::size_t>(at.file)];
        fs::path file = input;
        if (file.is_relative()) file = from.parent_path() / file;
        if (depth + 1 > max_include_depth)
            refuse(at, "*INCLUDE nests deeper than " + std::to_string(max_include_depth) + " files (an include loop?)");
        std::error_code ec;
        if (!fs::is_regular_file(file, ec)) {
            refuse(at, "*INCLUDE, INPUT=" + input + ": no such file " + file.string() +
                       " (a relative INPUT is taken from the directory of the including file)");
        }
        raw_.files.push_back(file);
        read(static_cast<std::int32_t>(raw_.files.size() - 1), depth + 1);
    }

    // Data fields of a line, the trailing empty one (a line ending in ',') dropped and reported.
    std::vector<std::string_view> fields(std::string_view line, Location at, bool& continued) const {
        auto f = split(line, ',');
        continued = f.size() > 1 && f.back().empty();
        if (continued) f.pop_back();
        for (const auto& field : f)
            if (field.empty()) refuse(at, "an empty field between two commas");
        return f;
    }

    void data(std::string_view line, Location at) {
        if (block_ == Block::Skip) return;
        bool continued = false;
        const auto f = fields(line, at, continued);
        switch (block_) {
            case Block::Skip: return;
            case Block::Node: return node(f, at);
            case Block::Element: return element(f, continued, at);
            case Block::NodeSet: return set_members(f, at, true);
            case Block::ElementSet: return set_members(f, at, false);
            case Block::Surface: return surface(f, at);
        }
    }

    std::int64_t id(std::string_view text, Location at, const char* what) const {
        if (const auto v = to_id(text)) return *v;  // the messages are built only on failure
        return parse_id(text, raw_.where(at), what);
    }

    void node(const std::vector<std::string_view>& f, Location at) {
        const std::int64_t id = this->id(f.front(), at, "node id");
        if (f.size() != 4) {
            refuse(at, "node " + std::to_string(id) + " has " + std::to_string(f.size() - 1) +
                           " coordinates; a *NODE line is: id, x, y, z");
        }
        raw_.node_id.push_back(id);
        const char* axis[3] = {"x", "y", "z"};
        for (int i = 0; i < 3; ++i) {
            const std::string_view text = f[static_cast<std::size_t>(i) + 1];
            const auto v = to_real(text);
            raw_.coordinates.push_back(
                v ? *v : parse_real(text, raw_.where(at), std::string(axis[i]) + " coordinate of node " + std::to_string(id)));
        }
        raw_.node_at.push_back(at);
        if (!set_.empty()) raw_.node_sets[set_].push_back({id, at});
    }

    void element(const std::vector<std::string_view>& f, bool continued, Location at) {
        if (pending_.empty()) pending_at_ = at;
        for (const auto& field : f) pending_.push_back(id(field, at, pending_.empty() ? "element id" : "node id"));
        const std::size_t n = pending_.size();
        if (n > 9) {
            refuse(at, "element " + std::to_string(pending_.front()) + " lists " + std::to_string(n - 1) +
                           " nodes; a " + type_name_ + " has 8");
        }
        if (n < 9 && continued) return;  // the node list goes on on the next line
        if (n < 9) {
            refuse(at, "element " + std::to_string(pending_.front()) + " lists " + std::to_string(n - 1) +
                           " nodes; a " + type_name_ + " has 8 (a list continued on the next line "
                           "ends with a comma)");
        }
        raw_.element_id.push_back(pending_.front());
        raw_.element_nodes.insert(raw_.element_nodes.end(), pending_.begin() + 1, pending_.end());
        raw_.element_at.push_back(pending_at_);
        raw_.element_type.push_back(type_);
        if (!set_.empty()) raw_.element_sets[set_].push_back({pending_.front(), pending_at_});
        pending_.clear();
    }

    // Members of a set by id or by the name of a set defined above.
    std::vector<Member> members(std::string_view field, Location at, bool nodes) const {
        if (to_integer(field)) {
            return {{parse_id(field, raw_.where(at), nodes ? "node id" : "element id"), at}};
        }
        const auto& sets = nodes ? raw_.node_sets : raw_.element_sets;
        const std::string name = upper(field);
        const auto it = sets.find(name);
        if (it == sets.end()) {
            refuse(at, "\"" + std::string(field) + "\" is neither " + (nodes ? "a node" : "an element") +
                           " id nor the name of " + (nodes ? "a node" : "an element") +
                           " set defined above (*" + (nodes ? "NSET" : "ELSET") + " before its use)");
        }
        return it->second;
    }

    void set_members(const std::vector<std::string_view>& f, Location at, bool nodes) {
        auto& set = (nodes ? raw_.node_sets : raw_.element_sets)[set_];
        if (!generate_) {
            for (const auto& field : f) {
                const auto m = members(field, at, nodes);  // a copy: the set may name itself
                set.insert(set.end(), m.begin(), m.end());
            }
            return;
        }
        const std::string here = raw_.where(at);
        if (f.size() < 2 || f.size() > 3)
            refuse(at, "a GENERATE line is: first, last[, increment]");
        const std::int64_t first = parse_id(f[0], here, "first id");
        const std::int64_t last = parse_id(f[1], here, "last id");
        const std::int64_t step = f.size() == 3 ? parse_id(f[2], here, "increment") : 1;
        if (last < first) {
            refuse(at, "GENERATE from " + std::to_string(first) + " to " + std::to_string(last) +
                           ": the last id must not be below the first");
        }
        if ((last - first) / step + 1 > max_generated)
            refuse(at, "GENERATE names more than " + std::to_string(max_generated) + " ids");
        for (std::int64_t id = first; id <= last; id += step) set.push_back({id, at});
    }

    void surface(const std::vector<std::string_view>& f, Location at) {
        RawSurface& s = raw_.surfaces[set_];
        if (node_surface_) {
            if (f.size() > 2) refuse(at, "a TYPE=NODE surface line is: node set or node id[, weight]");
            for (const auto& m : members(f[0], at, true)) s.nodes.push_back(m);
            return;
        }
        if (f.size() != 2) {
            refuse(at, "a TYPE=ELEMENT surface line is: element set or element id, face (S1..S6)");
        }
        const std::string label = upper(f[1]);
        if (label.size() != 2 || label[0] != 'S' || label[1] < '1' || label[1] > '6') {
            refuse(at, "face \"" + std::string(f[1]) + "\" of surface \"" + set_ +
                           "\": the faces of a C3D8 are S1..S6");
        }
        const int face = label[1] - '1';
        if (!to_integer(f[0]) && raw_.element_sets.find(upper(f[0])) == raw_.element_sets.end()) {
            refuse(at, "surface \"" + set_ + "\" names the element set \"" + std::string(f[0]) +
                           "\", which is not defined above (*ELSET before the *SURFACE)");
        }
        for (const auto& m : members(f[0], at, false)) s.element_faces.push_back({m.id, face, at});
    }
};

}  // namespace

ImportedMesh read_abaqus_inp(const std::filesystem::path& file, const ReadOptions& options) {
    check_length_scale(options.length_scale, file);
    RawMesh raw;
    raw.files.push_back(file);
    InpReader reader(raw);
    reader.read(0, 0);
    reader.finish();
    raw.no_elements_hint = "no *ELEMENT, TYPE=C3D8 or C3D8R";
    return build_mesh(raw, options.length_scale);
}

}  // namespace crushpad::fe::mesh_io
