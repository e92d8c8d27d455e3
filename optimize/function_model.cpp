#include "optimize/function_model.hpp"

#include <cmath>
#include <set>

#include "core/error.hpp"
#include "core/parameters.hpp"

namespace crushpad::optimize {

double FunctionModel::Inputs::number(const std::string& key) const {
    const auto it = numbers.find(key);
    if (it == numbers.end()) throw Error("FunctionModel: no numeric parameter '" + key + "'");
    return it->second;
}

const std::string& FunctionModel::Inputs::choice(const std::string& key) const {
    const auto it = choices.find(key);
    if (it == choices.end()) throw Error("FunctionModel: no categorical parameter '" + key + "'");
    return it->second;
}

FunctionModel::Parameter FunctionModel::number(std::string key, double lower, double upper, double base, bool log, std::string doc) {
    return {.key = std::move(key), .lower = lower, .upper = upper, .base = base, .log = log, .choices = {}, .doc = std::move(doc)};
}

FunctionModel::Parameter FunctionModel::choice(std::string key, std::vector<std::string> choices, std::string doc) {
    return {.key = std::move(key), .choices = std::move(choices), .doc = std::move(doc)};
}

FunctionModel::FunctionModel(std::string label, std::vector<Parameter> parameters, std::vector<core::ResponseInfo> responses,
                             Function function, Derivatives derivatives)
    : label_(std::move(label)), parameters_(std::move(parameters)), responses_(std::move(responses)),
      function_(std::move(function)), derivatives_(std::move(derivatives)) {
    if (!function_) throw Error("FunctionModel '" + label_ + "': no function given");
    std::set<std::string> keys, names;
    for (const Parameter& p : parameters_) {
        if (p.key.empty() || !keys.insert(p.key).second)
            throw Error("FunctionModel '" + label_ + "': empty or repeated parameter key '" + p.key + "'");
        if (!p.choices.empty()) {
            if (p.base < 0 || p.base >= static_cast<double>(p.choices.size()))
                throw Error("FunctionModel '" + label_ + "': parameter '" + p.key + "' base choice index out of range");
            continue;
        }
        if (!(p.lower < p.upper) || !(p.base >= p.lower && p.base <= p.upper) || (p.log && !(p.lower > 0.0)))
            throw Error("FunctionModel '" + label_ + "': parameter '" + p.key + "' needs lower < upper, a base inside them and, on a log scale, lower > 0");
    }
    for (const core::ResponseInfo& r : responses_)
        if (r.name.empty() || !names.insert(r.name).second)
            throw Error("FunctionModel '" + label_ + "': empty or repeated response '" + r.name + "'");
}

core::ModelOutput FunctionModel::outputs(std::map<std::string, double> scalars) {
    core::ModelOutput out;
    out.scalars = std::move(scalars);
    return out;
}

core::ParameterInfo FunctionModel::parameter(const std::string& key) const {
    std::vector<std::string> known;
    for (const Parameter& p : parameters_) {
        if (p.key == key && p.choices.empty()) return core::number_in_range(p.key, p.doc, p.lower, p.upper, p.log);
        if (p.key == key) {
            core::ParameterInfo info;
            info.path = p.key;
            info.doc = p.doc;
            info.type = core::ValueType::String;
            info.choices = p.choices;
            return info;
        }
        known.push_back(p.key);
    }
    throw core::ParameterError(key, "unknown parameter of '" + label_ + "'" + core::did_you_mean(key, known) +
                                        " (parameters: " + core::name_list(known) + ")");
}

std::vector<std::pair<std::string, core::ParameterInfo>> FunctionModel::parameters() const {
    std::vector<std::pair<std::string, core::ParameterInfo>> out;
    for (const Parameter& p : parameters_)
        if (p.choices.empty()) out.emplace_back(p.key, parameter(p.key));
    return out;
}

double FunctionModel::base_value(const std::string& key) const {
    for (const Parameter& p : parameters_)
        if (p.key == key) return p.base;
    parameter(key);  // throws naming it
    return 0.0;
}

FunctionModel::Inputs FunctionModel::inputs(const core::ParameterPoint& point) const {
    Inputs in;
    for (const Parameter& p : parameters_) {
        if (p.choices.empty()) in.numbers[p.key] = p.base;
        else in.choices[p.key] = p.choices[static_cast<std::size_t>(p.base)];
    }
    for (const auto& [key, value] : point.numbers) {
        const core::ParameterInfo info = parameter(key);
        if (!info.numeric()) throw core::ParameterError(key, "takes one of: " + info.valid_text() + ", not a number");
        if (const std::string problem = info.value_problem(value); !problem.empty()) throw core::ParameterError(key, problem);
        in.numbers[key] = value;
    }
    for (const auto& [key, choice] : point.choices) {
        const core::ParameterInfo info = parameter(key);
        if (info.numeric()) throw core::ParameterError(key, "takes a number, not the choice '" + choice + "'");
        if (const std::string problem = info.choice_problem(choice); !problem.empty()) throw core::ParameterError(key, problem);
        for (const std::string& c : info.choices)
            if (core::canonical_choice(c) == core::canonical_choice(choice)) in.choices[key] = c;
    }
    return in;
}

void FunctionModel::check(const core::ParameterPoint& point) const { inputs(point); }

core::ModelOutput FunctionModel::evaluate(const core::ParameterPoint& point) const { return function_(inputs(point)); }

std::vector<std::string> FunctionModel::differentiable_parameters() const {
    std::vector<std::string> keys;
    if (derivatives_)
        for (const Parameter& p : parameters_)
            if (p.choices.empty()) keys.push_back(p.key);
    return keys;
}

core::ModelOutput FunctionModel::evaluate_with_derivatives(const core::ParameterPoint& point, const std::vector<std::string>& wrt) const {
    if (!derivatives_) return Model::evaluate_with_derivatives(point, wrt);
    const Inputs in = inputs(point);
    for (const std::string& k : wrt)
        if (!parameter(k).numeric()) throw core::ParameterError(k, "a categorical parameter has no derivative");
    core::ModelOutput out = function_(in);
    out.wrt = wrt;
    out.scalar_derivatives = derivatives_(in, wrt);
    for (const auto& [name, d] : out.scalar_derivatives)
        if (d.size() != wrt.size())
            throw Error("FunctionModel '" + label_ + "': the derivatives of '" + name + "' have " + std::to_string(d.size()) +
                        " entries for " + std::to_string(wrt.size()) + " parameters");
    return out;
}

}  // namespace crushpad::optimize
