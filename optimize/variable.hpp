#pragma once
// The design variables of a problem. A variable sets a model key (core::ParameterPoint numbers and
// choices) or, for a categorical variable, whatever its chosen option sets:
//   continuous   a number between bounds, searched in the unit coordinate z in [0, 1]:
//                x = lo + z (hi - lo), or on a log scale x = lo (hi/lo)^z (moduli, stresses span
//                decades; Scaling::Auto takes the model's log-scale hint of the key)
//   integer      lo, lo+1, ..., hi: enumerated like a categorical variable (each value is a
//                choice over which the continuous variables are optimised)
//   categorical  one of a list of options, each a label and the settings it makes (a cushion
//                preset "baseline" -> seat.cushion = "baseline"; a webbing material "nylon XXVIII"
//                -> restraint.webbing = "nylon" and lap_belt.stiffness_scale = 0.8)
//
//   problem.add_variable(Variable::continuous("padding.layers[1].E", 1e5, 1e8).named("E"));
//   problem.add_variable(Variable::choice("seat.cushion", {"rigid", "baseline", "soft"}));
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/model.hpp"

namespace crushpad::optimize {

enum class VariableKind { Continuous, Integer, Categorical };

enum class Scaling {
    Auto,    ///< log when the model declares the key log-scaled, else linear
    Linear,
    Log,     ///< searched in log10 (bounds must be > 0)
};

/// One option of a categorical variable: its label in reports and the model settings it makes.
struct Option {
    std::string label;
    core::ParameterPoint settings;
};

struct Variable {
    std::string name;   ///< how reports and charts call it (default: the key)
    std::string key;    ///< the model key it sets; "" for a categorical variable whose options say what they set
    VariableKind kind = VariableKind::Continuous;
    double lower = 0.0, upper = 0.0;  ///< SI bounds (continuous, integer)
    Scaling scaling = Scaling::Auto;
    std::optional<double> start;      ///< continuous: default the model's base value when inside the bounds, else the centre
    std::string unit;                 ///< SI unit for reports (default: the key's declared dimension)
    std::vector<Option> options;      ///< categorical

    /// A number between bounds (SI) over a model key.
    static Variable continuous(std::string key, double lower, double upper, Scaling scaling = Scaling::Auto);
    /// A whole number lower..upper over a model key.
    static Variable integer(std::string key, int lower, int upper);
    /// A categorical model key: each label is an option that sets key = label.
    static Variable choice(std::string key, std::vector<std::string> labels);
    /// Options that each set what they list.
    static Variable categorical(std::string name, std::vector<Option> options);

    Variable& named(std::string n) { name = std::move(n); return *this; }
    Variable& starting_at(double value) { start = value; return *this; }
    Variable& in_unit(std::string u) { unit = std::move(u); return *this; }

    /// Number of values a discrete variable takes (options, or upper - lower + 1); 0 for continuous.
    int count() const;
    /// The label of a discrete variable's value index ("baseline", "3").
    std::string label(int index) const;
};

}  // namespace crushpad::optimize
