#pragma once
// The shipped study files (studies/*.toml), embedded in the binary at build time
// (cmake/embed_studies.cmake), and the start of a user's own study from the example of a kind.
#include <filesystem>
#include <string>
#include <vector>

namespace crushpad::studies {

struct ShippedStudy {
    std::string file;  ///< "seed_rigid_foam.toml"
    std::string text;
};

/// Every studies/*.toml of this build, by file name.
const std::vector<ShippedStudy>& shipped_studies();

/// The study kinds `crushpad new` can start, each with the shipped example it copies.
std::vector<std::pair<std::string, std::string>> starting_examples();

/// Writes NAME.toml of `kind` into `directory` from the kind's shipped example, with the model and
/// other study files it names (renamed NAME_..., the references rewritten), each headed by a
/// comment saying where it came from. Error for an unknown kind (with the kinds), a name that is
/// not file-safe, or a file that exists (nothing is overwritten). Returns the files written.
std::vector<std::filesystem::path> write_starting_study(const std::string& kind, const std::string& name,
                                                        const std::filesystem::path& directory);

}  // namespace crushpad::studies
