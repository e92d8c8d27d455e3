#include "optimize/surrogate_model.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/parameters.hpp"

namespace crushpad::optimize {

SurrogateModel::SurrogateModel(std::string label, std::vector<Response> responses)
    : label_(std::move(label)), responses_(std::move(responses)) {
    if (responses_.empty()) throw Error("SurrogateModel '" + label_ + "': no surfaces given");
    for (const Response& r : responses_)
        if (!r.surface) throw Error("SurrogateModel '" + label_ + "': response '" + r.name + "' has no surface");
    space_ = responses_.front().surface->space();
    for (const Response& r : responses_) {
        const doe::InputSpace& s = r.surface->space();
        bool same = s.size() == space_.size();
        for (int k = 0; same && k < s.size(); ++k) {
            const auto& a = s.variables[static_cast<std::size_t>(k)];
            const auto& b = space_.variables[static_cast<std::size_t>(k)];
            same = a.name == b.name && a.lo == b.lo && a.hi == b.hi && a.log == b.log;
        }
        if (!same) throw Error("SurrogateModel '" + label_ + "': the surface of '" + r.name + "' has other inputs than the first");
    }
}

core::ParameterInfo SurrogateModel::parameter(const std::string& key) const {
    std::vector<std::string> names;
    for (const doe::InputVariable& v : space_.variables) {
        if (v.name == key) return core::number_in_range(key, "input of the fitted surface (" + v.unit + ")", v.lo, v.hi, v.log);
        names.push_back(v.name);
    }
    throw core::ParameterError(key, "not an input of the surrogate '" + label_ + "'" + core::did_you_mean(key, names) +
                                        " (inputs: " + core::name_list(names) + ")");
}

std::vector<std::pair<std::string, core::ParameterInfo>> SurrogateModel::parameters() const {
    std::vector<std::pair<std::string, core::ParameterInfo>> out;
    for (const doe::InputVariable& v : space_.variables) out.emplace_back(v.name, parameter(v.name));
    return out;
}

double SurrogateModel::base_value(const std::string& key) const {
    const core::ParameterInfo info = parameter(key);
    const double lo = info.lower->value, hi = info.upper->value;
    return info.log_scale ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
}

std::vector<core::ResponseInfo> SurrogateModel::responses() const {
    std::vector<core::ResponseInfo> out;
    for (const Response& r : responses_) out.push_back({r.name, r.unit, r.surface->name() + " of " + r.name, false});
    return out;
}

Eigen::VectorXd SurrogateModel::inputs(const core::ParameterPoint& point) const {
    Eigen::VectorXd x(space_.size());
    for (int k = 0; k < space_.size(); ++k) x(k) = base_value(space_.variables[static_cast<std::size_t>(k)].name);
    for (const auto& [key, value] : point.numbers) {
        const core::ParameterInfo info = parameter(key);
        if (const std::string problem = info.value_problem(value); !problem.empty()) throw core::ParameterError(key, problem);
        for (int k = 0; k < space_.size(); ++k)
            if (space_.variables[static_cast<std::size_t>(k)].name == key) x(k) = value;
    }
    if (!point.choices.empty())
        throw core::ParameterError(point.choices.front().first, "a surrogate has no categorical inputs (fit one per choice)");
    return x;
}

void SurrogateModel::check(const core::ParameterPoint& point) const { inputs(point); }

core::ModelOutput SurrogateModel::evaluate(const core::ParameterPoint& point) const {
    const Eigen::VectorXd x = inputs(point);
    core::ModelOutput out;
    for (const Response& r : responses_) out.scalars[r.name] = r.surface->predict(x);
    return out;
}

std::vector<std::string> SurrogateModel::differentiable_parameters() const {
    std::vector<std::string> keys;
    for (const doe::InputVariable& v : space_.variables) keys.push_back(v.name);
    return keys;
}

core::ModelOutput SurrogateModel::evaluate_with_derivatives(const core::ParameterPoint& point, const std::vector<std::string>& wrt) const {
    const Eigen::VectorXd x = inputs(point);
    std::vector<int> index;
    for (const std::string& k : wrt) {
        parameter(k);
        for (int j = 0; j < space_.size(); ++j)
            if (space_.variables[static_cast<std::size_t>(j)].name == k) index.push_back(j);
    }
    core::ModelOutput out;
    out.wrt = wrt;
    for (const Response& r : responses_) {
        out.scalars[r.name] = r.surface->predict(x);
        const Eigen::VectorXd g = r.surface->gradient(x);
        std::vector<double>& d = out.scalar_derivatives[r.name];
        for (int j : index) d.push_back(g(j));
    }
    return out;
}

}  // namespace crushpad::optimize
