#include "studies/runner/model_template.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "core/error.hpp"
#include "studies/runner/kinds.hpp"
#include "studies/runner/toml_validator.hpp"

namespace crushpad::studies {

struct ModelTemplate::Document {
    toml::table table;
};

namespace {

// "padding.layers[2].E" -> head "padding.layers", item 2 (1-based), rest "E"; no '[': item 0.
struct PathSplit {
    std::string head;
    std::size_t item = 0;
    std::string rest;
};

PathSplit split_path(const std::string& path) {
    PathSplit s;
    const std::size_t open = path.find('[');
    if (open == std::string::npos) {
        s.head = path;
        return s;
    }
    const std::size_t close = path.find(']', open);
    if (close == std::string::npos || close + 1 >= path.size() || path[close + 1] != '.')
        throw Error("'" + path + "': an item of a table array is written name[N].key, e.g. padding.layers[1].E");
    s.head = path.substr(0, open);
    const std::string number = path.substr(open + 1, close - open - 1);
    char* end = nullptr;
    const long n = std::strtol(number.c_str(), &end, 10);
    if (number.empty() || *end != '\0' || n < 1)
        throw Error("'" + path + "': the item number in [" + number + "] must be 1 or more (items are numbered from 1)");
    s.item = static_cast<std::size_t>(n);
    s.rest = path.substr(close + 2);
    return s;
}

std::vector<std::string> key_names(const Schema& schema, const std::string& prefix) {
    std::vector<std::string> names;
    for (const KeySpec& k : schema.keys()) names.push_back(prefix + k.path);
    return names;
}

const KeySpec& find_key(const Schema& schema, const std::string& path, const std::string& shown_prefix) {
    const PathSplit s = split_path(path);
    const KeySpec* k = schema.find(s.head);
    if (k == nullptr) {
        const std::string near = nearest(shown_prefix + s.head, key_names(schema, shown_prefix));
        throw Error("'" + shown_prefix + path + "' is not a key of the model" +
                    (near.empty() ? std::string() : "; did you mean '" + near + "'?"));
    }
    if (s.item == 0) return *k;
    if (k->type != ValueType::Tables)
        throw Error("'" + shown_prefix + s.head + "' is not a table array; only [[...]] sections take [N]");
    return find_key(*k->item_schema, s.rest, shown_prefix + s.head + "[" + std::to_string(s.item) + "].");
}

// The table of the file that holds the key, created when the file leaves it out; nullptr when an
// array item is missing.
toml::table* holder(toml::table& doc, const std::string& path, std::string& leaf) {
    toml::table* t = &doc;
    std::string rest = path;
    while (true) {
        const std::size_t dot = rest.find('.');
        const std::size_t open = rest.find('[');
        if (dot == std::string::npos && open == std::string::npos) {
            leaf = rest;
            return t;
        }
        if (open != std::string::npos && (dot == std::string::npos || open < dot)) {
            const std::string name = rest.substr(0, open);
            const std::size_t close = rest.find(']', open);
            const std::size_t item = std::stoul(rest.substr(open + 1, close - open - 1));
            toml::array* a = (*t)[name].as_array();
            if (a == nullptr || item > a->size()) return nullptr;
            t = (*a)[item - 1].as_table();
            if (t == nullptr) return nullptr;
            rest = rest.substr(close + 2);
        } else {
            const std::string name = rest.substr(0, dot);
            if (!(*t)[name].is_table()) t->insert_or_assign(name, toml::table{});
            t = (*t)[name].as_table();
            rest = rest.substr(dot + 1);
        }
    }
}

std::string join_lines(const std::vector<std::string>& lines) {
    std::string out;
    for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
    return out;
}

}  // namespace

ModelTemplate::ModelTemplate(const std::filesystem::path& file)
    : file_(file), base_(load_study(file)), doc_(std::make_unique<Document>()) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    doc_->table = parse_toml(text.str(), file.string());
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
    for (unsigned char c : text.str()) {
        h ^= c;
        h *= 1099511628211ull;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    fingerprint_ = hex;
}

void check_model_fingerprints(const std::filesystem::path& file,
                              const std::vector<std::pair<std::string, std::string>>& name_and_fingerprint) {
    std::string expected;
    for (const auto& [name, print] : name_and_fingerprint) expected += name + " " + print + "\n";
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        std::filesystem::create_directories(file.parent_path());
        std::ofstream out(file, std::ios::binary);
        out << expected;
        if (!out) throw Error(file.string() + ": cannot write the model fingerprints");
        return;
    }
    std::ostringstream stored;
    stored << in.rdbuf();
    if (stored.str() == expected) return;
    throw Error(file.parent_path().string() + " holds results of another version of the model(s): stored\n" + stored.str() +
                "now\n" + expected + "delete that directory to recompute, or run with --out DIR");
}

ModelTemplate::~ModelTemplate() = default;
ModelTemplate::ModelTemplate(ModelTemplate&&) noexcept = default;

ModelKey ModelTemplate::key(const std::string& path) const {
    const KeySpec& k = find_key(*base_.schema, path, "");
    if (k.type != ValueType::Number && k.type != ValueType::Integer && k.type != ValueType::Quantity)
        throw Error("'" + path + "' is " + type_name(k.type) +
                    "; a case can set only a number, an integer or a quantity (E, yield_stress, thickness, "
                    "element_size, velocity, mass...)");
    const PathSplit s = split_path(path);
    if (s.item > 0) {
        const auto& items = base_.values.tables(s.head);
        if (s.item > items.size())
            throw Error("'" + path + "': the model " + file_.string() + " has " + std::to_string(items.size()) +
                        " [[" + s.head + "]] section(s)");
    }
    return {path, k.dimension, k.type == ValueType::Integer, k.doc};
}

double ModelTemplate::base_value(const ModelKey& key) const {
    const Values* v = &base_.values;
    std::string path = key.path;
    while (true) {
        const PathSplit s = split_path(path);
        if (s.item == 0) break;
        v = &v->tables(s.head)[s.item - 1];
        path = s.rest;
    }
    if (!v->has(path))
        throw Error("'" + key.path + "': the model " + file_.string() + " does not give it and it has no default");
    return key.integer ? static_cast<double>(v->integer(path)) : v->number(path);
}

StudyFile ModelTemplate::with(const std::vector<std::pair<ModelKey, double>>& values, const std::string& label) const {
    toml::table doc = doc_->table;
    for (const auto& [key, value] : values) {
        std::string leaf;
        toml::table* t = holder(doc, key.path, leaf);
        if (t == nullptr) throw Error("'" + key.path + "': no such item in " + file_.string());
        if (key.integer) {
            t->insert_or_assign(leaf, static_cast<std::int64_t>(std::llround(value)));
        } else if (key.dimension != core::Dimension::Dimensionless) {
            char text[64];
            std::snprintf(text, sizeof text, "%.17g %s", value, std::string(core::si_unit(key.dimension)).c_str());
            t->insert_or_assign(leaf, std::string(text));
        } else {
            t->insert_or_assign(leaf, value);
        }
    }
    std::vector<std::string> errors;
    Values v = validate_document(doc, *base_.schema, label, false, errors);
    if (!errors.empty()) throw Error(join_lines(errors));
    StudyFile study;
    study.file = label;
    study.kind = base_.kind;
    study.schema = base_.schema;
    study.name = base_.name;
    study.description = base_.description;
    study.values = std::move(v);
    if (study.kind->check) study.kind->check(study);
    return study;
}

}  // namespace crushpad::studies
