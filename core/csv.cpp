#include "core/text.hpp"
#include "core/csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>

#include "core/error.hpp"
#include "core/units.hpp"

namespace crushpad::core {
namespace {

std::string_view trim(std::string_view s) { return trim_blanks(s); }

std::vector<std::string_view> split_fields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        fields.push_back(trim(line.substr(start, comma - start)));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return fields;
}

// "nan" (any case) is a missing value, as write_csv writes NaN.
bool is_nan_text(std::string_view s) {
    return s.size() == 3 && (s[0] == 'n' || s[0] == 'N') && (s[1] == 'a' || s[1] == 'A') &&
           (s[2] == 'n' || s[2] == 'N');
}

std::string where(const std::filesystem::path& file, std::size_t line) {
    return file.string() + ":" + std::to_string(line);
}

// Shortest decimal text that reads back to the same double.
std::string round_trip(double v) {
    if (std::isnan(v)) return "nan";
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, end);
}

std::string list_names(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "\"" : ", \"") + n + "\"";
    return s;
}

std::string header_of(const std::string& name, const std::string& unit) {
    return unit.empty() ? name : name + " (" + unit + ")";
}

}  // namespace

std::size_t CsvTable::column(std::string_view name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return i;
    throw Error("no column \"" + std::string(name) + "\"; the columns are " + list_names(names));
}

std::pair<std::string, std::string> split_header(std::string_view header) {
    header = trim(header);
    if (!header.empty() && header.back() == ')') {
        const std::size_t open = header.rfind('(');
        if (open != std::string_view::npos) {
            return {std::string(trim(header.substr(0, open))),
                    std::string(trim(header.substr(open + 1, header.size() - open - 2)))};
        }
    }
    return {std::string(header), ""};
}

CsvTable read_csv(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw Error("cannot open CSV file " + file.string());
    CsvTable table;
    bool have_header = false;
    std::string line;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
        const std::string_view text = trim(line);
        if (text.empty() || text.front() == '#') continue;
        const auto fields = split_fields(text);
        if (!have_header) {
            for (std::size_t c = 0; c < fields.size(); ++c) {
                auto [name, unit] = split_header(fields[c]);
                if (name.empty()) {
                    throw Error(where(file, number) + ": column " + std::to_string(c + 1) +
                                " of the header has no name");
                }
                for (const auto& earlier : table.names) {
                    if (earlier == name) {
                        throw Error(where(file, number) + ": column " + std::to_string(c + 1) +
                                    " repeats the name \"" + name + "\"");
                    }
                }
                table.names.push_back(std::move(name));
                table.units.push_back(std::move(unit));
            }
            table.columns.resize(fields.size());
            have_header = true;
            continue;
        }
        if (fields.size() != table.names.size()) {
            throw Error(where(file, number) + ": " + std::to_string(fields.size()) +
                        " fields, but the header has " + std::to_string(table.names.size()) +
                        " columns");
        }
        for (std::size_t c = 0; c < fields.size(); ++c) {
            const auto value = is_nan_text(fields[c]) ? std::optional<double>(NAN)
                                                      : parse_number(fields[c]);
            if (!value) {
                throw Error(where(file, number) + ":" + std::to_string(c + 1) + ": \"" +
                            std::string(fields[c]) + "\" in column \"" + table.names[c] +
                            "\" is not a number");
            }
            table.columns[c].push_back(*value);
        }
    }
    if (!have_header) throw Error(file.string() + ": no header row (the file is empty or all comments)");
    return table;
}

void write_csv(const std::filesystem::path& file, const CsvTable& table) {
    if (table.names.empty()) throw Error("write_csv " + file.string() + ": the table has no columns");
    if (table.units.size() != table.names.size() || table.columns.size() != table.names.size()) {
        throw Error("write_csv " + file.string() + ": " + std::to_string(table.names.size()) +
                    " names, " + std::to_string(table.units.size()) + " units and " +
                    std::to_string(table.columns.size()) + " columns; they must match");
    }
    for (std::size_t c = 0; c < table.names.size(); ++c) {
        const std::string& name = table.names[c];
        if (name.empty() || name.find_first_of(",()#\n") != std::string::npos ||
            table.units[c].find_first_of(",()\n") != std::string::npos) {
            throw Error("write_csv " + file.string() + ": column " + std::to_string(c + 1) +
                        " header \"" + header_of(name, table.units[c]) +
                        "\" must be non-empty and free of ',', '(', ')', '#' and newlines");
        }
        if (table.columns[c].size() != table.rows()) {
            throw Error("write_csv " + file.string() + ": column \"" + name + "\" has " +
                        std::to_string(table.columns[c].size()) + " rows but \"" +
                        table.names.front() + "\" has " + std::to_string(table.rows()));
        }
    }
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file);
    if (!out) throw Error("cannot write CSV file " + file.string());
    for (std::size_t c = 0; c < table.names.size(); ++c)
        out << (c ? "," : "") << header_of(table.names[c], table.units[c]);
    out << '\n';
    for (std::size_t r = 0; r < table.rows(); ++r) {
        for (std::size_t c = 0; c < table.columns.size(); ++c)
            out << (c ? "," : "") << round_trip(table.columns[c][r]);
        out << '\n';
    }
    if (!out) throw Error("error while writing CSV file " + file.string());
}

std::vector<TimeSeries> read_csv_channels(const std::filesystem::path& file) {
    const CsvTable table = read_csv(file);
    if (table.names.size() < 2) {
        throw Error(file.string() + ": a channel file needs a time column and at least one channel, "
                    "it has " + std::to_string(table.names.size()) + " column(s)");
    }
    const std::string& time_unit = table.units.front();
    double scale = 0.0;
    if (time_unit == "s") scale = 1.0;
    else if (time_unit == "ms") scale = 1e-3;
    else {
        throw Error(file.string() + ": the first column \"" +
                    header_of(table.names.front(), time_unit) +
                    "\" must be time with unit \"s\" or \"ms\", e.g. \"time (s)\"");
    }
    std::vector<double> t = table.columns.front();
    for (double& v : t) v *= scale;
    std::vector<TimeSeries> channels;
    for (std::size_t c = 1; c < table.names.size(); ++c) {
        try {
            channels.emplace_back(table.names[c], table.units[c], t, table.columns[c]);
        } catch (const Error& e) {
            throw Error(file.string() + ": " + e.what());
        }
    }
    return channels;
}

void write_csv_channels(const std::filesystem::path& file, const std::vector<TimeSeries>& channels) {
    if (channels.empty()) throw Error("write_csv_channels " + file.string() + ": no channels given");
    CsvTable table;
    table.names.push_back("time");
    table.units.push_back("s");
    table.columns.push_back(channels.front().t);
    for (const TimeSeries& c : channels) {
        if (c.t != channels.front().t) {
            throw Error("write_csv_channels " + file.string() + ": channel \"" + c.name +
                        "\" does not share the time base of \"" + channels.front().name +
                        "\"; resample the channels to one time base");
        }
        table.names.push_back(c.name);
        table.units.push_back(c.unit);
        table.columns.push_back(c.y);
    }
    write_csv(file, table);
}

}  // namespace crushpad::core
