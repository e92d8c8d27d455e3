#include "studies/runner/kinds/model_study.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/results/version.hpp"

namespace crushpad::studies {
namespace {

// The text a value was given as ("10 cm") is not its meaning (0.1 m): drop it, at every depth.
void drop_given_text(nlohmann::json& j) {
    if (j.is_object()) {
        j.erase("given");
        for (auto& [key, value] : j.items()) drop_given_text(value);
    } else if (j.is_array()) {
        for (auto& value : j) drop_given_text(value);
    }
}

}  // namespace

ModelStudy load_model_study(const std::filesystem::path& file) {
    ModelStudy m;
    m.file = file;
    m.study = load_study(file);
    if (m.study.kind == nullptr || !m.study.kind->model) {
        std::string kinds;
        for (const StudyKind& k : study_kinds())
            if (k.model) kinds += (kinds.empty() ? "" : ", ") + k.name;
        throw Error(file.string() + " is a " + (m.study.kind ? m.study.kind->name : std::string("?")) +
                    " study, not a model; a model study is one of: " + kinds);
    }
    m.model = m.study.kind->model(m.study);
    // The model's meaning, not its text: every value parsed and in SI (a comment, a reordering or
    // "10 cm" for "0.1 m" changes nothing), and the binary that computes it.
    nlohmann::json meaning = m.study.values.to_json();
    drop_given_text(meaning);
    const std::string text = meaning.dump() + "\n" + crushpad_version() + " " + crushpad_build_type();
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    m.fingerprint = hex;
    return m;
}

ModelKey ModelStudy::key(const std::string& path) const {
    core::ParameterInfo info;
    try {
        info = model->parameter(path);
    } catch (const core::ParameterError& e) {
        throw Error("'" + path + "' " + e.problem());
    }
    if (!info.numeric())
        throw Error("'" + path + "' is " + core::type_name(info.type) +
                    "; a case can set only a number, an integer or a quantity (E, yield_stress, thickness, "
                    "element_size, velocity, mass, a joint stiffness...)");
    return {path, info.dimension, info.type == core::ValueType::Integer, info.doc};
}

Error case_error(const std::string& label, const core::ParameterError& e) {
    return Error(label + ": key '" + e.key() + "': " + e.problem());
}

void check_model_fingerprints(const std::filesystem::path& file,
                              const std::vector<std::pair<std::string, std::string>>& name_and_fingerprint) {
    std::string expected;
    for (const auto& [name, print] : name_and_fingerprint) expected += name + " " + print + "\n";
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        std::filesystem::create_directories(file.parent_path());
        std::ofstream out(file, std::ios::binary);
        out << expected;
        if (!out) throw Error(file.string() + ": cannot write the model fingerprints");
        return;
    }
    std::ostringstream stored;
    stored << in.rdbuf();
    if (stored.str() == expected) return;
    throw Error(file.parent_path().string() + " holds results of another version of the model(s) or of crushpad: stored\n" + stored.str() +
                "now\n" + expected + "they are kept as they are; to compute this version, run with --out NEW_DIR");
}

}  // namespace crushpad::studies
