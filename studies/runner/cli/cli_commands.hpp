#pragma once
// Internal to the CLI: each subcommand registers its options on the app and returns the function
// that runs it once the arguments are parsed.
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

#include "core/error.hpp"

#include "core/units.hpp"

namespace crushpad::studies::cli {

struct Context {
    std::ostream& out;
    std::ostream& err;
    bool err_is_terminal = false;  ///< progress is shown only on a terminal
};

/// A registered subcommand and what runs it (returns the exit code; may throw).
struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;
};

/// Registers the subcommand `name` whose parsed values live in one Options struct: `declare(c, o)`
/// adds the subcommand's options, bound to the fields of `o`; the command runs `run(o, ctx)`.
template <class Options>
Command subcommand(CLI::App& app, const Context& ctx, const std::string& name, const std::string& description,
                   void (*declare)(CLI::App&, Options&), int (*run)(const Options&, const Context&)) {
    auto options = std::make_shared<Options>();
    CLI::App* c = app.add_subcommand(name, description);
    declare(*c, *options);
    return {c, [options, run, &ctx] { return run(*options, ctx); }};
}

/// The --json flag of the calculators: print one JSON object instead of text.
inline void add_json_flag(CLI::App& c, bool& json) { c.add_flag("--json", json, "print one JSON object"); }

Command add_hic(CLI::App& app, const Context& ctx);
Command add_crush(CLI::App& app, const Context& ctx);
Command add_pendulum(CLI::App& app, const Context& ctx);
Command add_filter(CLI::App& app, const Context& ctx);
Command add_run(CLI::App& app, const Context& ctx);
Command add_schema(CLI::App& app, const Context& ctx);
Command add_new(CLI::App& app, const Context& ctx);

/// A quantity option's value in SI; Error naming the option, the text and the accepted units.
double option_quantity(const std::string& option, const std::string& text, core::Dimension dimension);

/// A channel frequency class: 1000, 600, 180 or 60, or nullopt for "none" (when allowed).
std::optional<double> parse_cfc(const std::string& text, bool allow_none);

}  // namespace crushpad::studies::cli
