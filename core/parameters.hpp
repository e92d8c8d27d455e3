#pragma once
// The declaration of a model's inputs: every key has a type, a dimension (its SI unit), a default,
// a valid range, a log-scale hint, its choices and one line of documentation. A model declares its
// inputs once, in a ParameterTable (parameter_table.hpp) that also knows how to set each into the
// model's input struct; the study schema, its documentation, DOE factors, calibration parameters
// and optimization variables all read that one declaration.
//
//   ParameterList list;
//   list.quantity("velocity.min", Dimension::Velocity, "lowest impact velocity")
//       .default_text("10 ft/s").above(0.0);
//   list.integer("velocity.points", "number of velocities").default_value(81).at_least(2);
//
// Keys are dotted ("headform.velocity"); the items of a group (an array of tables, such as the
// padding layers) are addressed as "padding.layers[2].E", numbered from 1 as a user counts them,
// in keys, messages and documents alike.
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/units.hpp"

namespace crushpad::core {

enum class ValueType {
    Number,      ///< a plain (dimensionless) number
    Integer,
    Bool,
    String,      ///< free text, or one of a list of choices
    Quantity,    ///< "<number> <unit>" of a Dimension, held in SI
    Numbers,     ///< array of numbers
    Strings,     ///< array of strings
    Quantities,  ///< array of quantities, held in SI
    Tables,      ///< array of tables (a group), each item checked against an item list
};

/// Human name of a type for messages and documentation ("quantity", "array of strings", ...).
std::string type_name(ValueType type);

/// One end of a valid range: value (SI for quantities) and whether it is itself allowed.
struct Bound {
    double value = 0.0;
    bool inclusive = true;
};

class ParameterList;

/// The declaration of one key, refined with the chainable setters.
struct ParameterInfo {
    std::string path;           ///< dotted key relative to its list, e.g. "velocity.min"
    ValueType type = ValueType::Number;
    Dimension dimension = Dimension::Dimensionless;  ///< quantities only
    std::string doc;            ///< one line: what the key means (the unit comes from dimension)
    std::optional<std::string> default_literal;  ///< the default as a study file writes it ("\"10 ft/s\"")
    bool optional = false;      ///< may be left out without a default (the input keeps what it has)
    std::optional<Bound> lower, upper;           ///< range of numbers and quantities (per item)
    bool log_scale = false;     ///< a hint: the key spans decades (moduli, stresses); sweep it in log
    std::vector<std::string> choices;            ///< allowed strings (matched ignoring case/spaces)
    bool name_like = false;     ///< string of letters, digits, '_', '-', '.' (a file-safe name)
    std::size_t min_items = 0;  ///< arrays
    std::size_t max_items = SIZE_MAX;
    std::shared_ptr<const ParameterList> item_schema;  ///< Tables only: the keys of one item

    /// Default as TOML text; it is validated like a value from a file.
    ParameterInfo& default_toml(std::string literal);
    ParameterInfo& default_value(double value);
    ParameterInfo& default_value(int value) { return default_value(static_cast<double>(value)); }
    ParameterInfo& default_value(bool value);
    /// Default of a String or Quantity key, e.g. "10 ft/s".
    ParameterInfo& default_text(const std::string& text);
    /// Default of a Strings or Quantities key.
    ParameterInfo& default_texts(const std::vector<std::string>& texts);
    ParameterInfo& make_optional();
    /// Neither default nor optional: a file must give it.
    ParameterInfo& make_required();
    ParameterInfo& above(double v);     ///< > v
    ParameterInfo& at_least(double v);  ///< >= v
    ParameterInfo& below(double v);     ///< < v
    ParameterInfo& at_most(double v);   ///< <= v
    ParameterInfo& log_scaled();
    /// Writes a quantity's default in `unit` ("36 ft/s" rather than "10.9728 m/s") when that text
    /// reads back as exactly the same SI value; otherwise leaves it in SI.
    ParameterInfo& shown_in(std::string_view unit);
    ParameterInfo& one_of(std::vector<std::string> allowed);
    ParameterInfo& file_safe_name();
    ParameterInfo& items(std::size_t min, std::size_t max = SIZE_MAX);

    bool required() const { return !default_literal && !optional; }
    bool numeric() const { return type == ValueType::Number || type == ValueType::Integer || type == ValueType::Quantity; }
    /// "> 0 m/s", ">= 2, <= 10000", "one of: none, 36ms, 15ms", "" when anything goes.
    std::string valid_text() const;
    /// Whether an SI value lies in the range (a NaN never does).
    bool in_range(double si) const;
    /// "" when `si` is a valid value (range, and a whole number for an integer key), else what is
    /// wrong and what would be valid: "-2 m is out of range; valid: > 0 m".
    std::string value_problem(double si) const;
    /// "" when `text` is an allowed choice, else what is wrong and the choices.
    std::string choice_problem(const std::string& text) const;
};

/// A Number key in [lower, upper] (both allowed) with its log-scale hint: the declaration of a
/// plain numeric parameter of a model built in code (a closed form, a surrogate's input).
ParameterInfo number_in_range(std::string path, std::string doc, double lower, double upper, bool log_scale);

/// The ordered keys of a model or study kind (or of the items of a group).
class ParameterList {
public:
    ParameterInfo& number(std::string path, std::string doc);
    ParameterInfo& integer(std::string path, std::string doc);
    ParameterInfo& boolean(std::string path, std::string doc);
    ParameterInfo& string(std::string path, std::string doc);
    ParameterInfo& quantity(std::string path, Dimension dimension, std::string doc);
    ParameterInfo& numbers(std::string path, std::string doc);
    ParameterInfo& strings(std::string path, std::string doc);
    ParameterInfo& quantities(std::string path, Dimension dimension, std::string doc);
    ParameterInfo& tables(std::string path, ParameterList item_schema, std::string doc);

    /// Appends every key of another list (e.g. the common [study] keys).
    void append(const ParameterList& other);
    /// Adds a copy of a declaration (Error when its path is taken); returns the stored one.
    ParameterInfo& add_copy(ParameterInfo info);

    const std::deque<ParameterInfo>& keys() const { return keys_; }
    const ParameterInfo* find(std::string_view path) const;

private:
    ParameterInfo& add(std::string path, ValueType type, std::string doc, Dimension dimension = Dimension::Dimensionless);
    std::deque<ParameterInfo> keys_;  // deque: adders return references that stay valid
};

/// A key split at its first item number: "padding.layers[2].E" -> group "padding.layers", item
/// 2 (from 1), rest "E". A key without '[' has item 0 and rest "". Error for "layers[0].E",
/// "layers[x].E" or a missing ".rest".
struct KeyPath {
    std::string group;
    std::size_t item = 0;
    std::string rest;
};
KeyPath split_key(std::string_view key);

/// A bad input value, raised where it enters (a parameter setter or a model's cross-field check):
/// the key it concerns ("padding.layers[1].tangent_modulus", items from 1) and what is wrong
/// with it and what would be valid. what() is "<key>: <problem>". The study layer turns the key
/// into the file, line and column of the study file that set it.
class ParameterError : public Error {
public:
    ParameterError(std::string key, std::string problem);
    const std::string& key() const { return key_; }
    const std::string& problem() const { return problem_; }

private:
    std::string key_, problem_;
};

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);
/// The candidate nearest to `word` when it is close enough to be a plausible typo, else "".
std::string nearest(std::string_view word, const std::vector<std::string>& candidates);
/// The suggestion of an "unknown name" message: "; did you mean 'x'?" with x = nearest(word,
/// candidates), or "" when none is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);
/// Names as an "unknown name" message lists them: "a, b, c" ("" for none).
std::string name_list(const std::vector<std::string>& names);

/// A choice as compared: lower case, without spaces ("36 MS" -> "36ms").
std::string canonical_choice(std::string_view text);

/// A number as messages print it (6 significant digits: "0.5", "1.2e+07").
std::string message_number(double v);
/// A number as report tables print it: message_number, "inf" or "-inf", and "-" for NaN (no value).
std::string table_number(double v);
/// The shortest text that reads back as v, plain decimals for everyday magnitudes ("100000").
std::string shortest_number(double v);

}  // namespace crushpad::core
