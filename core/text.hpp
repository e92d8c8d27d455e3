#pragma once
// Small text helpers shared by the readers (CSV, ISO-MME, study settings).
#include <string_view>

namespace crushpad::core {

/// `s` without leading and trailing blanks (space, tab, carriage return: a CRLF file's line end).
inline std::string_view trim_blanks(std::string_view s) {
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    while (!s.empty() && blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && blank(s.back())) s.remove_suffix(1);
    return s;
}

}  // namespace crushpad::core
