#include "studies/runner/cli/cli.hpp"
#include "studies/runner/results/version.hpp"

#include <unistd.h>

#include <iostream>
#include <vector>

#include "core/error.hpp"
#include "studies/runner/cli/cli_commands.hpp"

namespace crushpad::studies {
namespace cli {

double option_quantity(const std::string& option, const std::string& text, core::Dimension dimension) {
    try {
        return core::parse_quantity(text, dimension);
    } catch (const Error& e) {
        throw Error(option + " \"" + text + "\": " + e.what());
    }
}

std::optional<double> parse_cfc(const std::string& text, bool allow_none) {
    if (allow_none && (text == "none" || text == "NONE")) return std::nullopt;
    for (int cfc : {1000, 600, 180, 60})
        if (text == std::to_string(cfc)) return cfc;
    throw Error("--cfc " + text + ": not a channel frequency class; use 1000, 600, 180 or 60" +
                std::string(allow_none ? ", or none for unfiltered data" : ""));
}

}  // namespace cli

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
    try {
        const cli::Context ctx{out, err, &err == &std::cerr && ::isatty(STDERR_FILENO) == 1};
        CLI::App app{"crushpad: crash padding and occupant protection (FAR 23.562 / 25.562)", "crushpad"};
        app.require_subcommand(1);
        app.set_version_flag("--version", std::string("crushpad ") + crushpad_version() + " (" + crushpad_build_type() + " build)",
                             "print the version (git describe at build time) and the build type, and exit");
        app.footer("Run 'crushpad COMMAND --help' for the options of a command.");
        std::vector<cli::Command> commands;
        for (auto add : {cli::add_hic, cli::add_crush, cli::add_pendulum, cli::add_filter, cli::add_run,
                         cli::add_schema, cli::add_new})
            commands.push_back(add(app, ctx));
        try {
            app.parse(argc, argv);
        } catch (const CLI::ParseError& e) {
            return app.exit(e, out, err);
        }
        for (const cli::Command& command : commands) {
            if (!command.app->parsed()) continue;
            try {
                return command.run();
            } catch (const std::exception& e) {
                err << "crushpad " << command.app->get_name() << ": error: " << e.what() << "\n";
                return 1;
            }
        }
        err << "crushpad: no command given; run 'crushpad --help'\n";
        return 1;
    } catch (const std::exception& e) {
        err << "crushpad: error: " << e.what() << "\n";
        return 1;
    } catch (...) {
        err << "crushpad: unexpected error\n";
        return 1;
    }
}

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    std::vector<const char*> argv{"crushpad"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    return run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
}

}  // namespace crushpad::studies
