#pragma once
// Text helpers shared by the mesh readers (internal to mesh_io): trimming, splitting, numbers and
// ids with the checks every reader needs, and "<file>:<line>" locations for messages.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crushpad::fe::mesh_io::detail {

std::string_view trim(std::string_view s);
std::string upper(std::string_view s);
/// Fields between `separator`s, each trimmed ("a, b," gives "a", "b", "").
std::vector<std::string_view> split(std::string_view s, char separator);
/// Fields between runs of blanks (spaces, tabs, CR).
std::vector<std::string_view> split_blanks(std::string_view s);

/// "<file>:<line>".
std::string where(const std::filesystem::path& file, std::int64_t line);

/// The fast paths of parse_real and parse_id: the value, or nullopt where those would throw.
std::optional<double> to_real(std::string_view text);
std::optional<std::int64_t> to_id(std::string_view text);

/// A finite decimal number ("1", "-1.5e3", "+.5", "1.d0" as Fortran writes it); throws Error
/// "<at>: <what> "<text>" is not a number" (or "... is NaN/infinite" for nan and inf).
double parse_real(std::string_view text, const std::string& at, std::string_view what);
/// A whole number; nullopt when the text is anything else.
std::optional<std::int64_t> to_integer(std::string_view text);
/// An id of a node or element: a whole number in 1 .. 2147483647 (int32); throws Error naming
/// `what` ("node id") and the location otherwise.
std::int64_t parse_id(std::string_view text, const std::string& at, std::string_view what);
/// A count (>= 0) of a file's header.
std::int64_t parse_count(std::string_view text, const std::string& at, std::string_view what);

}  // namespace crushpad::fe::mesh_io::detail
