#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <regex>

#include "core/error.hpp"
#include "core/parameters.hpp"
#include "studies/runner/cli/shipped_studies.hpp"
#include "studies/runner/results/version.hpp"

namespace crushpad::studies {

std::vector<std::pair<std::string, std::string>> starting_examples() {
    return {{"calibrate", "calibrate_time_history_example.toml"},
            {"crush_chart", "crush_chart.toml"},
            {"doe", "sled_cushion_sweep.toml"},
            {"head_impact", "seed_ideal_padding.toml"},
            {"mesh_convergence", "seed_cosmos_replica.toml"},
            {"optimize", "optimize_adult_seat.toml"},
            {"pendulum_rig", "seed_pendulum_rig.toml"},
            {"seat_sled", "seat_sled_26g_60pitch.toml"},
            {"seat_structure", "seed_seat_structure.toml"},
            {"sled", "seed_hybrid2_19g_60pitch.toml"}};
}

namespace {

const ShippedStudy* shipped(const std::string& file) {
    for (const ShippedStudy& s : shipped_studies())
        if (s.file == file) return &s;
    return nullptr;
}

std::string stem(const std::string& file) { return file.substr(0, file.size() - 5); }  // without ".toml"

// The shipped study files a text names ("x_model.toml", "seed_seat_structure.toml").
std::vector<std::string> named_files(const std::string& text) {
    std::vector<std::string> out;
    static const std::regex quoted("\"([A-Za-z0-9_.-]+\\.toml)\"");
    for (std::sregex_iterator it(text.begin(), text.end(), quoted), end; it != end; ++it)
        if (shipped((*it)[1]) && std::find(out.begin(), out.end(), (*it)[1].str()) == out.end()) out.push_back((*it)[1]);
    return out;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

}  // namespace

std::vector<std::filesystem::path> write_starting_study(const std::string& kind, const std::string& name,
                                                        const std::filesystem::path& directory) {
    std::string example, kinds;
    for (const auto& [k, file] : starting_examples()) {
        kinds += (kinds.empty() ? "" : ", ") + k;
        if (k == kind) example = file;
    }
    if (example.empty()) {
        std::vector<std::string> names;
        for (const auto& e : starting_examples()) names.push_back(e.first);
        const std::string near = core::nearest(kind, names);
        throw Error("\"" + kind + "\" is not a study kind" + (near.empty() ? "" : "; did you mean \"" + near + "\"?") +
                    " (kinds: " + kinds + ")");
    }
    if (name.empty() || !std::all_of(name.begin(), name.end(), [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
        }))
        throw Error("the study name \"" + name + "\" must be letters, digits, '_' and '-' (it names the file and results/<name>/)");
    // The example and every shipped file it names, at any depth; each renamed after NAME.
    std::vector<std::string> files = {example};
    for (std::size_t i = 0; i < files.size(); ++i)
        for (const std::string& f : named_files(shipped(files[i])->text))
            if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
    std::map<std::string, std::string> renamed;
    const std::string base = stem(example);
    for (const std::string& f : files)
        renamed[f] = f == example ? name + ".toml"
                     : f.rfind(base, 0) == 0 ? name + f.substr(base.size())
                                             : name + "_" + f;
    std::vector<std::filesystem::path> written;
    for (const std::string& f : files) {
        const std::filesystem::path target = directory / renamed[f];
        if (std::filesystem::exists(target))
            throw Error(target.string() + " exists; crushpad new overwrites nothing: choose another name or folder");
    }
    std::filesystem::create_directories(directory);
    for (const std::string& f : files) {
        std::string text = shipped(f)->text;
        for (const auto& [from, to] : renamed) {
            text = replace_all(text, "\"" + from + "\"", "\"" + to + "\"");
            text = replace_all(text, "studies/" + from, (directory / to).string());  // "Run: crushpad run studies/x.toml"
        }
        text = replace_all(text, "name = \"" + stem(f) + "\"", "name = \"" + stem(renamed[f]) + "\"");
        const std::string header = "# Written by `crushpad new " + kind + " " + name + "` (crushpad " + crushpad_version() +
                                   ") from the shipped study studies/" + f + ".\n# Edit it for your case: " +
                                   "`crushpad schema` lists every key with its unit, default and valid range.\n\n";
        const std::filesystem::path target = directory / renamed[f];
        std::ofstream out(target, std::ios::binary);
        out << header << text;
        out.close();
        if (!out) throw Error(target.string() + ": could not be written (disk full or no permission?)");
        written.push_back(target);
    }
    return written;
}

}  // namespace crushpad::studies
