// crushpad new KIND NAME: a starting study of a kind, copied from its shipped example.
#include "studies/runner/cli/cli_commands.hpp"
#include "studies/runner/cli/shipped_studies.hpp"

namespace crushpad::studies::cli {
namespace {

struct NewOptions {
    std::string kind, name, directory = ".";
};

void declare_new(CLI::App& c, NewOptions& o) {
    std::string kinds;
    for (const auto& [k, file] : starting_examples()) kinds += (kinds.empty() ? "" : ", ") + k;
    c.add_option("kind", o.kind, "the study kind: " + kinds)->required();
    c.add_option("name", o.name, "the study's name: the file NAME.toml and its results/NAME/")->required();
    c.add_option("--dir", o.directory, "the folder to write into (default: the current one)");
}

int run_new(const NewOptions& o, const Context& ctx) {
    const auto files = write_starting_study(o.kind, o.name, o.directory);
    for (const auto& f : files) ctx.out << "wrote " << f.string() << "\n";
    ctx.out << "run it: crushpad run " << files.front().string() << "\n";
    return 0;
}

}  // namespace

Command add_new(CLI::App& app, const Context& ctx) {
    return subcommand(app, ctx, "new", "write a starting study of a kind (a copy of its shipped example) to edit", declare_new,
                      run_new);
}

}  // namespace crushpad::studies::cli
