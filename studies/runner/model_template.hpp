#pragma once
// A model study file (head_impact, ...) that a sweep varies: the study is read and validated once,
// and each case sets some of its numeric keys ("padding.layers[1].E", "headform.velocity") to new
// values and is validated again, so a case is exactly what that study file would be with those
// lines changed, with every check of its kind. Items of a table array are numbered from 1, as in
// the messages of the study files.
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/units.hpp"
#include "studies/runner/study_file.hpp"

namespace crushpad::studies {

/// A numeric key of a model that a case may set.
struct ModelKey {
    std::string path;  ///< as given, e.g. "padding.layers[1].yield_stress"
    core::Dimension dimension = core::Dimension::Dimensionless;
    bool integer = false;
    std::string doc;   ///< the schema's line for it
};

class ModelTemplate {
public:
    /// Loads and validates the model study (Error as load_study gives it).
    explicit ModelTemplate(const std::filesystem::path& file);
    ~ModelTemplate();
    ModelTemplate(ModelTemplate&&) noexcept;

    const StudyFile& base() const { return base_; }
    const std::filesystem::path& file() const { return file_; }

    /// The numeric key at `path`; Error saying what is wrong and which keys are valid.
    ModelKey key(const std::string& path) const;

    /// The model's value of a key (its default when the file leaves it out); Error when the
    /// file leaves out an optional key that has no default.
    double base_value(const ModelKey& key) const;

    /// A fingerprint of the model file's text (FNV-1a, 16 hex digits): stored results computed
    /// with another text are not reused.
    const std::string& fingerprint() const { return fingerprint_; }

    /// The study with these keys set (SI values), validated; its messages name `label` as the file.
    StudyFile with(const std::vector<std::pair<ModelKey, double>>& values, const std::string& label) const;

private:
    struct Document;
    std::filesystem::path file_;
    StudyFile base_;
    std::unique_ptr<Document> doc_;
    std::string fingerprint_;
};

/// Keeps results computed with one version of the models from being reused with another: writes
/// `file` with one "name fingerprint" line per model when it is missing, and throws Error naming
/// the model that changed when it differs (delete the result directory, or run with --out).
void check_model_fingerprints(const std::filesystem::path& file,
                              const std::vector<std::pair<std::string, std::string>>& name_and_fingerprint);

}  // namespace crushpad::studies
