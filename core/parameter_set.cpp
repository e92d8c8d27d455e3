#include "core/parameter_set.hpp"

#include "core/error.hpp"
#include "core/units.hpp"

namespace crushpad::core {

ParameterInfo named_parameter(std::string name, double min, double max, std::string_view unit, std::string doc) {
    ParameterInfo info;
    info.path = std::move(name);
    info.doc = std::move(doc);
    if (unit.empty()) {
        info.type = ValueType::Number;
    } else {
        const std::optional<Dimension> d = unit_dimension(unit);
        if (!d) throw Error("parameter '" + info.path + "': the unit \"" + std::string(unit) + "\" has no known dimension");
        info.type = ValueType::Quantity;
        info.dimension = *d;
    }
    info.at_least(min).at_most(max);
    return info;
}

void ParameterSet::add(ParameterInfo info, double value) {
    if (by_name_.count(info.path)) throw Error("parameter '" + info.path + "' declared twice");
    if (const std::string p = info.value_problem(value); !p.empty())
        throw Error("parameter '" + info.path + "': its default " + p);
    by_name_[info.path] = entries_.size();
    entries_.push_back({std::move(info), value});
}

void ParameterSet::add(std::string name, double value, double min, double max, std::string_view unit, std::string doc) {
    add(named_parameter(std::move(name), min, max, unit, std::move(doc)), value);
}

std::size_t ParameterSet::index(const std::string& name) const {
    const auto it = by_name_.find(name);
    if (it != by_name_.end()) return it->second;
    // List the parameters of the same element (the part before the dot), or the elements.
    const std::string element = name.substr(0, name.find('.'));
    std::string same, elements;
    std::vector<std::string> names;
    for (const NamedParameter& p : entries_) {
        names.push_back(p.info.path);
        if (p.info.path.rfind(element + ".", 0) == 0) same += (same.empty() ? "" : ", ") + p.info.path;
        const std::string e = p.info.path.substr(0, p.info.path.find('.'));
        if (("," + elements + ",").find("," + e + ",") == std::string::npos && (", " + elements + ",").find(", " + e + ",") == std::string::npos)
            elements += (elements.empty() ? "" : ", ") + e;
    }
    throw ParameterError(name, "unknown model parameter" + did_you_mean(name, names) +
                                   (same.empty() ? "; known elements: " + elements : "; parameters of '" + element + "': " + same));
}

bool ParameterSet::contains(const std::string& name) const { return by_name_.count(name) > 0; }

void ParameterSet::set(const std::string& name, double value) {
    NamedParameter& p = entries_[index(name)];
    if (const std::string problem = p.info.value_problem(value); !problem.empty())
        throw ParameterError(name, problem + " (" + p.info.doc + ")");
    p.value = value;
}

void ParameterSet::set(const std::map<std::string, double>& values) {
    for (const auto& [name, value] : values) set(name, value);
}

double ParameterSet::get(const std::string& name) const { return entries_[index(name)].value; }

std::vector<double> ParameterSet::values() const {
    std::vector<double> v;
    v.reserve(entries_.size());
    for (const NamedParameter& p : entries_) v.push_back(p.value);
    return v;
}

}  // namespace crushpad::core
