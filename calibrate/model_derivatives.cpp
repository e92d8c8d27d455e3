#include "calibrate/model_derivatives.hpp"

#include <algorithm>
#include <cmath>

#include "core/enum_names.hpp"
#include "core/error.hpp"

namespace crushpad::calibrate {

namespace {

constexpr core::EnumName<DerivativeMethod> derivative_method_texts[] = {
    {DerivativeMethod::Exact, "exact (the model's own derivatives)"},
    {DerivativeMethod::CentralDifference, "central differences"},
    {DerivativeMethod::OneSidedDifference, "one-sided differences (at a bound of its valid range)"}};

}  // namespace

// The table's names are string literals, so their data() ends in a NUL.
const char* derivative_method_text(DerivativeMethod method) {
    return core::enum_name(derivative_method_texts, method, "").data();
}

namespace {

double value_of(const core::ParameterPoint& p, const std::string& key) {
    for (const auto& [k, v] : p.numbers)
        if (k == key) return v;
    throw Error("internal: the point does not set '" + key + "'");
}

core::ParameterPoint with(core::ParameterPoint p, const std::string& key, double value) {
    for (auto& [k, v] : p.numbers)
        if (k == key) v = value;
    return p;
}

bool has_exact(const core::Model& model, const std::string& key) {
    const std::vector<std::string> d = model.differentiable_parameters();
    return std::find(d.begin(), d.end(), key) != d.end();
}

// d/dx by differences of two runs a (at x + ha) and b (at x + hb), ha > hb.
void difference(const core::ModelOutput& base, const core::ModelOutput& a, const core::ModelOutput& b, double h,
                std::size_t j, core::ModelOutput& out, const std::string& key) {
    for (auto& [name, d] : out.scalar_derivatives) {
        const auto ia = a.scalars.find(name), ib = b.scalars.find(name);
        if (ia == a.scalars.end() || ib == b.scalars.end()) continue;
        d[j] = (ia->second - ib->second) / h;
    }
    for (const core::TimeSeries& s : base.histories) {
        const core::TimeSeries& sa = a.history(s.name);
        const core::TimeSeries& sb = b.history(s.name);
        if (sa.size() != s.size() || sb.size() != s.size())
            throw Error("history '" + s.name + "' changes its number of samples when '" + key +
                        "' changes; it cannot be differentiated");
        auto& d = out.history_derivatives[s.name][j];
        for (std::size_t k = 0; k < s.size(); ++k) d[k] = (sa.y[k] - sb.y[k]) / h;
    }
}

}  // namespace

core::ModelOutput run_with_derivatives(const core::Model& model, const core::ParameterPoint& point,
                                       const std::vector<std::string>& wrt, const std::vector<double>& typical,
                                       Derivatives derivatives, double relative_step,
                                       std::vector<DerivativeMethod>& methods) {
    methods.assign(wrt.size(), DerivativeMethod::Exact);
    std::vector<std::string> exact;
    std::vector<std::size_t> exact_index, other;
    for (std::size_t j = 0; j < wrt.size(); ++j) {
        if (derivatives == Derivatives::Auto && has_exact(model, wrt[j])) {
            exact.push_back(wrt[j]);
            exact_index.push_back(j);
        } else {
            other.push_back(j);
        }
    }
    core::ModelOutput run = exact.empty() ? model.evaluate(point) : model.evaluate_with_derivatives(point, exact);

    // Lay the derivatives out in the order of wrt.
    core::ModelOutput out;
    out.scalars = std::move(run.scalars);
    out.histories = std::move(run.histories);
    out.quality = std::move(run.quality);
    out.warnings = std::move(run.warnings);
    out.wrt = wrt;
    // A scalar gets derivatives when the model differentiates it (or when every parameter is
    // differenced): a partial set would be of no use.
    for (const auto& [name, v] : out.scalars) {
        const auto it = run.scalar_derivatives.find(name);
        if (!exact.empty() && it == run.scalar_derivatives.end()) continue;
        auto& d = out.scalar_derivatives[name];
        d.assign(wrt.size(), 0.0);
        if (it != run.scalar_derivatives.end())
            for (std::size_t k = 0; k < exact.size() && k < it->second.size(); ++k) d[exact_index[k]] = it->second[k];
    }
    for (const core::TimeSeries& h : out.histories) {
        auto& d = out.history_derivatives[h.name];
        d.assign(wrt.size(), std::vector<double>(h.size(), 0.0));
        if (exact.empty()) continue;
        const auto it = run.history_derivatives.find(h.name);
        if (it == run.history_derivatives.end())
            throw Error(model.label() + ": the model gives no derivative of history '" + h.name + "'");
        for (std::size_t k = 0; k < exact.size(); ++k) {
            if (it->second.size() != exact.size() || it->second[k].size() != h.size())
                throw Error(model.label() + ": the derivative of history '" + h.name + "' has the wrong size");
            d[exact_index[k]] = it->second[k];
        }
    }

    for (std::size_t j : other) {
        const std::string& key = wrt[j];
        const core::ParameterInfo info = model.parameter(key);
        const double x = value_of(point, key);
        const double h = relative_step * (x != 0.0 ? std::abs(x) : (typical[j] != 0.0 ? std::abs(typical[j]) : 1.0));
        const bool up = info.in_range(x + h), down = info.in_range(x - h);
        if (up && down) {
            const core::ModelOutput plus = model.evaluate(with(point, key, x + h));
            const core::ModelOutput minus = model.evaluate(with(point, key, x - h));
            difference(out, plus, minus, 2.0 * h, j, out, key);
            methods[j] = DerivativeMethod::CentralDifference;
        } else if (up || down) {
            const double s = up ? h : -h;
            const core::ModelOutput step = model.evaluate(with(point, key, x + s));
            if (up)
                difference(out, step, out, h, j, out, key);
            else
                difference(out, out, step, h, j, out, key);
            methods[j] = DerivativeMethod::OneSidedDifference;
        } else {
            throw Error(model.label() + ": '" + key + "' = " + std::to_string(x) +
                        " cannot be stepped by " + std::to_string(h) + " either way within its valid range");
        }
    }
    return out;
}

}  // namespace crushpad::calibrate
