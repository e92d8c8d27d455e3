#include "occupant/data_reader.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "core/error.hpp"

namespace crushpad::occupant {

DataReader::DataReader(const std::filesystem::path& file) : file_(file) {
    try {
        root_ = toml::parse_file(file.string());
    } catch (const toml::parse_error& e) {
        std::ostringstream s;
        s << file.string() << ":" << e.source().begin.line << ": TOML syntax error: " << e.description();
        throw Error(s.str());
    }
}

const toml::table& DataReader::table(const std::string& path) const {
    const toml::node* n = root_.at_path(path).node();
    if (!n || !n->is_table()) fail(path, "missing table [" + path + "]");
    return *n->as_table();
}

double DataReader::number(const std::string& path, double min, double max, const std::string& unit, bool open_max) const {
    const toml::node* n = root_.at_path(path).node();
    if (!n) fail(path, "missing key (a number in " + unit + ")");
    std::optional<double> v = n->value<double>();
    if (!v) fail(path, "must be a number in " + unit);
    if (!(*v >= min && (open_max ? *v < max : *v <= max))) {
        std::ostringstream s;
        s << "value " << *v << " is outside the valid range [" << min << ", " << max << (open_max ? ")" : "]") << " "
          << unit;
        fail(path, s.str());
    }
    return *v;
}

std::array<double, 2> DataReader::pair(const std::string& path, double bound, const std::string& unit) const {
    const toml::node* n = root_.at_path(path).node();
    if (!n || !n->is_array() || n->as_array()->size() != 2) fail(path, "must be an array of 2 numbers in " + unit);
    std::array<double, 2> p{};
    for (std::size_t i = 0; i < 2; ++i) {
        std::optional<double> v = n->as_array()->get(i)->value<double>();
        if (!v || !(std::abs(*v) <= bound)) {
            std::ostringstream s;
            s << "component " << i << " must be a number within [-" << bound << ", " << bound << "] " << unit;
            fail(path, s.str());
        }
        p[i] = *v;
    }
    return p;
}

std::vector<double> DataReader::numbers(const std::string& path) const {
    const toml::node* n = root_.at_path(path).node();
    if (!n || !n->is_array()) fail(path, "must be an array of numbers");
    std::vector<double> out;
    for (const auto& e : *n->as_array()) {
        std::optional<double> v = e.value<double>();
        if (!v) fail(path, "must contain only numbers");
        out.push_back(*v);
    }
    return out;
}

std::string DataReader::text(const std::string& path) const {
    const toml::node* n = root_.at_path(path).node();
    if (!n || !n->is_string()) fail(path, "missing key (a string)");
    return std::string(*n->value<std::string>());
}

void DataReader::fail(const std::string& key, const std::string& what) const {
    throw Error(file_.string() + ": key '" + key + "': " + what);
}

}  // namespace crushpad::occupant
