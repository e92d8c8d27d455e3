#include "fe_head/mesh_io/text_input.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace crushpad::fe::mesh_io::detail {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// "nan", "inf", "infinity" with any sign and case (what from_chars would accept as non-finite).
bool is_non_finite_text(std::string_view s) {
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) s.remove_prefix(1);
    const std::string u = upper(s);
    return u == "NAN" || u == "INF" || u == "INFINITY" || u.starts_with("NAN(");
}

}  // namespace

std::string_view trim(std::string_view s) {
    while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
    return s;
}

std::string upper(std::string_view s) {
    std::string u(s);
    for (char& c : u)
        if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    return u;
}

std::vector<std::string_view> split(std::string_view s, char separator) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = s.find(separator, start);
        fields.push_back(trim(s.substr(start, end == std::string_view::npos ? end : end - start)));
        if (end == std::string_view::npos) break;
        start = end + 1;
    }
    return fields;
}

std::vector<std::string_view> split_blanks(std::string_view s) {
    std::vector<std::string_view> fields;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && is_blank(s[i])) ++i;
        const std::size_t start = i;
        while (i < s.size() && !is_blank(s[i])) ++i;
        if (i > start) fields.push_back(s.substr(start, i - start));
    }
    return fields;
}

std::string where(const std::filesystem::path& file, std::int64_t line) {
    return file.string() + ":" + std::to_string(line);
}

std::optional<double> to_real(std::string_view text) {
    text = trim(text);
    if (!text.empty() && text.front() == '+') {
        text.remove_prefix(1);
        if (text.empty() || text.front() == '+' || text.front() == '-') return std::nullopt;
    }
    if (text.find_first_of("dDnNiI") != std::string_view::npos) return std::nullopt;  // the slow path decides
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::optional<std::int64_t> to_id(std::string_view text) {
    const auto value = to_integer(text);
    if (!value || *value < 1 || *value > std::numeric_limits<std::int32_t>::max()) return std::nullopt;
    return value;
}

double parse_real(std::string_view text, const std::string& at, std::string_view what) {
    if (const auto v = to_real(text)) return *v;
    text = trim(text);
    if (is_non_finite_text(text)) {
        throw Error(at + ": " + std::string(what) + " is \"" + std::string(text) +
                    "\"; coordinates must be finite numbers");
    }
    std::string s(text);
    for (char& c : s)
        if (c == 'd' || c == 'D') c = 'e';  // Fortran exponent
    std::string_view v = s;
    // from_chars refuses a leading '+'; "+-1" stays refused.
    if (v.size() > 1 && v.front() == '+' && v[1] != '-' && v[1] != '+') v.remove_prefix(1);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
    if (v.empty() || ec == std::errc::invalid_argument || ptr != v.data() + v.size()) {
        throw Error(at + ": " + std::string(what) + " \"" + std::string(text) + "\" is not a number");
    }
    if (ec == std::errc::result_out_of_range || !std::isfinite(value)) {
        throw Error(at + ": " + std::string(what) + " \"" + std::string(text) +
                    "\" is out of the range of a double");
    }
    return value;
}

std::optional<std::int64_t> to_integer(std::string_view text) {
    text = trim(text);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    if (text.empty()) return std::nullopt;
    std::int64_t value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
    return value;
}

std::int64_t parse_id(std::string_view text, const std::string& at, std::string_view what) {
    const auto value = to_integer(text);
    if (!value) {
        // A whole number too long for int64 is still a number out of range, not a typo.
        const std::string_view t = trim(text);
        const bool digits = !t.empty() && t.find_first_not_of("+0123456789") == std::string_view::npos;
        throw Error(at + ": " + std::string(what) + " \"" + std::string(t) + "\" is " +
                    (digits ? "outside the range 1..2147483647 (ids are 32-bit)"
                            : "not a whole number"));
    }
    if (*value < 1 || *value > std::numeric_limits<std::int32_t>::max()) {
        throw Error(at + ": " + std::string(what) + " " + std::to_string(*value) +
                    " is outside the range 1..2147483647 (ids are positive 32-bit integers)");
    }
    return *value;
}

std::int64_t parse_count(std::string_view text, const std::string& at, std::string_view what) {
    const auto value = to_integer(text);
    if (!value || *value < 0) {
        throw Error(at + ": " + std::string(what) + " \"" + std::string(trim(text)) +
                    "\" is not a count (a whole number >= 0)");
    }
    return *value;
}

}  // namespace crushpad::fe::mesh_io::detail
