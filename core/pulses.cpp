// Triangular FAR sled pulses and the check of a measured pulse.
//
// Values of 14 CFR 23.562(b) and 25.562(b) (minimum velocity change, minimum peak floor
// deceleration, the latest time of the peak after impact):
//   23.562(b)(1) 31 ft/s; first row 19 g by 0.05 s, other rows 15 g by 0.06 s; airplane pitched
//                up 60 deg to the (downward) impact vector, no yaw.
//   23.562(b)(2) 42 ft/s; first row 26 g by 0.05 s, other rows 21 g by 0.06 s; yawed 10 deg.
//   25.562(b)(1) 35 ft/s, 14 g by 0.08 s; longitudinal axis canted 30 deg down from the
//                horizontal, i.e. 60 deg between it and the vertical impact vector: the 60 deg
//                pitch of the seat on a horizontal sled.
//   25.562(b)(2) 44 ft/s, 16 g by 0.09 s; yawed 10 deg.
// (Part 23 after amendment 23-64 states these through 23.2270 and accepted means of compliance;
// the numbers are those of the former 23.562.)
#include "core/pulses.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "core/units.hpp"

namespace crushpad::core {

double SledPulse::fall_time() const { return 2.0 * delta_v / peak - time_to_peak; }

double SledPulse::acceleration(double t) const {
    if (t <= 0.0) return 0.0;
    if (t <= time_to_peak) return peak * t / time_to_peak;
    const double end = duration();
    if (t >= end) return 0.0;
    return peak * (end - t) / fall_time();
}

TimeSeries SledPulse::sample(double dt, double length) const {
    if (!(dt > 0.0) || !std::isfinite(dt)) {
        std::ostringstream os;
        os << "SledPulse::sample: dt must be > 0 s, got " << dt;
        throw Error(os.str());
    }
    if (length < 0.0) length = 1.2 * duration();
    const auto steps = static_cast<std::size_t>(std::ceil(length / dt - 1e-9));
    TimeSeries s;
    s.name = name;
    s.unit = std::string("g");  // GCC 12 warns falsely (-Wrestrict) on = "g"
    s.t.reserve(steps + 1);
    s.y.reserve(steps + 1);
    for (std::size_t k = 0; k <= steps; ++k) {
        const double t = static_cast<double>(k) * dt;
        s.t.push_back(t);
        s.y.push_back(acceleration(t) / standard_gravity);
    }
    return s;
}

SledPulse triangular_pulse(std::string name, double peak, double time_to_peak, double delta_v,
                           double pitch, double yaw) {
    auto positive = [&](const char* field, double value, const char* unit) {
        if (!(value > 0.0) || !std::isfinite(value)) {
            std::ostringstream os;
            os << "triangular_pulse '" << name << "': " << field << " must be > 0 " << unit
               << ", got " << value;
            throw Error(os.str());
        }
    };
    positive("peak", peak, "m/s^2");
    positive("time_to_peak", time_to_peak, "s");
    positive("delta_v", delta_v, "m/s");
    SledPulse p{std::move(name), peak, time_to_peak, delta_v, pitch, yaw};
    if (!(p.fall_time() > 0.0)) {
        std::ostringstream os;
        os << "triangular_pulse '" << p.name << "': delta_v " << delta_v
           << " m/s is too small for a rise of " << time_to_peak << " s to " << peak
           << " m/s^2; it must exceed peak * time_to_peak / 2 = " << 0.5 * peak * time_to_peak
           << " m/s";
        throw Error(os.str());
    }
    return p;
}

SledPulse far_pulse(FarTest test) {
    const double g = standard_gravity, fps = foot_in_metre, deg = pi / 180.0;
    switch (test) {
        case FarTest::Part23_b1_FirstRow:
            return triangular_pulse("14 CFR 23.562(b)(1) first row", 19 * g, 0.05, 31 * fps, 60 * deg);
        case FarTest::Part23_b1_Other:
            return triangular_pulse("14 CFR 23.562(b)(1) other rows", 15 * g, 0.06, 31 * fps, 60 * deg);
        case FarTest::Part23_b2_FirstRow:
            return triangular_pulse("14 CFR 23.562(b)(2) first row", 26 * g, 0.05, 42 * fps, 0, 10 * deg);
        case FarTest::Part23_b2_Other:
            return triangular_pulse("14 CFR 23.562(b)(2) other rows", 21 * g, 0.06, 42 * fps, 0, 10 * deg);
        case FarTest::Part25_b1:
            return triangular_pulse("14 CFR 25.562(b)(1)", 14 * g, 0.08, 35 * fps, 60 * deg);
        case FarTest::Part25_b2:
            return triangular_pulse("14 CFR 25.562(b)(2)", 16 * g, 0.09, 44 * fps, 0, 10 * deg);
    }
    throw Error("far_pulse: unknown test");
}

PulseCheck check_pulse(const TimeSeries& measured, const SledPulse& required,
                       double onset_threshold_g) {
    double to_si = 0.0;
    if (measured.unit == "g") {
        to_si = standard_gravity;
    } else if (measured.unit == "m/s^2") {
        to_si = 1.0;
    } else {
        throw Error("check_pulse: channel '" + measured.name + "' is in '" + measured.unit +
                    "'; a sled pulse must be in g or m/s^2");
    }
    require_channel_samples(measured, "check_pulse");
    const auto& t = measured.t;
    const auto& y = measured.y;
    if (!(onset_threshold_g > 0.0)) {
        throw Error("check_pulse: onset_threshold_g must be > 0 g");
    }
    PulseCheck c;
    const double threshold = onset_threshold_g * standard_gravity;
    std::size_t peak_index = 0;
    double onset = NAN;
    for (std::size_t k = 0; k < y.size(); ++k) {
        const double a = y[k] * to_si;
        if (k > 0) c.delta_v += 0.5 * (y[k - 1] + y[k]) * to_si * (t[k] - t[k - 1]);
        if (a > y[peak_index] * to_si) peak_index = k;
        if (std::isnan(onset) && a > threshold) {
            const double previous = k > 0 ? y[k - 1] * to_si : a;
            onset = k > 0 && previous < threshold
                        ? t[k - 1] + (threshold - previous) / (a - previous) * (t[k] - t[k - 1])
                        : t[k];
        }
    }
    if (std::isnan(onset)) {
        std::ostringstream os;
        os << "check_pulse: channel '" << measured.name << "' never exceeds the onset threshold of "
           << onset_threshold_g << " g";
        throw Error(os.str());
    }
    c.peak = y[peak_index] * to_si;
    c.time_to_peak = t[peak_index] - onset;
    c.delta_v_ok = c.delta_v >= required.delta_v;
    c.peak_ok = c.peak >= required.peak;
    c.time_to_peak_ok = c.time_to_peak <= required.time_to_peak;

    auto line = [](const char* what, double value, double need, const char* relation, double scale,
                   const char* unit, bool ok) {
        char buffer[200];
        std::snprintf(buffer, sizeof buffer, "%s %.4g %s %s required %.4g %s: %s", what,
                      value * scale, unit, relation, need * scale, unit, ok ? "ok" : "FAIL");
        return std::string(buffer);
    };
    c.messages.push_back(line("velocity change", c.delta_v, required.delta_v, ">=",
                              1.0 / foot_in_metre, "ft/s", c.delta_v_ok));
    c.messages.push_back(line("peak deceleration", c.peak, required.peak, ">=",
                              1.0 / standard_gravity, "g", c.peak_ok));
    c.messages.push_back(line("time to peak", c.time_to_peak, required.time_to_peak, "<=", 1.0,
                              "s", c.time_to_peak_ok));
    return c;
}

}  // namespace crushpad::core
