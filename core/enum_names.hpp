#pragma once
// Enumerator names declared once, as a small constexpr table, and read both ways by one lookup:
// a to_string is enum_name over the table, a from_string is enum_value, and a message listing
// the choices is enum_names_text. A table replaces a switch of `case X: return "x";` lines.
//
//   constexpr core::EnumName<Verdict> verdict_names[] = {
//       {Verdict::Pass, "PASS"}, {Verdict::Fail, "FAIL"}, {Verdict::Invalid, "INVALID"}};
//   core::enum_name(verdict_names, Verdict::Fail);  // "FAIL"
//   core::enum_value(verdict_names, "FAIL");        // Verdict::Fail (nullopt for another name)
//   core::enum_names_text(verdict_names);           // "PASS, FAIL, INVALID"
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace crushpad::core {

/// One row of a name table: an enumerator and its name.
template <class E>
struct EnumName {
    E value;
    std::string_view name;
};

/// The name of `value` in `table`; `fallback` when no row has it (a value cast from an integer
/// outside the enumeration).
template <class E, std::size_t N>
constexpr std::string_view enum_name(const EnumName<E> (&table)[N], E value, std::string_view fallback = "?") {
    for (const EnumName<E>& row : table)
        if (row.value == value) return row.name;
    return fallback;
}

/// The enumerator whose name is exactly `name`, or nullopt.
template <class E, std::size_t N>
constexpr std::optional<E> enum_value(const EnumName<E> (&table)[N], std::string_view name) {
    for (const EnumName<E>& row : table)
        if (row.name == name) return row.value;
    return std::nullopt;
}

/// The table's names in its order, joined by `separator` ("direct, surrogate, srsm").
template <class E, std::size_t N>
std::string enum_names_text(const EnumName<E> (&table)[N], std::string_view separator = ", ") {
    std::string out;
    for (std::size_t i = 0; i < N; ++i) {
        if (i > 0) out += separator;
        out += table[i].name;
    }
    return out;
}

}  // namespace crushpad::core
