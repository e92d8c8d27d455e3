#pragma once
// Reads the occupant's TOML data files (dummies, lumbar columns) key by key: every value checked
// against its range, every failure an Error naming the file, the key and what would be valid.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace crushpad::occupant {

class DataReader {
public:
    /// Parses the file: an Error "FILE:LINE: TOML syntax error: WHAT" when it is not TOML.
    explicit DataReader(const std::filesystem::path& file);

    /// Whether the file gives the key (for optional keys).
    bool has(const std::string& path) const { return root_.at_path(path).node() != nullptr; }
    /// The table at path; Error when it is missing.
    const toml::table& table(const std::string& path) const;
    /// A number within [min, max] ([min, max) with open_max), unit for the message.
    double number(const std::string& path, double min, double max, const std::string& unit, bool open_max = false) const;
    /// Two numbers, each within [-bound, bound] (a point [x, z], an offset...).
    std::array<double, 2> pair(const std::string& path, double bound, const std::string& unit) const;
    /// An array of numbers (unchecked: the caller checks the table it makes).
    std::vector<double> numbers(const std::string& path) const;
    /// A string.
    std::string text(const std::string& path) const;
    /// Throws "FILE: key 'KEY': WHAT".
    [[noreturn]] void fail(const std::string& key, const std::string& what) const;

private:
    std::filesystem::path file_;
    toml::table root_;
};

}  // namespace crushpad::occupant
