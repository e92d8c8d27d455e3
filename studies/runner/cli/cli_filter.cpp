// crushpad filter: SAE J211 CFC filtering of test channels into a CSV file.

#include "core/cfc_filter.hpp"
#include "core/csv.hpp"
#include "studies/runner/results/atomic_file.hpp"
#include "core/channel_file.hpp"
#include "studies/runner/cli/cli_commands.hpp"

namespace crushpad::studies::cli {
namespace {

struct FilterOptions {
    std::string file;
    std::string cfc = "1000";
    std::vector<std::string> channels;
    std::string output;
};

// The options of crushpad filter.
void declare(CLI::App& c, FilterOptions& o) {
    c.add_option("file", o.file, "CSV file or ISO-MME test (.mme file or directory)")->required();
    c.add_option("--cfc", o.cfc, "channel frequency class: 1000, 600, 180 or 60")->capture_default_str();
    c.add_option("--channel", o.channels, "channels to filter (repeat the option; default: all)");
    c.add_option("-o,--output", o.output, "output CSV (default: <input stem>_cfc<CFC>.csv)");
}

int run_filter(const FilterOptions& o, const Context& ctx) {
    const double cfc = *parse_cfc(o.cfc, false);
    const core::ChannelFile file = core::ChannelFile::open(o.file);
    const std::vector<std::string> selected = o.channels.empty() ? file.names() : o.channels;
    if (selected.empty()) throw Error("'" + o.file + "' has no channels to filter");
    std::vector<core::TimeSeries> filtered;
    for (const std::string& name : selected) {
        const core::TimeSeries raw = file.channel(name);
        try {
            filtered.push_back(core::cfc_filter(raw, cfc));
        } catch (const Error& e) {
            throw Error("channel '" + raw.name + "': " + e.what());
        }
    }
    const std::filesystem::path in(o.file);
    const std::filesystem::path out = o.output.empty()
        ? std::filesystem::path(in.stem().string() + "_cfc" + o.cfc + ".csv")
        : std::filesystem::path(o.output);
    write_atomically(out, [&](const std::filesystem::path& temp) { core::write_csv_channels(temp, filtered); });
    ctx.out << "wrote " << out.string() << ": " << filtered.size() << " channel" << (filtered.size() == 1 ? "" : "s")
            << " filtered with CFC " << o.cfc << "\n";
    return 0;
}

}  // namespace

Command add_filter(CLI::App& app, const Context& ctx) {
    return subcommand(app, ctx, "filter",
                      "SAE J211 CFC filtering of channels (CSV or ISO-MME) into a CSV file", declare, run_filter);
}

}  // namespace crushpad::studies::cli
