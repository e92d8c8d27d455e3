#include "doe/factor.hpp"

#include <cmath>
#include <set>

#include "core/error.hpp"

namespace crushpad::doe {

namespace {
std::string describe(const Factor& f) { return "factor '" + f.name + "'"; }
}  // namespace

namespace {

// Every factor is made here, then validated.
Factor made(std::string name, std::string unit, FactorKind kind, double lo, double hi, Scale scale = Scale::Linear,
            std::vector<std::string> choices = {}) {
    Factor f{.name = std::move(name), .unit = std::move(unit), .kind = kind, .lo = lo, .hi = hi, .scale = scale,
             .choices = std::move(choices)};
    f.validate();
    return f;
}

}  // namespace

Factor Factor::continuous(std::string name, double lo, double hi, std::string unit, Scale scale) {
    return made(std::move(name), std::move(unit), FactorKind::Continuous, lo, hi, scale);
}

Factor Factor::log_scaled(std::string name, double lo, double hi, std::string unit) {
    return continuous(std::move(name), lo, hi, std::move(unit), Scale::Log);
}

Factor Factor::integer(std::string name, int lo, int hi, std::string unit) {
    return made(std::move(name), std::move(unit), FactorKind::Integer, lo, hi);
}

Factor Factor::categorical(std::string name, std::vector<std::string> choices) {
    const double hi = static_cast<double>(choices.size()) - 1.0;
    return made(std::move(name), "", FactorKind::Categorical, 0.0, hi, Scale::Linear, std::move(choices));
}

int Factor::count() const {
    switch (kind) {
        case FactorKind::Integer: return static_cast<int>(hi - lo) + 1;
        case FactorKind::Categorical: return static_cast<int>(choices.size());
        case FactorKind::Continuous: break;
    }
    return 0;
}

int Factor::index(double u) const {
    if (kind == FactorKind::Continuous)
        throw Error(describe(*this) + " is continuous: it has no index");
    if (!(u >= 0.0 && u <= 1.0))
        throw Error(describe(*this) + ": unit coordinate " + std::to_string(u) +
                    " is outside [0, 1] (an integer or categorical factor cannot be extrapolated;"
                    " use a face-centred or inscribed design)");
    const int k = count();
    return std::min(static_cast<int>(std::floor(u * k)), k - 1);
}

double Factor::value(double u) const {
    switch (kind) {
        case FactorKind::Continuous:
            if (scale == Scale::Log) return lo * std::pow(hi / lo, u);
            return lo + u * (hi - lo);
        case FactorKind::Integer: return lo + index(u);
        case FactorKind::Categorical:
            throw Error(describe(*this) + " is categorical: ask for its choice, not a value");
    }
    return 0.0;
}

double Factor::unit_of(double v) const {
    const bool inside = v >= lo && v <= hi;
    if (!inside)
        throw Error(describe(*this) + ": value " + std::to_string(v) + " is outside its bounds [" +
                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
    if (kind == FactorKind::Continuous) {
        if (scale == Scale::Log) return std::log(v / lo) / std::log(hi / lo);
        return (v - lo) / (hi - lo);
    }
    if (v != std::floor(v))
        throw Error(describe(*this) + ": value " + std::to_string(v) +
                    " is not a whole number (integer value or categorical choice index)");
    return (v - lo + 0.5) / count();
}

void Factor::validate() const {
    if (name.empty()) throw Error("a factor needs a non-empty name");
    if (name.find_first_of(",\"\n()#") != std::string::npos)
        throw Error(describe(*this) + ": the name must not contain ',', '\"', '(', ')', '#' or a "
                    "line break (it becomes a column of cases.csv)");
    switch (kind) {
        case FactorKind::Continuous:
            if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
                throw Error(describe(*this) + ": bounds [" + std::to_string(lo) + ", " +
                            std::to_string(hi) + "] must be finite with lo < hi");
            if (scale == Scale::Log && !(lo > 0.0))
                throw Error(describe(*this) + ": a log-scaled factor needs lo > 0 (lo = " +
                            std::to_string(lo) + ")");
            break;
        case FactorKind::Integer:
            if (lo != std::floor(lo) || hi != std::floor(hi) || !(lo <= hi))
                throw Error(describe(*this) + ": integer bounds must be whole numbers with lo <= hi");
            break;
        case FactorKind::Categorical: {
            if (choices.empty()) throw Error(describe(*this) + ": a categorical factor needs choices");
            std::set<std::string> seen;
            for (const auto& c : choices) {
                if (c.empty() || !seen.insert(c).second)
                    throw Error(describe(*this) + ": choices must be non-empty and distinct ('" + c +
                                "')");
                if (c.find_first_of(",\"\n") != std::string::npos)
                    throw Error(describe(*this) + ": choice '" + c +
                                "' must not contain ',', '\"' or a line break");
            }
            break;
        }
    }
}

void validate_factors(const std::vector<Factor>& factors) {
    if (factors.empty()) throw Error("a design needs at least one factor");
    std::set<std::string> names;
    for (const auto& f : factors) {
        f.validate();
        if (!names.insert(f.name).second)
            throw Error("factor name '" + f.name + "' is used twice; factor names must be unique");
    }
}

}  // namespace crushpad::doe
