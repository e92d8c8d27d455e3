#include "core/cfc_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/units.hpp"

namespace crushpad::core {
namespace {

// J211 recommends pre- and post-test data so the recursive filter has settled before the record
// starts. When the record has none, we make it: each end is extended by odd reflection about its
// end sample (x[-k] = 2 x[0] - x[k]), which keeps the value and the slope continuous at the end,
// so a constant or a ramp passes unchanged. The pad is 10 ms (at least 10 samples), clipped to
// the record length: for CFC 60, the slowest class, the filter's envelope time constant is
// 1 / (zeta * 2 pi * 2.0775 * 60 Hz) = 1.8 ms, so 10 ms is more than 5 time constants.
constexpr double pad_duration = 0.010;  // s
constexpr std::size_t min_pad_samples = 10;

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

// One recursive pass over x (in place), started in the steady state of x[0] so that a constant
// input produces no start-up transient.
void filter_pass(std::vector<double>& x, const CfcCoefficients& c) {
    double x1 = x.front(), x2 = x.front(), y1 = x.front(), y2 = x.front();
    for (double& v : x) {
        const double x0 = v;
        const double y0 = c.a0 * x0 + c.a1 * x1 + c.a2 * x2 + c.b1 * y1 + c.b2 * y2;
        x2 = x1;
        x1 = x0;
        y2 = y1;
        y1 = y0;
        v = y0;
    }
}

}  // namespace

CfcCoefficients cfc_coefficients(double cfc, double dt) {
    if (!(cfc > 0.0) || !std::isfinite(cfc))
        throw Error("CFC filter: the channel frequency class must be positive, got " + number(cfc));
    if (!(dt > 0.0) || !std::isfinite(dt))
        throw Error("CFC filter: the sample interval must be positive, got " + number(dt) + " s");
    // SAE J211-1 Annex C: the design frequency is 2.0775 CFC, prewarped for the bilinear map.
    const double wd = 2.0 * pi * cfc * 2.0775;
    const double half_angle = wd * dt / 2.0;
    if (half_angle >= pi / 2.0) {
        throw Error("CFC filter: CFC " + number(cfc) + " needs a design frequency of " +
                    number(cfc * 2.0775) + " Hz below the Nyquist frequency " +
                    number(0.5 / dt) + " Hz; sample faster than " + number(2.0 * 2.0775 * cfc) +
                    " Hz or use a lower class");
    }
    const double wa = std::sin(half_angle) / std::cos(half_angle);
    const double s2 = std::sqrt(2.0);
    const double den = 1.0 + s2 * wa + wa * wa;
    CfcCoefficients c{};
    c.a0 = wa * wa / den;
    c.a1 = 2.0 * c.a0;
    c.a2 = c.a0;
    c.b1 = -2.0 * (wa * wa - 1.0) / den;
    c.b2 = (-1.0 + s2 * wa - wa * wa) / den;
    return c;
}

void cfc_filter(const double* y, double* out, std::size_t n, double dt, double cfc) {
    if (n < 3)
        throw Error("CFC filter: needs at least 3 samples, got " + std::to_string(n));
    const CfcCoefficients c = cfc_coefficients(cfc, dt);
    // In double first: a tiny dt would overflow the conversion (undefined behaviour).
    const double wanted = std::ceil(pad_duration / dt);
    const std::size_t pad = wanted >= static_cast<double>(n - 1)
                                ? n - 1
                                : std::min(std::max(static_cast<std::size_t>(wanted), min_pad_samples), n - 1);

    std::vector<double> x(n + 2 * pad);
    for (std::size_t k = 1; k <= pad; ++k) {
        x[pad - k] = 2.0 * y[0] - y[k];
        x[pad + n - 1 + k] = 2.0 * y[n - 1] - y[n - 1 - k];
    }
    std::copy(y, y + n, x.begin() + static_cast<std::ptrdiff_t>(pad));

    filter_pass(x, c);
    std::reverse(x.begin(), x.end());
    filter_pass(x, c);
    std::reverse(x.begin(), x.end());

    std::copy(x.begin() + static_cast<std::ptrdiff_t>(pad),
              x.begin() + static_cast<std::ptrdiff_t>(pad + n), out);
}

TimeSeries cfc_filter(const TimeSeries& series, double cfc) {
    if (series.size() < 3) {
        throw Error("CFC filter of \"" + series.name + "\": needs at least 3 samples, got " +
                    std::to_string(series.size()));
    }
    if (!series.is_uniform()) {
        throw Error("CFC filter of \"" + series.name +
                    "\": the samples are not uniform; resample the series first (resampled(dt))");
    }
    for (std::size_t i = 0; i < series.size(); ++i) {
        if (!std::isfinite(series.y[i])) {
            throw Error("CFC filter of \"" + series.name + "\": sample " + std::to_string(i) +
                        " (t = " + number(series.t[i]) +
                        " s) is not a finite number; fill or crop missing values first");
        }
    }
    TimeSeries out = series;
    cfc_filter(series.y.data(), out.y.data(), series.size(), series.dt(), cfc);
    return out;
}

}  // namespace crushpad::core
