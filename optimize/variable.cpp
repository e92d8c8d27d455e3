#include "optimize/variable.hpp"

#include <cmath>

#include "core/parameters.hpp"

namespace crushpad::optimize {

Variable Variable::continuous(std::string key, double lower, double upper, Scaling scaling) {
    Variable v;
    v.name = key;
    v.key = std::move(key);
    v.kind = VariableKind::Continuous;
    v.lower = lower;
    v.upper = upper;
    v.scaling = scaling;
    return v;
}

Variable Variable::integer(std::string key, int lower, int upper) {
    Variable v = continuous(std::move(key), lower, upper, Scaling::Linear);
    v.kind = VariableKind::Integer;
    return v;
}

Variable Variable::choice(std::string key, std::vector<std::string> labels) {
    Variable v;
    v.name = key;
    v.key = key;
    v.kind = VariableKind::Categorical;
    for (std::string& l : labels) {
        Option o;
        o.settings.choices.emplace_back(key, l);
        o.label = std::move(l);
        v.options.push_back(std::move(o));
    }
    return v;
}

Variable Variable::categorical(std::string name, std::vector<Option> options) {
    Variable v;
    v.name = std::move(name);
    v.kind = VariableKind::Categorical;
    v.options = std::move(options);
    return v;
}

int Variable::count() const {
    switch (kind) {
        case VariableKind::Continuous: return 0;
        case VariableKind::Integer: return static_cast<int>(std::floor(upper) - std::ceil(lower)) + 1;
        case VariableKind::Categorical: return static_cast<int>(options.size());
    }
    return 0;
}

std::string Variable::label(int index) const {
    if (kind == VariableKind::Categorical) return options.at(static_cast<std::size_t>(index)).label;
    return core::shortest_number(std::ceil(lower) + index);
}

}  // namespace crushpad::optimize
