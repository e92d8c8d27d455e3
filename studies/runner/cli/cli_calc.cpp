// crushpad crush and crushpad pendulum: the seed's two hand formulas (eq. 3.4 and eq. 4.1).
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/crush.hpp"
#include "studies/runner/cli/cli_commands.hpp"
#include "studies/runner/results/summary.hpp"
#include "studies/runner/cli/hic_window.hpp"

namespace crushpad::studies::cli {
namespace {

struct CrushOptions {
    std::string velocity;
    double hic = 1000.0;
    std::string window = "none";
    bool json = false;
};

// The options of crushpad crush.
void declare(CLI::App& c, CrushOptions& o) {
    c.add_option("--velocity", o.velocity, "impact velocity with a unit, e.g. \"36 ft/s\"")->required();
    c.add_option("--hic", o.hic, "HIC limit (1000 adult, 1200 child)")->capture_default_str();
    c.add_option("--window", o.window, "maximum HIC window: none, 36ms or 15ms")->capture_default_str();
    add_json_flag(c, o.json);
}

int run_crush(const CrushOptions& o, const Context& ctx) {
    const double v = option_quantity("--velocity", o.velocity, core::Dimension::Velocity);
    if (!(v > 0.0)) throw Error("--velocity \"" + o.velocity + "\": the impact velocity must be positive");
    if (!(o.hic > 0.0) || !std::isfinite(o.hic))
        throw Error("--hic " + fmt("%g", o.hic) + ": the HIC limit must be positive (1000 adult, 1200 child)");
    const double w = parse_hic_window(o.window);
    const core::IdealStop stop = core::ideal_stop(v, o.hic, w);
    if (o.json) {
        ctx.out << nlohmann::json{{"crush_m", stop.crush},
                                  {"crush_in", stop.crush / core::inch_in_metre},
                                  {"duration_s", stop.duration},
                                  {"acceleration_g", stop.acceleration_g},
                                  {"velocity_m_s", v},
                                  {"hic_limit", o.hic},
                                  {"window", hic_window_label(w)}}
                       .dump()
                << "\n";
    } else {
        ctx.out << "minimum crush " << fmt("%.4f", stop.crush) << " m (" << fmt("%.2f", stop.crush / core::inch_in_metre)
                << " in) to stop " << fmt("%.3f", v) << " m/s (" << fmt("%.1f", v / core::foot_in_metre)
                << " ft/s) within " << hic_window_criterion(w) << " " << fmt("%g", o.hic) << ": a "
                << fmt("%.1f", stop.duration * 1e3) << " ms pulse at " << fmt("%.1f", stop.acceleration_g)
                << " g (ideal padding, seed eq. 3.4)\n";
    }
    return 0;
}

struct PendulumOptions {
    std::string length, angle, velocity;
    bool json = false;
};

// The options of crushpad pendulum.
void declare(CLI::App& c, PendulumOptions& o) {
    c.add_option("--length", o.length, "pendulum length with a unit, e.g. \"19 ft\"")->required();
    c.add_option("--angle", o.angle, "release angle from the vertical, e.g. \"30 deg\"");
    c.add_option("--velocity", o.velocity, "wanted impact velocity, e.g. \"36 ft/s\" (gives the angle)");
    add_json_flag(c, o.json);
}

int run_pendulum(const PendulumOptions& o, const Context& ctx) {
    if (o.angle.empty() == o.velocity.empty())
        throw Error("give exactly one of --angle (to get the impact velocity) or --velocity (to get the release angle)");
    const double length = option_quantity("--length", o.length, core::Dimension::Length);
    double angle = 0.0, velocity = 0.0;
    if (!o.angle.empty()) {
        angle = option_quantity("--angle", o.angle, core::Dimension::Angle);
        velocity = core::pendulum_velocity(length, angle);
    } else {
        velocity = option_quantity("--velocity", o.velocity, core::Dimension::Velocity);
        angle = core::pendulum_angle(length, velocity);
    }
    const double deg = angle * 180.0 / core::pi;
    if (o.json) {
        ctx.out << nlohmann::json{{"length_m", length},
                                  {"angle_rad", angle},
                                  {"angle_deg", deg},
                                  {"velocity_m_s", velocity},
                                  {"velocity_ft_s", velocity / core::foot_in_metre}}
                       .dump()
                << "\n";
    } else {
        ctx.out << "pendulum " << fmt("%.4f", length) << " m (" << fmt("%.2f", length / core::foot_in_metre)
                << " ft) released at " << fmt("%.3f", deg) << " deg: impact velocity " << fmt("%.4f", velocity)
                << " m/s (" << fmt("%.3f", velocity / core::foot_in_metre) << " ft/s) (seed eq. 4.1)\n";
    }
    return 0;
}

}  // namespace

Command add_crush(CLI::App& app, const Context& ctx) {
    return subcommand(app, ctx, "crush", "minimum crush of an ideal padding for a HIC limit (seed eq. 3.4)", declare, run_crush);
}

Command add_pendulum(CLI::App& app, const Context& ctx) {
    return subcommand(app, ctx, "pendulum", "pendulum impact velocity or release angle (seed eq. 4.1)", declare, run_pendulum);
}

}  // namespace crushpad::studies::cli
