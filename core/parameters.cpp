// The declaration half of the parameters (parameters.hpp) and the untyped helpers of the tables
// (parameter_table.hpp).
#include "core/parameters.hpp"

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>
#include <sstream>

#include "core/enum_names.hpp"
#include "core/parameter_table.hpp"

namespace crushpad::core {

namespace {

std::string toml_string_literal(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string shortest(double v) {
    char buf[400];
    const double a = std::abs(v);
    const auto format = a == 0.0 || (a >= 1e-4 && a < 1e15) ? std::chars_format::fixed : std::chars_format::scientific;
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, format);
    if (ec != std::errc{}) return std::to_string(v);
    std::string out(buf, end);
    // "1e-09" -> "1e-9": the exponent as a person writes it.
    const std::size_t e = out.find('e');
    if (e != std::string::npos) {
        std::size_t digits = e + 1;
        if (digits < out.size() && (out[digits] == '-' || out[digits] == '+')) ++digits;
        while (digits + 1 < out.size() && out[digits] == '0') out.erase(digits, 1);
        if (out[e + 1] == '+') out.erase(e + 1, 1);
    }
    return out;
}

std::string bound_text(const ParameterInfo& k) {
    std::string unit;
    if (k.dimension != Dimension::Dimensionless) {
        unit = " ";
        unit += si_unit(k.dimension);
    }
    std::string out;
    if (k.lower) {
        out += k.lower->inclusive ? ">= " : "> ";
        out += shortest(k.lower->value);
        out += unit;
    }
    if (k.upper) {
        if (!out.empty()) out += ", ";
        out += k.upper->inclusive ? "<= " : "< ";
        out += shortest(k.upper->value);
        out += unit;
    }
    return out;
}

}  // namespace

namespace {
constexpr EnumName<ValueType> type_names[] = {
    {ValueType::Number, "number"},
    {ValueType::Integer, "integer"},
    {ValueType::Bool, "boolean"},
    {ValueType::String, "string"},
    {ValueType::Quantity, "quantity"},
    {ValueType::Numbers, "array of numbers"},
    {ValueType::Strings, "array of strings"},
    {ValueType::Quantities, "array of quantities"},
    {ValueType::Tables, "array of tables"},
};

// Sets one end of a key's range (lower or upper) and gives the key back to chain on: the four
// bound setters in one place.
ParameterInfo& set_bound(ParameterInfo& info, std::optional<Bound>& side, Bound bound) {
    side = bound;
    return info;
}
}  // namespace

std::string type_name(ValueType type) { return std::string(enum_name(type_names, type)); }

ParameterInfo& ParameterInfo::default_toml(std::string literal) {
    default_literal = std::move(literal);
    return *this;
}
ParameterInfo& ParameterInfo::default_value(double value) { return default_toml(shortest(value)); }
ParameterInfo& ParameterInfo::default_value(bool value) { return default_toml(value ? "true" : "false"); }
ParameterInfo& ParameterInfo::default_text(const std::string& text) { return default_toml(toml_string_literal(text)); }
ParameterInfo& ParameterInfo::default_texts(const std::vector<std::string>& texts) {
    std::string literal = "[";
    for (std::size_t i = 0; i < texts.size(); ++i) literal += (i ? ", " : "") + toml_string_literal(texts[i]);
    return default_toml(literal + "]");
}
ParameterInfo& ParameterInfo::make_optional() {
    optional = true;
    default_literal.reset();
    return *this;
}
ParameterInfo& ParameterInfo::above(double v) { return set_bound(*this, lower, {v, false}); }
ParameterInfo& ParameterInfo::at_least(double v) { return set_bound(*this, lower, {v, true}); }
ParameterInfo& ParameterInfo::below(double v) { return set_bound(*this, upper, {v, false}); }
ParameterInfo& ParameterInfo::at_most(double v) { return set_bound(*this, upper, {v, true}); }
ParameterInfo& ParameterInfo::one_of(std::vector<std::string> allowed) {
    choices = std::move(allowed);
    return *this;
}
ParameterInfo& ParameterInfo::file_safe_name() {
    name_like = true;
    return *this;
}
ParameterInfo& ParameterInfo::items(std::size_t min, std::size_t max) {
    min_items = min;
    max_items = max;
    return *this;
}

std::string ParameterInfo::valid_text() const {
    std::vector<std::string> parts;
    if (const std::string b = bound_text(*this); !b.empty()) parts.push_back(b);
    if (!choices.empty()) {
        std::string c = "one of: ";
        for (std::size_t i = 0; i < choices.size(); ++i) c += (i ? ", " : "") + choices[i];
        parts.push_back(c);
    }
    if (name_like) parts.push_back("letters, digits, '_', '-', '.' (not starting with '.')");
    if (min_items > 0 || max_items != SIZE_MAX) {
        std::string n = max_items == SIZE_MAX ? "at least " + std::to_string(min_items) + " items"
                        : min_items == max_items ? std::to_string(min_items) + " items"
                                                 : std::to_string(min_items) + " to " +
                                                       std::to_string(max_items) + " items";
        parts.push_back(n);
    }
    std::string out;
    for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "; " : "") + parts[i];
    return out;
}

ParameterInfo& ParameterList::add(std::string path, ValueType type, std::string doc, Dimension dimension) {
    if (find(path)) throw Error("schema: key '" + path + "' declared twice");
    ParameterInfo& k = keys_.emplace_back();
    k.path = std::move(path);
    k.type = type;
    k.dimension = dimension;
    k.doc = std::move(doc);
    return k;
}
ParameterInfo& ParameterList::number(std::string path, std::string doc) { return add(std::move(path), ValueType::Number, std::move(doc)); }
ParameterInfo& ParameterList::integer(std::string path, std::string doc) { return add(std::move(path), ValueType::Integer, std::move(doc)); }
ParameterInfo& ParameterList::boolean(std::string path, std::string doc) { return add(std::move(path), ValueType::Bool, std::move(doc)); }
ParameterInfo& ParameterList::string(std::string path, std::string doc) { return add(std::move(path), ValueType::String, std::move(doc)); }
ParameterInfo& ParameterList::quantity(std::string path, Dimension dimension, std::string doc) {
    return add(std::move(path), ValueType::Quantity, std::move(doc), dimension);
}
ParameterInfo& ParameterList::numbers(std::string path, std::string doc) { return add(std::move(path), ValueType::Numbers, std::move(doc)); }
ParameterInfo& ParameterList::strings(std::string path, std::string doc) { return add(std::move(path), ValueType::Strings, std::move(doc)); }
ParameterInfo& ParameterList::quantities(std::string path, Dimension dimension, std::string doc) {
    return add(std::move(path), ValueType::Quantities, std::move(doc), dimension);
}
ParameterInfo& ParameterList::tables(std::string path, ParameterList item_schema, std::string doc) {
    ParameterInfo& k = add(std::move(path), ValueType::Tables, std::move(doc));
    k.item_schema = std::make_shared<const ParameterList>(std::move(item_schema));
    return k;
}

ParameterInfo& ParameterList::add_copy(ParameterInfo info) {
    if (find(info.path)) throw Error("schema: key '" + info.path + "' declared twice");
    return keys_.emplace_back(std::move(info));
}

void ParameterList::append(const ParameterList& other) {
    for (const ParameterInfo& k : other.keys()) {
        if (find(k.path)) throw Error("schema: key '" + k.path + "' declared twice");
        keys_.push_back(k);
    }
}

const ParameterInfo* ParameterList::find(std::string_view path) const {
    for (const ParameterInfo& k : keys_)
        if (k.path == path) return &k;
    return nullptr;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string nearest(std::string_view word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t best_distance = SIZE_MAX;
    for (const std::string& c : candidates) {
        const std::size_t d = edit_distance(word, c);
        if (d < best_distance) {
            best_distance = d;
            best = c;
        }
    }
    // A plausible typo: two edits, or one in four letters of a longer word, and never half of it.
    const std::size_t longer = std::max(word.size(), best.size());
    return best_distance <= std::max<std::size_t>(2, longer / 4) && 2 * best_distance < longer ? best : "";
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
    const std::string near = nearest(word, candidates);
    return near.empty() ? std::string() : "; did you mean '" + near + "'?";
}

std::string name_list(const std::vector<std::string>& names) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    return list;
}


ParameterInfo number_in_range(std::string path, std::string doc, double lower, double upper, bool log_scale) {
    ParameterInfo info;
    info.path = std::move(path);
    info.doc = std::move(doc);
    info.at_least(lower).at_most(upper);
    info.log_scale = log_scale;
    return info;
}

ParameterInfo& ParameterInfo::make_required() {
    optional = false;
    default_literal.reset();
    return *this;
}
ParameterInfo& ParameterInfo::log_scaled() {
    log_scale = true;
    return *this;
}

ParameterInfo& ParameterInfo::shown_in(std::string_view unit) {
    if (type != ValueType::Quantity || !default_literal || default_literal->size() < 2) return *this;
    const std::string text = default_literal->substr(1, default_literal->size() - 2);
    const double si = parse_quantity(text, dimension);
    for (int digits : {12, 15, 17}) {
        std::ostringstream s;
        s.precision(digits);
        s << to_unit(si, unit, dimension) << ' ' << unit;
        if (parse_quantity(s.str(), dimension) == si) {
            default_literal = toml_string_literal(s.str());
            break;
        }
    }
    return *this;
}

bool ParameterInfo::in_range(double si) const {
    if (std::isnan(si)) return false;
    const bool low_bad = lower && (lower->inclusive ? si < lower->value : si <= lower->value);
    const bool high_bad = upper && (upper->inclusive ? si > upper->value : si >= upper->value);
    return !low_bad && !high_bad;
}

std::string ParameterInfo::value_problem(double si) const {
    const bool finite = std::isfinite(si);
    const bool whole = type != ValueType::Integer || (si == std::floor(si) && std::abs(si) <= 9.0e15);
    if (finite && whole && in_range(si)) return "";  // the common case: no text made
    std::string shown = message_number(si);
    if (type == ValueType::Quantity || type == ValueType::Quantities) shown += " " + std::string(si_unit(dimension));
    const std::string valid = valid_text().empty() ? "" : "; valid: " + valid_text();
    if (!finite) return shown + " is not a finite number" + valid;
    if (!whole) return shown + " is not a whole number; this key takes an integer" + valid;
    return shown + " is out of range" + valid;
}

std::string canonical_choice(std::string_view s) {
    std::string out;
    for (char c : s)
        if (!std::isspace(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string ParameterInfo::choice_problem(const std::string& text) const {
    if (choices.empty()) return "";
    for (const std::string& c : choices)
        if (canonical_choice(c) == canonical_choice(text)) return "";
    const std::string hint = nearest(canonical_choice(text), choices);
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
    return "\"" + text + "\" is not allowed; " + (hint.empty() ? "" : "did you mean \"" + hint + "\"? ") + "valid: " + list;
}

KeyPath split_key(std::string_view key) {
    KeyPath p;
    const std::size_t open = key.find('[');
    if (open == std::string_view::npos) {
        p.group = std::string(key);
        return p;
    }
    const std::string k(key);
    const std::size_t close = key.find(']', open);
    if (close == std::string_view::npos || close + 1 >= key.size() || key[close + 1] != '.')
        throw ParameterError(k, "an item of a group is written name[N].key, e.g. padding.layers[1].E");
    p.group = std::string(key.substr(0, open));
    const std::string number(key.substr(open + 1, close - open - 1));
    char* end = nullptr;
    const long n = std::strtol(number.c_str(), &end, 10);
    if (number.empty() || *end != '\0' || n < 1)
        throw ParameterError(k, "the item number in [" + number + "] must be 1 or more (items are numbered from 1)");
    p.item = static_cast<std::size_t>(n);
    p.rest = std::string(key.substr(close + 2));
    return p;
}

namespace {
std::string error_text(const std::string& key, const std::string& problem) {
    std::ostringstream s;  // (not operator+: GCC 12 -O3 warns falsely on it, -Wrestrict)
    s << key << ": " << problem;
    return s.str();
}
}  // namespace

ParameterError::ParameterError(std::string key, std::string problem)
    : Error(error_text(key, problem)), key_(std::move(key)), problem_(std::move(problem)) {}

std::string message_number(double v) {
    std::ostringstream out;
    out.precision(6);
    out << v;
    return out.str();
}

std::string table_number(double v) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (std::isnan(v)) return "-";
    return message_number(v);
}

std::string shortest_number(double v) { return shortest(v); }

std::string default_literal_of(const ParameterInfo& info, const ParameterValue& value) {
    switch (info.type) {
        case ValueType::Number: return shortest(std::get<double>(value));
        case ValueType::Integer: return std::to_string(std::get<std::int64_t>(value));
        case ValueType::Bool: return std::get<bool>(value) ? "true" : "false";
        case ValueType::String: return toml_string_literal(std::get<std::string>(value));
        case ValueType::Quantity:
            return toml_string_literal(shortest(std::get<double>(value)) + " " + std::string(si_unit(info.dimension)));
        case ValueType::Numbers:
        case ValueType::Quantities: {
            std::string out = "[";
            const auto& a = std::get<std::vector<double>>(value);
            for (std::size_t i = 0; i < a.size(); ++i) {
                out += i ? ", " : "";
                out += info.type == ValueType::Numbers
                           ? shortest(a[i])
                           : toml_string_literal(shortest(a[i]) + " " + std::string(si_unit(info.dimension)));
            }
            return out + "]";
        }
        case ValueType::Strings:
        case ValueType::Tables: break;
    }
    throw Error("internal: no default literal for a " + type_name(info.type));
}

ParameterError unknown_key(std::string_view key, const std::vector<std::string>& known) {
    return ParameterError(std::string(key), "is not a key of the model" + did_you_mean(key, known));
}

}  // namespace crushpad::core
