#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "error_text.hpp"
#include "core/cfc_filter.hpp"
#include "core/error.hpp"
#include "core/units.hpp"

using namespace crushpad::core;
using crushpad::Error;

using crushpad::testing::contains;
using crushpad::testing::error_of;

namespace {

// Amplitude (dB relative to 1) of a unit sine of frequency f after the filter, measured by a
// least-squares fit of sin/cos over the middle half of a record of whole periods.
double measured_gain_db(double cfc, double f, double dt) {
    const double periods = std::max(10.0, std::ceil(0.2 * f));
    const auto n = static_cast<std::size_t>(std::llround(periods / (f * dt)));
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i) y[i] = std::sin(2 * pi * f * static_cast<double>(i) * dt);
    std::vector<double> out(n);
    cfc_filter(y.data(), out.data(), n, dt, cfc);
    double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
    for (std::size_t i = n / 4; i < 3 * n / 4; ++i) {
        const double s = std::sin(2 * pi * f * static_cast<double>(i) * dt);
        const double c = std::cos(2 * pi * f * static_cast<double>(i) * dt);
        ss += s * s, cc += c * c, sc += s * c, ys += out[i] * s, yc += out[i] * c;
    }
    const double det = ss * cc - sc * sc;
    const double a = (ys * cc - yc * sc) / det;
    const double b = (yc * ss - ys * sc) / det;
    return 20 * std::log10(std::hypot(a, b));
}

// The closed form of the forward-backward filter: |H(e^{i w T})|^2 of one pass, in dB.
double analytic_gain_db(double cfc, double f, double dt) {
    const CfcCoefficients c = cfc_coefficients(cfc, dt);
    const std::complex<double> z1 = std::polar(1.0, -2 * pi * f * dt);
    const std::complex<double> h = (c.a0 + c.a1 * z1 + c.a2 * z1 * z1) / (1.0 - c.b1 * z1 - c.b2 * z1 * z1);
    return 20 * std::log10(std::norm(h));
}

// SAE J211-1 (Rev. 2014) Figure 1 and its table (the same corridor as ISO 6487): for a class CFC
// the flat band ends at F_H = CFC and the corridor's knee is F_N (CFC 60: 100 Hz, CFC 180:
// 300 Hz, CFC 600: 1000 Hz, CFC 1000: 1650 Hz). Magnitude corridor:
//   0.1 Hz .. F_H: upper +0.5 dB, lower -1 dB;
//   F_H .. F_N:    upper +0.5 dB, lower a straight line on a log-f axis from -1 dB to -4 dB;
//   above F_N:     no lower limit; the upper limit falls at -9 dB/octave (further out at
//                  -24 dB/octave down to -30 / -40 dB, not tested here: -9 is the looser bound).
double j211_fn(double cfc) { return cfc == 1000.0 ? 1650.0 : cfc * 5.0 / 3.0; }

struct Corridor {
    double lower, upper;
};
Corridor j211_corridor(double cfc, double f) {
    const double fh = cfc, fn = j211_fn(cfc);
    if (f <= fh) return {-1.0, 0.5};
    if (f <= fn) return {-1.0 - 3.0 * std::log(f / fh) / std::log(fn / fh), 0.5};
    return {-INFINITY, 0.5 - 9.0 * std::log2(f / fn)};
}

}  // namespace

TEST(CfcFilter, J211CoefficientsAt10kHz) {
    const CfcCoefficients c = cfc_coefficients(1000, 1e-4);
    EXPECT_NEAR(c.a0, 0.219231417, 1e-9);
    EXPECT_NEAR(c.a1, 2 * 0.219231417, 2e-9);
    EXPECT_NEAR(c.a2, 0.219231417, 1e-9);
    EXPECT_NEAR(c.b1, 0.3118965450, 1e-9);
    EXPECT_NEAR(c.b2, -0.1888222139, 1e-9);
    const CfcCoefficients c60 = cfc_coefficients(60, 1e-4);
    EXPECT_NEAR(c60.a0, 1.45236747e-3, 1e-11);
    // Unit DC gain of one pass: (a0 + a1 + a2) / (1 - b1 - b2) = 1.
    for (const auto& k : {c, c60}) EXPECT_NEAR((k.a0 + k.a1 + k.a2) / (1 - k.b1 - k.b2), 1.0, 1e-13);
}

TEST(CfcFilter, CoefficientErrors) {
    EXPECT_TRUE(contains(error_of([] { cfc_coefficients(0, 1e-4); }), "must be positive, got 0"));
    EXPECT_TRUE(contains(error_of([] { cfc_coefficients(1000, -1); }), "sample interval must be positive"));
    const std::string msg = error_of([] { cfc_coefficients(1000, 1.0 / 4000); });
    EXPECT_TRUE(contains(msg, "2077.5 Hz below the Nyquist frequency 2000 Hz")) << msg;
    EXPECT_TRUE(contains(msg, "sample faster than 4155 Hz")) << msg;
}

TEST(CfcFilter, ConstantPassesUnchangedIncludingTheEnds) {
    for (double cfc : {60.0, 180.0, 600.0, 1000.0}) {
        const auto s = TimeSeries::uniform("c", "g", 0, 1e-4, std::vector<double>(500, 3.7));
        const TimeSeries f = cfc_filter(s, cfc);
        for (double v : f.y) ASSERT_NEAR(v, 3.7, 1e-12) << "CFC " << cfc;
    }
}

TEST(CfcFilter, RampPassesUnchangedThanksToOddExtension) {
    std::vector<double> y(400);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = 2.0 + 0.01 * static_cast<double>(i);
    const TimeSeries f = cfc_filter(TimeSeries::uniform("r", "m", 0, 1e-4, y), 180);
    double worst = 0;
    for (std::size_t i = 0; i < y.size(); ++i) worst = std::max(worst, std::abs(f.y[i] - y[i]));
    EXPECT_LT(worst, 1e-6);  // measured 1.8e-9
}

TEST(CfcFilter, EndsOfASlowSignalAreNotCorruptedByStartUpTransients) {
    // 5 + sin(2 pi 20 t): at 20 Hz the CFC 1000 gain is 1 - 1e-8, so any deviation is end error.
    std::vector<double> y(1000);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = 5 + std::sin(2 * pi * 20 * static_cast<double>(i) * 1e-4);
    const TimeSeries f = cfc_filter(TimeSeries::uniform("s", "g", 0, 1e-4, y), 1000);
    double worst = 0;
    for (std::size_t i = 0; i < y.size(); ++i) worst = std::max(worst, std::abs(f.y[i] - y[i]));
    EXPECT_LT(worst, 1e-5);  // measured 3.4e-7
}

TEST(CfcFilter, ZeroPhaseSymmetricPulseStaysSymmetric) {
    // Half-sine head pulse, 8 ms, centred in a 100 ms record at 10 kHz: long enough for the
    // recursive tail of the forward pass to die out (e^-30) before the backward pass starts, so the
    // symmetry is exact to rounding.
    const std::size_t n = 1001, centre = 500;
    std::vector<double> y(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = (static_cast<double>(i) - static_cast<double>(centre)) * 1e-4;
        if (std::abs(t) < 4e-3) y[i] = 80 * std::cos(pi * t / 8e-3);
    }
    for (double cfc : {60.0, 1000.0}) {
        std::vector<double> out(n);
        cfc_filter(y.data(), out.data(), n, 1e-4, cfc);
        std::size_t peak = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (out[i] > out[peak]) peak = i;
            EXPECT_NEAR(out[i], out[n - 1 - i], 1e-9) << "CFC " << cfc << " i " << i;
        }
        EXPECT_EQ(peak, centre) << "CFC " << cfc;
    }
}

TEST(CfcFilter, KernelMayAliasItsInput) {
    std::vector<double> y(100);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::sin(0.3 * static_cast<double>(i));
    std::vector<double> out(y.size());
    cfc_filter(y.data(), out.data(), y.size(), 1e-4, 600);
    cfc_filter(y.data(), y.data(), y.size(), 1e-4, 600);
    EXPECT_EQ(out, y);
}

TEST(CfcFilter, FrequencyResponseInsideTheJ211Corridor) {
    const double dt = 1e-4;  // 10 kHz
    for (double cfc : {60.0, 180.0, 600.0, 1000.0}) {
        const double fh = cfc, fn = j211_fn(cfc);
        for (double f : {0.1 * fh, 0.3 * fh, 0.5 * fh, 0.8 * fh, fh, 1.2 * fh, 1.4 * fh, fn,
                         1.2 * fn, 1.5 * fn, 2.0 * fn}) {
            if (f >= 0.5 / dt) continue;
            const double g = measured_gain_db(cfc, f, dt);
            const Corridor c = j211_corridor(cfc, f);
            SCOPED_TRACE("CFC " + std::to_string(cfc) + " f " + std::to_string(f) + " Hz gain " +
                         std::to_string(g) + " dB");
            EXPECT_GE(g, c.lower);
            EXPECT_LE(g, c.upper);
            // The measurement agrees with the closed-form response of the two passes.
            EXPECT_NEAR(g, analytic_gain_db(cfc, f, dt), 2e-3);
        }
        // The -3 dB point of the zero-phase filter lies between F_H and F_N (or just above F_N
        // at 10 kHz for CFC 1000, where the bilinear map compresses the response).
        EXPECT_GT(measured_gain_db(cfc, fh, dt), -1.0);
        EXPECT_LT(measured_gain_db(cfc, 1.2 * fn, dt), -3.0);
    }
}

TEST(CfcFilter, SeriesErrors) {
    const TimeSeries uneven("head", "g", {0, 1e-4, 3e-4}, {0, 1, 2});
    std::string msg = error_of([&] { cfc_filter(uneven, 1000); });
    EXPECT_TRUE(contains(msg, "\"head\"")) << msg;
    EXPECT_TRUE(contains(msg, "not uniform")) << msg;
    msg = error_of([] { cfc_filter(TimeSeries::uniform("h", "g", 0, 1e-4, {1, 2}), 1000); });
    EXPECT_TRUE(contains(msg, "at least 3 samples, got 2")) << msg;
    msg = error_of([] { cfc_filter(TimeSeries::uniform("h", "g", 0, 1e-4, {1, NAN, 2, 3}), 1000); });
    EXPECT_TRUE(contains(msg, "sample 1 (t = 0.0001 s) is not a finite number")) << msg;
    const TimeSeries f = cfc_filter(TimeSeries::uniform("h", "g", 0, 1e-4, {1, 2, 3, 4}), 1000);
    EXPECT_EQ(f.name, "h");
    EXPECT_EQ(f.unit, "g");
}

// A vanishing sample interval: the padding length is computed in double and capped at the
// signal before it becomes a count (the conversion of 1e300 samples to an integer was undefined
// behaviour, found by UBSan); the constant still passes unchanged.
TEST(CfcFilter, ATinySampleIntervalCapsThePaddingInsteadOfOverflowing) {
    const std::vector<double> y(5, 2.5);
    std::vector<double> out(5, 0.0);
    crushpad::core::cfc_filter(y.data(), out.data(), y.size(), 1e-300, 1000.0);
    for (double v : out) EXPECT_NEAR(v, 2.5, 1e-12);
}
