#include "core/time_series.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"

namespace crushpad::core {
namespace {

std::string label(const TimeSeries& s) {
    return "time series \"" + s.name + "\"";
}

void require_samples(const TimeSeries& s, std::size_t minimum, std::string_view operation) {
    if (s.size() < minimum) {
        throw Error(label(s) + ": " + std::string(operation) + " needs at least " +
                    std::to_string(minimum) + " sample" + (minimum == 1 ? "" : "s") + ", it has " +
                    std::to_string(s.size()));
    }
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

}  // namespace

TimeSeries::TimeSeries(std::string name_, std::string unit_, std::vector<double> t_,
                       std::vector<double> y_)
    : name(std::move(name_)), unit(std::move(unit_)), t(std::move(t_)), y(std::move(y_)) {
    if (t.size() != y.size()) {
        throw Error(label(*this) + ": " + std::to_string(t.size()) + " times but " +
                    std::to_string(y.size()) + " values; they must have the same length");
    }
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (!std::isfinite(t[i]))
            throw Error(label(*this) + ": time " + std::to_string(i) + " is not finite");
        if (i > 0 && !(t[i] > t[i - 1])) {
            throw Error(label(*this) + ": times must increase strictly, but t[" +
                        std::to_string(i) + "] = " + number(t[i]) + " s follows t[" +
                        std::to_string(i - 1) + "] = " + number(t[i - 1]) + " s");
        }
    }
}

TimeSeries TimeSeries::uniform(std::string name, std::string unit, double t0, double dt,
                               std::vector<double> y) {
    if (!(dt > 0.0) || !std::isfinite(dt)) {
        throw Error("time series \"" + name + "\": the sample interval must be positive, got dt = " +
                    number(dt) + " s");
    }
    std::vector<double> t(y.size());
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = t0 + static_cast<double>(i) * dt;
    return TimeSeries(std::move(name), std::move(unit), std::move(t), std::move(y));
}

bool TimeSeries::is_uniform(double rel_tol) const {
    if (t.size() < 2) return false;
    const double h = t[1] - t[0];
    for (std::size_t i = 2; i < t.size(); ++i)
        if (std::abs((t[i] - t[i - 1]) - h) > rel_tol * h) return false;
    return true;
}

double TimeSeries::dt() const {
    require_samples(*this, 2, "a sample interval");
    if (!is_uniform()) {
        throw Error(label(*this) + " is not uniformly sampled (first step " + number(t[1] - t[0]) +
                    " s); resample it with resampled(dt) first");
    }
    // The mean step is the best estimate of the interval when times carry rounding.
    return (t.back() - t.front()) / static_cast<double>(t.size() - 1);
}

double TimeSeries::at(double time) const {
    require_samples(*this, 1, "interpolation");
    if (time <= t.front()) return y.front();
    if (time >= t.back()) return y.back();
    const auto it = std::upper_bound(t.begin(), t.end(), time);
    const std::size_t i = static_cast<std::size_t>(it - t.begin());  // t[i-1] <= time < t[i]
    const double w = (time - t[i - 1]) / (t[i] - t[i - 1]);
    return y[i - 1] + w * (y[i] - y[i - 1]);
}

TimeSeries TimeSeries::resampled(double step) const {
    require_samples(*this, 2, "resampling");
    if (!(step > 0.0) || !std::isfinite(step))
        throw Error(label(*this) + ": the resampling step must be positive, got " + number(step) + " s");
    const double span = t.back() - t.front();
    // Grid points up to the last sample, allowing rounding of span/step.
    const auto n = static_cast<std::size_t>(std::floor(span / step * (1.0 + 1e-12) + 1e-9)) + 1;
    std::vector<double> values(n);
    for (std::size_t i = 0; i < n; ++i) values[i] = at(t.front() + static_cast<double>(i) * step);
    return uniform(name, unit, t.front(), step, std::move(values));
}

TimeSeries TimeSeries::integrated(std::string new_unit, double initial) const {
    require_samples(*this, 1, "integration");
    std::vector<double> out(y.size());
    out[0] = initial;
    for (std::size_t i = 1; i < y.size(); ++i)
        out[i] = out[i - 1] + 0.5 * (t[i] - t[i - 1]) * (y[i] + y[i - 1]);
    return TimeSeries(name, std::move(new_unit), t, std::move(out));
}

TimeSeries TimeSeries::differentiated(std::string new_unit) const {
    require_samples(*this, 2, "differentiation");
    const std::size_t n = y.size();
    std::vector<double> out(n);
    out[0] = (y[1] - y[0]) / (t[1] - t[0]);
    out[n - 1] = (y[n - 1] - y[n - 2]) / (t[n - 1] - t[n - 2]);
    // Interior: the derivative of the parabola through three samples, second order also when the
    // steps differ (it reduces to (y[i+1] - y[i-1]) / 2h on a uniform grid).
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = t[i] - t[i - 1];
        const double h1 = t[i + 1] - t[i];
        out[i] = (h0 * h0 * (y[i + 1] - y[i]) + h1 * h1 * (y[i] - y[i - 1])) / (h0 * h1 * (h0 + h1));
    }
    return TimeSeries(name, std::move(new_unit), t, std::move(out));
}

TimeSeries TimeSeries::cropped(double t0, double t1) const {
    if (!(t0 <= t1)) {
        throw Error(label(*this) + ": crop window start " + number(t0) + " s is after its end " +
                    number(t1) + " s");
    }
    const auto first = std::lower_bound(t.begin(), t.end(), t0);
    const auto last = std::upper_bound(t.begin(), t.end(), t1);
    if (first >= last) {
        throw Error(label(*this) + ": no samples in [" + number(t0) + ", " + number(t1) +
                    "] s; the record spans [" + (t.empty() ? "" : number(t.front()) + ", " + number(t.back())) + "] s");
    }
    const auto i0 = first - t.begin();
    const auto i1 = last - t.begin();
    return TimeSeries(name, unit, std::vector<double>(first, last),
                      std::vector<double>(y.begin() + i0, y.begin() + i1));
}

TimeSeries TimeSeries::scaled(double factor, std::string new_unit) const {
    TimeSeries out = *this;
    out.unit = std::move(new_unit);
    for (double& v : out.y) v *= factor;
    return out;
}

double TimeSeries::peak_abs() const {
    require_samples(*this, 1, "a peak");
    double p = 0.0;
    for (const double v : y) p = std::max(p, std::abs(v));  // std::max skips NaN: NaN < p is false
    return p;
}

double TimeSeries::max() const {
    require_samples(*this, 1, "a maximum");
    double m = -INFINITY;
    for (const double v : y) m = std::max(m, v);
    return m;
}

double TimeSeries::min() const {
    require_samples(*this, 1, "a minimum");
    double m = INFINITY;
    for (const double v : y) m = std::min(m, v);
    return m;
}

TimeSeries resultant(const TimeSeries& x, const TimeSeries& y, const TimeSeries& z,
                     std::string name) {
    return resultant(std::vector<TimeSeries>{x, y, z}, std::move(name));
}

TimeSeries resultant(const std::vector<TimeSeries>& components, std::string name) {
    if (components.empty()) throw Error("resultant \"" + name + "\": no components given");
    const TimeSeries& first = components.front();
    std::vector<double> sum(first.size(), 0.0);
    for (const TimeSeries& c : components) {
        if (c.unit != first.unit) {
            throw Error("resultant \"" + name + "\": component \"" + c.name + "\" is in \"" +
                        c.unit + "\" but \"" + first.name + "\" is in \"" + first.unit +
                        "\"; convert them to one unit first");
        }
        if (c.size() != first.size()) {
            throw Error("resultant \"" + name + "\": component \"" + c.name + "\" has " +
                        std::to_string(c.size()) + " samples but \"" + first.name + "\" has " +
                        std::to_string(first.size()) + "; resample them to one time base");
        }
        for (std::size_t i = 0; i < c.size(); ++i) {
            const double tol = 1e-9 * std::max(std::abs(first.t[i]), 1e-3);
            if (std::abs(c.t[i] - first.t[i]) > tol) {
                throw Error("resultant \"" + name + "\": component \"" + c.name + "\" has t[" +
                            std::to_string(i) + "] = " + number(c.t[i]) + " s but \"" +
                            first.name + "\" has " + number(first.t[i]) +
                            " s; resample them to one time base");
            }
            sum[i] += c.y[i] * c.y[i];
        }
    }
    for (double& v : sum) v = std::sqrt(v);
    return TimeSeries(std::move(name), first.unit, first.t, std::move(sum));
}

void require_channel_samples(const TimeSeries& channel, const std::string& who) {
    if (channel.t.size() != channel.y.size() || channel.t.size() < 2)
        throw Error(who + ": channel '" + channel.name + "' needs at least 2 samples with one time each");
}

}  // namespace crushpad::core
