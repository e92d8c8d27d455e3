// crushpad hic: HIC of a measured or simulated head acceleration, with the picture for a report.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/cfc_filter.hpp"
#include "core/chart.hpp"
#include "core/hic.hpp"
#include "core/iso_mme.hpp"
#include "studies/runner/results/atomic_file.hpp"
#include "studies/runner/results/summary.hpp"
#include "core/channel_file.hpp"
#include "studies/runner/cli/cli_commands.hpp"
#include "studies/runner/cli/hic_window.hpp"

namespace crushpad::studies::cli {
namespace {

struct HicOptions {
    std::string file;
    std::string channel;
    std::string resultant;
    std::string unit;
    std::string cfc = "1000";
    std::string window = "none";
    bool json = false;
    std::string plot;
};

// The options of crushpad hic.
void declare(CLI::App& c, HicOptions& o) {
    c.add_option("file", o.file, "CSV file (first column time) or ISO-MME test (.mme file or directory)")->required();
    c.add_option("--channel", o.channel, "channel: CSV column name, or ISO-MME 16-character code or number");
    c.add_option("--resultant", o.resultant, "three channels X,Y,Z whose resultant is used");
    c.add_option("--unit", o.unit, "unit of the data when the file gives none (a unit in the file wins)")
        ->check(CLI::IsMember({"g", "m/s^2"}));
    c.add_option("--cfc", o.cfc, "SAE J211 filter class applied first: 1000, 600, 180, 60 or none")->capture_default_str();
    c.add_option("--window", o.window, "maximum HIC window: none, 36ms (HIC36) or 15ms (HIC15)")->capture_default_str();
    add_json_flag(c, o.json);
    c.add_option("--plot", o.plot, "draw the trace with the HIC window to FILE.png or FILE.svg");
}

std::vector<std::string> split_commas(const std::string& text) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const auto comma = text.find(',', start);
        parts.push_back(text.substr(start, comma - start));
        if (comma == std::string::npos) return parts;
        start = comma + 1;
    }
}

void require_complete(const core::TimeSeries& s) {
    for (std::size_t i = 0; i < s.size(); ++i)
        if (!std::isfinite(s.y[i]))
            throw Error("channel '" + s.name + "' has a missing sample (NOVALUE or nan) at t = " +
                        std::to_string(s.t[i]) + " s; HIC needs a complete record");
}

// An ISO-MME code whose last letter says the data are already filtered: filtering again
// attenuates more than the class allows (SAE J211 filters once). Said, not refused.
void note_prefiltered(const core::ChannelFile& file, const core::TimeSeries& s, std::optional<double> cfc, std::ostream& err) {
    if (!file.is_iso_mme() || !cfc || s.name.size() != 16) return;
    const core::ChannelCode code = core::ChannelCode::parse(s.name);
    if (const auto stored = code.cfc())
        err << "crushpad hic: note: channel " << s.name << " is already CFC " << *stored
            << " filtered (code letter '" << code.filter_class << "'); it is filtered again with CFC "
            << static_cast<int>(*cfc) << " (use --cfc none to take it as stored)\n";
}

// One component: read, convert to g, filter.
core::TimeSeries component(const core::ChannelFile& file, const std::string& selector, const HicOptions& o,
                           std::optional<double> cfc, std::ostream& err) {
    core::TimeSeries s = core::acceleration_in_g(file.channel(selector), o.unit);
    require_complete(s);
    note_prefiltered(file, s, cfc, err);
    if (cfc) s = core::cfc_filter(s, *cfc);
    return s;
}

void plot_hic(const core::TimeSeries& a, const core::HicResult& r, const std::string& label,
              const std::string& criterion, const std::string& file) {
    core::LineChart chart;
    chart.title = label + ": " + criterion + " = " + fmt("%.1f", r.hic);
    chart.x_label = "time (ms)";
    chart.y_label = "acceleration (g)";
    core::Series s;
    s.label = label;
    for (std::size_t i = 0; i < a.size(); ++i) {
        s.x.push_back(a.t[i] * 1e3);
        s.y.push_back(a.y[i]);
    }
    chart.series.push_back(std::move(s));
    chart.bands.push_back({r.t1 * 1e3, r.t2 * 1e3,
                           "HIC window " + fmt("%.2f", r.t1 * 1e3) + "-" + fmt("%.2f", r.t2 * 1e3) + " ms"});
    // Head room above the peak for the band's label; the value beside the window, on the side
    // with more room, so that neither covers the trace.
    const double top = a.max(), bottom = std::min(0.0, a.min());
    chart.y_range = std::make_pair(bottom, top + 0.3 * (top - bottom));
    const double t_first = a.t.front() * 1e3, t_last = a.t.back() * 1e3;
    const double right_room = t_last - r.t2 * 1e3, left_room = r.t1 * 1e3 - t_first;
    const double x = right_room >= left_room ? r.t2 * 1e3 + 0.5 * right_room : t_first + 0.5 * left_room;
    chart.annotations.push_back({x, bottom + 0.6 * (top - bottom), criterion + " = " + fmt("%.1f", r.hic)});
    write_atomically(file, [&](const std::filesystem::path& temp) { core::write_chart(chart, temp); });
}

int run_hic(const HicOptions& o, const Context& ctx) {
    const std::optional<double> cfc = parse_cfc(o.cfc, true);
    const double max_window = parse_hic_window(o.window);
    if (!o.channel.empty() && !o.resultant.empty())
        throw Error("give either --channel or --resultant, not both");
    if (!o.plot.empty()) {
        const std::string ext = std::filesystem::path(o.plot).extension().string();
        if (ext != ".png" && ext != ".svg")
            throw Error("--plot " + o.plot + ": give a file name ending in .png or .svg");
    }
    const core::ChannelFile file = core::ChannelFile::open(o.file);

    core::TimeSeries a;
    std::string label;
    if (!o.resultant.empty()) {
        const std::vector<std::string> names = split_commas(o.resultant);
        if (names.size() != 3 || std::any_of(names.begin(), names.end(), [](const auto& n) { return n.empty(); }))
            throw Error("--resultant \"" + o.resultant + "\": give three channels separated by commas, e.g. "
                        "--resultant head_ax,head_ay,head_az");
        a = core::resultant(component(file, names[0], o, cfc, ctx.err), component(file, names[1], o, cfc, ctx.err),
                            component(file, names[2], o, cfc, ctx.err), "resultant");
        label = "resultant(" + o.resultant + ")";
    } else {
        std::string selector = o.channel;
        if (selector.empty()) {
            const auto names = file.names();
            if (names.size() != 1) {
                std::string list;
                for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
                throw Error("'" + o.file + "' has " + std::to_string(names.size()) +
                            " channels; choose one with --channel NAME or three with --resultant X,Y,Z: " + list);
            }
            selector = names.front();
        }
        a = component(file, selector, o, cfc, ctx.err);
        label = a.name;
    }

    const core::HicResult r = core::hic(a, max_window);
    const std::string criterion = hic_window_criterion(max_window);
    const double peak = a.peak_abs();
    if (!o.plot.empty())
        plot_hic(a, r, label + (cfc ? ", CFC " + std::to_string(static_cast<int>(*cfc)) : ", unfiltered"), criterion,
                 o.plot);

    if (o.json) {
        nlohmann::json j = {{"hic", r.hic},
                            {"t1_s", r.t1},
                            {"t2_s", r.t2},
                            {"window", hic_window_label(max_window)},
                            {"cfc", cfc ? nlohmann::json(static_cast<int>(*cfc)) : nlohmann::json("none")},
                            {"channel", label},
                            {"peak_g", peak},
                            {"file", o.file}};
        if (!o.plot.empty()) j["plot"] = o.plot;
        ctx.out << j.dump() << "\n";
    } else {
        ctx.out << criterion << " = " << fmt("%.1f", r.hic) << "  (t1 = " << fmt("%.2f", r.t1 * 1e3)
                << " ms, t2 = " << fmt("%.2f", r.t2 * 1e3) << " ms, " << fmt("%.2f", r.window() * 1e3)
                << " ms; peak " << fmt("%.1f", peak) << " g; " << label << ", "
                << (cfc ? "CFC " + std::to_string(static_cast<int>(*cfc)) : std::string("unfiltered")) << ")\n";
        if (!o.plot.empty()) ctx.out << "plot: " << o.plot << "\n";
    }
    return 0;
}

}  // namespace

Command add_hic(CLI::App& app, const Context& ctx) {
    return subcommand(app, ctx, "hic", "HIC of a head acceleration channel (CSV or ISO-MME)", declare, run_hic);
}

}  // namespace crushpad::studies::cli
