#include "core/text.hpp"
#include "core/iso_mme.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/error.hpp"
#include "core/units.hpp"

namespace crushpad::core {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view novalue = "NOVALUE";
constexpr int key_width = 28;  // "Channel code                :" as labs write it

std::string_view trim(std::string_view s) { return trim_blanks(s); }

bool iequals(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

std::optional<std::string> first_field(const MmeFields& fields, std::string_view key) {
    for (const auto& [k, v] : fields)
        if (iequals(k, key)) return v;
    return std::nullopt;
}

std::string three_digits(int number) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%03d", number);
    return buf;
}

// A header file or the header part of a channel file: "Key :value" lines. The key is trimmed of
// spaces and tabs before the colon, the value of surrounding white space; blank lines are skipped.
// Reading stops at the first line without a colon when `data` is given (a channel file's values
// follow its header), whose remaining lines are collected there with their line numbers.
struct ParsedFile {
    MmeFields fields;
    std::vector<std::pair<std::size_t, std::string>> data;  // (line number, text)
};

ParsedFile parse_file(const fs::path& file, bool with_data) {
    std::ifstream in(file);
    if (!in) throw Error("ISO-MME: cannot open " + file.string());
    ParsedFile parsed;
    std::string line;
    bool in_data = false;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
        const std::string_view text = trim(line);
        if (text.empty()) continue;
        const std::size_t colon = text.find(':');
        if (!in_data && colon != std::string_view::npos) {
            const std::string_view key = trim(text.substr(0, colon));
            if (key.empty()) {
                throw Error(file.string() + ":" + std::to_string(number) +
                            ": a header line needs a key before ':', got \"" + std::string(text) +
                            "\"");
            }
            parsed.fields.emplace_back(std::string(key), std::string(trim(text.substr(colon + 1))));
            continue;
        }
        if (!with_data) {
            throw Error(file.string() + ":" + std::to_string(number) +
                        ": expected a \"Key :value\" line, got \"" + std::string(text) + "\"");
        }
        in_data = true;
        parsed.data.emplace_back(number, std::string(text));
    }
    return parsed;
}

double numeric_field(const MmeFields& fields, std::string_view key, const fs::path& file) {
    const auto text = first_field(fields, key);
    if (!text || *text == novalue)
        throw Error(file.string() + ": the field \"" + std::string(key) + "\" is missing (or NOVALUE)");
    const auto value = parse_number(*text);
    if (!value) {
        throw Error(file.string() + ": the field \"" + std::string(key) + "\" = \"" + *text +
                    "\" is not a number");
    }
    return *value;
}

std::string format_number(double v) {
    if (std::isnan(v)) return std::string(novalue);
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, end);
}

void write_fields(std::ofstream& out, const MmeFields& fields) {
    for (const auto& [key, value] : fields) {
        std::string k = key;
        if (k.size() < key_width) k.resize(key_width, ' ');
        out << k << ':' << value << '\n';
    }
}

fs::path channel_file(const MmeTest& test, int number) {
    return test.directory / "Channel" / (test.test_number + "." + three_digits(number));
}

std::string list_codes(const MmeTest& test) {
    std::string s;
    for (const auto& [n, text] : test.channel_list)
        s += (s.empty() ? "" : ", ") + three_digits(n) + " " + text.substr(0, 16);
    return s;
}

// The time base of a channel whose "Reference channel" is explicit: the samples of that
// channel, in s. `depth` guards against reference cycles.
std::vector<double> explicit_time_base(const MmeTest& test, const MmeChannel& channel,
                                       const fs::path& file, int depth);

MmeChannel read_channel(const MmeTest& test, int number, int depth) {
    const fs::path file = channel_file(test, number);
    auto listed = std::find_if(test.channel_list.begin(), test.channel_list.end(),
                               [&](const auto& entry) { return entry.first == number; });
    if (listed == test.channel_list.end()) {
        throw Error("ISO-MME test " + test.test_number + ": no channel " + std::to_string(number) +
                    " in the channel list; the channels are " + list_codes(test));
    }
    if (!fs::exists(file)) {
        throw Error("ISO-MME test " + test.test_number + ": channel " + three_digits(number) +
                    " (" + listed->second + ") has no file " + file.string());
    }
    ParsedFile parsed = parse_file(file, true);
    MmeChannel channel;
    channel.number = number;
    const auto code_text = first_field(parsed.fields, "Channel code");
    channel.code = ChannelCode::parse(code_text ? *code_text : listed->second.substr(0, 16));
    channel.name = first_field(parsed.fields, "Name of the channel").value_or("");
    std::string unit = first_field(parsed.fields, "Unit").value_or("");
    if (unit == novalue) unit.clear();

    std::vector<double> values;
    values.reserve(parsed.data.size());
    for (const auto& [line, text] : parsed.data) {
        if (text == novalue) {
            values.push_back(NAN);
            continue;
        }
        const auto v = parse_number(text);
        if (!v) {
            throw Error(file.string() + ":" + std::to_string(line) + ": sample \"" + text +
                        "\" is neither a number nor NOVALUE");
        }
        values.push_back(*v);
    }
    if (const auto count = first_field(parsed.fields, "Number of samples"); count && *count != novalue) {
        const double expected = numeric_field(parsed.fields, "Number of samples", file);
        if (expected != static_cast<double>(values.size())) {
            throw Error(file.string() + ": \"Number of samples\" says " + *count + " but the file has " +
                        std::to_string(values.size()) + " samples");
        }
    }
    channel.fields = std::move(parsed.fields);

    const auto reference = first_field(channel.fields, "Reference channel");
    std::vector<double> t;
    if (reference && iequals(*reference, "explicit")) {
        t = explicit_time_base(test, channel, file, depth);
        if (t.size() != values.size()) {
            throw Error(file.string() + ": " + std::to_string(values.size()) +
                        " samples but its reference channel has " + std::to_string(t.size()));
        }
    } else {
        const double t0 = numeric_field(channel.fields, "Time of first sample", file);
        const double dt = numeric_field(channel.fields, "Sampling interval", file);
        if (!(dt > 0.0))
            throw Error(file.string() + ": \"Sampling interval\" must be positive, got " + format_number(dt));
        t.resize(values.size());
        for (std::size_t i = 0; i < t.size(); ++i) t[i] = t0 + static_cast<double>(i) * dt;
    }
    try {
        channel.data = TimeSeries(channel.code.code, unit, std::move(t), std::move(values));
    } catch (const Error& e) {
        throw Error(file.string() + ": " + e.what());
    }
    return channel;
}

std::vector<double> explicit_time_base(const MmeTest& test, const MmeChannel& channel,
                                       const fs::path& file, int depth) {
    const auto ref = first_field(channel.fields, "Reference channel name");
    if (!ref || ref->empty() || *ref == novalue) {
        throw Error(file.string() + ": \"Reference channel\" is explicit but \"Reference channel name\" "
                    "gives no channel code");
    }
    const auto entry = std::find_if(test.channel_list.begin(), test.channel_list.end(),
                                    [&](const auto& e) { return e.second.substr(0, 16) == *ref; });
    if (entry == test.channel_list.end()) {
        throw Error(file.string() + ": the reference channel " + *ref +
                    " is not in the channel list; the channels are " + list_codes(test));
    }
    if (depth > 4) throw Error(file.string() + ": the reference channels " + *ref + " form a cycle");
    const fs::path ref_file = channel_file(test, entry->first);
    if (!fs::exists(ref_file)) {
        throw Error(file.string() + ": channel " + channel.code.code + " takes its time from the "
                    "reference channel " + *ref + " (channel " + three_digits(entry->first) +
                    "), whose file " + ref_file.string() + " is missing");
    }
    const MmeChannel reference = read_channel(test, entry->first, depth + 1);
    const std::string& unit = reference.data.unit;
    std::vector<double> t = reference.data.y;
    const double scale = unit.empty() ? 1.0 : from_unit(1.0, unit, Dimension::Time);
    for (double& v : t) v *= scale;
    return t;
}

}  // namespace

ChannelCode ChannelCode::parse(std::string_view text) {
    if (text.size() != 16) {
        throw Error("ISO-MME channel code \"" + std::string(text) + "\" has " +
                    std::to_string(text.size()) + " characters; it must have 16 (e.g. 11HEAD0000H3ACXA)");
    }
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '?')) {
            throw Error("ISO-MME channel code \"" + std::string(text) + "\": character " +
                        std::to_string(i + 1) + " ('" + std::string(1, c) +
                        "') must be an upper-case letter, a digit or '?'");
        }
    }
    ChannelCode code;
    code.code = std::string(text);
    code.test_object = text[0];
    code.position = text[1];
    code.main_location = std::string(text.substr(2, 4));
    code.fine_location_1 = std::string(text.substr(6, 2));
    code.fine_location_2 = std::string(text.substr(8, 2));
    code.fine_location_3 = std::string(text.substr(10, 2));
    code.dimension = std::string(text.substr(12, 2));
    code.direction = text[14];
    code.filter_class = text[15];
    return code;
}

std::optional<int> ChannelCode::cfc() const {
    switch (filter_class) {
        case 'A': return 1000;
        case 'B': return 600;
        case 'C': return 180;
        case 'D': return 60;
        default: return std::nullopt;
    }
}

std::optional<std::string> MmeTest::field(std::string_view key) const {
    return first_field(fields, key);
}

MmeTest read_mme(const fs::path& path) {
    fs::path mme = path;
    if (fs::is_directory(path)) {
        std::vector<fs::path> found;
        for (const auto& entry : fs::directory_iterator(path))
            if (entry.is_regular_file() && iequals(entry.path().extension().string(), ".mme"))
                found.push_back(entry.path());
        if (found.size() != 1) {
            std::string msg = "ISO-MME: the directory " + path.string() +
                              " must hold exactly one .mme file, it has " +
                              std::to_string(found.size());
            for (const auto& f : found) {
                msg += ' ';
                msg += f.filename().string();
            }
            throw Error(msg);
        }
        mme = found.front();
    } else if (!fs::exists(path)) {
        throw Error("ISO-MME: no such test file or directory " + path.string());
    }
    MmeTest test;
    test.directory = mme.parent_path();
    test.test_number = mme.stem().string();
    test.fields = parse_file(mme, false).fields;

    const fs::path chn = test.directory / "Channel" / (test.test_number + ".chn");
    if (!fs::exists(chn)) throw Error("ISO-MME test " + test.test_number + ": no channel list " + chn.string());
    const MmeFields list = parse_file(chn, false).fields;
    constexpr std::string_view prefix = "Name of channel ";
    for (const auto& [key, value] : list) {
        if (key.size() <= prefix.size() || !iequals(std::string_view(key).substr(0, prefix.size()), prefix))
            continue;
        const auto n = parse_number(std::string_view(key).substr(prefix.size()));
        // Channel files are numbered in three digits (<test>.001 to .999), ISO/TS 13499.
        if (!n || *n < 1 || *n > 999 || *n != std::floor(*n))
            throw Error(chn.string() + ": \"" + key + "\" does not end in a channel number (1 to 999)");
        const int number = static_cast<int>(*n);
        for (const auto& [other, name] : test.channel_list)
            if (other == number)
                throw Error(chn.string() + ": channel " + three_digits(number) + " is named twice (\"" + name + "\" and \"" +
                            value + "\"): each channel number names one channel file");
        test.channel_list.emplace_back(number, value);
    }
    if (const auto count = first_field(list, "Number of channels")) {
        const auto n = parse_number(*count);
        if (!n || *n != static_cast<double>(test.channel_list.size())) {
            throw Error(chn.string() + ": \"Number of channels\" says " + *count + " but " +
                        std::to_string(test.channel_list.size()) + " channels are named");
        }
    }
    return test;
}

MmeChannel read_mme_channel(const MmeTest& test, int number) {
    return read_channel(test, number, 0);
}

MmeChannel read_mme_channel(const MmeTest& test, std::string_view code) {
    for (const auto& [n, text] : test.channel_list)
        if (std::string_view(text).substr(0, 16) == code) return read_channel(test, n, 0);
    throw Error("ISO-MME test " + test.test_number + ": no channel " + std::string(code) +
                "; the channels are " + list_codes(test));
}

void write_mme(const fs::path& directory, const std::string& test_number,
               const MmeFields& test_fields, const std::vector<MmeChannel>& channels) {
    if (test_number.empty() || test_number.find_first_of("/\\.") != std::string::npos)
        throw Error("ISO-MME: the test number \"" + test_number + "\" must be a plain file stem");
    for (std::size_t i = 0; i < channels.size(); ++i) {
        const MmeChannel& c = channels[i];
        ChannelCode::parse(c.code.code);
        if (c.data.size() < 2 || !c.data.is_uniform()) {
            throw Error("ISO-MME write: channel " + std::to_string(i + 1) + " (" + c.code.code +
                        ") must have at least 2 uniform samples; resample it first");
        }
    }
    fs::create_directories(directory / "Channel");

    MmeFields header;
    const auto ensure = [&](std::string key, std::string value) {
        if (!first_field(test_fields, key)) header.emplace_back(std::move(key), std::move(value));
    };
    ensure("Data format", "ISO-MME");
    ensure("Version", "1.6");
    ensure("Test number", test_number);
    header.insert(header.end(), test_fields.begin(), test_fields.end());
    const fs::path mme = directory / (test_number + ".mme");
    std::ofstream out(mme);
    if (!out) throw Error("ISO-MME: cannot write " + mme.string());
    write_fields(out, header);
    if (!out) throw Error("ISO-MME: error while writing " + mme.string());

    MmeFields list{{"Instrumentation standard", "NOVALUE"},
                   {"Number of channels", std::to_string(channels.size())}};
    for (std::size_t i = 0; i < channels.size(); ++i) {
        list.emplace_back("Name of channel " + three_digits(static_cast<int>(i + 1)),
                          channels[i].code.code + " / " + (channels[i].name.empty() ? "NOVALUE" : channels[i].name));
    }
    const fs::path chn = directory / "Channel" / (test_number + ".chn");
    std::ofstream list_out(chn);
    if (!list_out) throw Error("ISO-MME: cannot write " + chn.string());
    write_fields(list_out, list);

    // Fields this writer owns: the channel's own copies of them are replaced.
    constexpr std::string_view owned[] = {"Channel code", "Name of the channel", "Unit",
                                          "Reference channel", "Reference channel name",
                                          "Time of first sample", "Sampling interval",
                                          "Number of samples"};
    for (std::size_t i = 0; i < channels.size(); ++i) {
        const MmeChannel& c = channels[i];
        MmeFields fields{{"Channel code", c.code.code},
                         {"Name of the channel", c.name.empty() ? "NOVALUE" : c.name}};
        for (const auto& f : c.fields) {
            const bool is_owned = std::any_of(std::begin(owned), std::end(owned),
                                              [&](std::string_view k) { return iequals(k, f.first); });
            if (!is_owned) fields.push_back(f);
        }
        fields.emplace_back("Unit", c.data.unit.empty() ? "NOVALUE" : c.data.unit);
        fields.emplace_back("Reference channel", "implicit");
        fields.emplace_back("Reference channel name", "NOVALUE");
        fields.emplace_back("Time of first sample", format_number(c.data.t.front()));
        fields.emplace_back("Sampling interval", format_number(c.data.dt()));
        fields.emplace_back("Number of samples", std::to_string(c.data.size()));
        const fs::path file = directory / "Channel" / (test_number + "." + three_digits(static_cast<int>(i + 1)));
        std::ofstream ch(file);
        if (!ch) throw Error("ISO-MME: cannot write " + file.string());
        write_fields(ch, fields);
        for (const double v : c.data.y) ch << format_number(v) << '\n';
        if (!ch) throw Error("ISO-MME: error while writing " + file.string());
    }
}

}  // namespace crushpad::core
