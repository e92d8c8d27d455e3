// Charts with PLplot (C++ API). PLplot keeps global state (the current stream, the driver
// table), so every chart is drawn under one process-wide mutex, in a stream of its own that is
// created and ended here. The device is always set (sdev) and the file named (sfnam) before
// init, so PLplot never prompts; the file is opened by us first, so that an unwritable path is
// an Error and not a PLplot abort.
#include "core/chart.hpp"

#include <plplot/plstream.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

#include "core/error.hpp"

namespace crushpad::core {
namespace {

std::mutex& plplot_mutex() {
    static std::mutex m;
    return m;
}

// Colour map 0: 0 background (white), 1 axes and text (black), 2..11 the series palette,
// 12 band fill, 13 grid.
constexpr int kBackground = 0, kInk = 1, kFirstSeries = 2, kSeriesColours = 10, kBandFill = 12,
              kGrid = 13;
constexpr std::array<std::array<int, 3>, 14> kColours{{
    {255, 255, 255}, {0, 0, 0},
    {31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14}, {148, 103, 189},
    {140, 86, 75}, {227, 119, 194}, {90, 90, 90}, {188, 189, 34}, {23, 190, 207},
    {255, 236, 170}, {215, 215, 215},
}};

std::string driver_for(const std::filesystem::path& file) {
    const std::string ext = file.extension().string();
    if (ext == ".svg") return "svg";
    if (ext == ".png") return "pngcairo";
    throw Error("write_chart: '" + file.string() + "' has extension '" + ext +
                "'; use .svg or .png");
}

void check_writable(const std::filesystem::path& file) {
    std::ofstream probe(file, std::ios::binary | std::ios::trunc);
    if (!probe) throw Error("write_chart: cannot write '" + file.string() + "'");
}

void check_written(const std::filesystem::path& file) {
    std::error_code ec;
    if (std::filesystem::file_size(file, ec) == 0 || ec) {
        throw Error("write_chart: PLplot wrote nothing to '" + file.string() + "'");
    }
}

// A PLplot stream for one file: white page, our palette, device and file set before init.
class ChartStream {
public:
    ChartStream(const std::filesystem::path& file) {
        const std::string driver = driver_for(file);
        check_writable(file);
        pls_.sdev(driver.c_str());
        pls_.sfnam(file.string().c_str());
        pls_.spage(0.0, 0.0, 1000, 700, 0, 0);
        std::array<PLINT, kColours.size()> r{}, g{}, b{};
        for (std::size_t k = 0; k < kColours.size(); ++k) {
            r[k] = kColours[k][0];
            g[k] = kColours[k][1];
            b[k] = kColours[k][2];
        }
        pls_.scmap0(r.data(), g.data(), b.data(), static_cast<PLINT>(kColours.size()));
        pls_.init();
        pls_.adv(0);
        pls_.schr(0.0, 0.95);
        // Axis labels as plain numbers up to 6 digits: with PLplot's default a y axis reaching 1000
        // is labelled in units of 10^3 with a "(x10^3)" written above the plot's top-left corner,
        // outside the page's margin, where it is clipped and the axis reads as the wrong unit.
        pls_.sxax(6, 0);
        pls_.syax(6, 0);
    }
    plstream& operator*() { return pls_; }
    plstream* operator->() { return &pls_; }

private:
    plstream pls_;  // its destructor ends the stream and closes the file
};

double to_axis(double v, bool log) { return log ? std::log10(v) : v; }

std::vector<double> to_axis(const std::vector<double>& v, bool log) {
    std::vector<double> out(v.size());
    std::transform(v.begin(), v.end(), out.begin(), [&](double x) { return to_axis(x, log); });
    return out;
}

void check_values(const std::vector<double>& v, bool log, const std::string& what) {
    for (std::size_t k = 0; k < v.size(); ++k) {
        if (!std::isfinite(v[k]) || (log && !(v[k] > 0.0))) {
            std::ostringstream os;
            os << "write_chart: " << what << "[" << k << "] = " << v[k] << " is "
               << (log ? "not > 0 on a log axis" : "not finite");
            throw Error(os.str());
        }
    }
}

void check_series(const std::vector<Series>& series, bool log_x, bool log_y) {
    for (const Series& s : series) {
        const std::string name = "series '" + s.label + "'";
        if (s.x.empty() || s.x.size() != s.y.size()) {
            throw Error("write_chart: " + name + " has " + std::to_string(s.x.size()) + " x and " +
                        std::to_string(s.y.size()) + " y values; give the same, non-zero number");
        }
        if (s.color < -1 || s.color >= kSeriesColours) {
            throw Error("write_chart: " + name + " has colour " + std::to_string(s.color) +
                        "; use -1 (automatic) or a palette index 0.." +
                        std::to_string(kSeriesColours - 1));
        }
        check_values(s.x, log_x, name + " x");
        check_values(s.y, log_y, name + " y");
    }
}

// Axis range in axis units (log10 for log axes): the given range or the data's, padded.
std::pair<double, double> axis_range(const std::optional<std::pair<double, double>>& given,
                                     double lo, double hi, bool log, double pad,
                                     const char* axis) {
    if (given) {
        const auto [a, b] = *given;
        if (!std::isfinite(a) || !std::isfinite(b) || !(a < b) || (log && !(a > 0.0))) {
            std::ostringstream os;
            os << "write_chart: " << axis << "_range (" << a << ", " << b
               << ") must be finite and increasing" << (log ? ", and > 0 on a log axis" : "");
            throw Error(os.str());
        }
        return {to_axis(a, log), to_axis(b, log)};
    }
    lo = to_axis(lo, log);
    hi = to_axis(hi, log);
    if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {
        const double half = std::max(0.5, 0.1 * std::abs(hi));
        return {lo - half, hi + half};
    }
    return {lo - pad * (hi - lo), hi + pad * (hi - lo)};
}

PLINT colour_of(const Series& s, std::size_t index) {
    const int c = s.color >= 0 ? s.color : static_cast<int>(index % kSeriesColours);
    return kFirstSeries + c;
}

bool has_line(LineStyle st) { return st != LineStyle::Points; }
bool has_points(LineStyle st) { return st == LineStyle::Points || st == LineStyle::LinePoints; }
const char* kMarker = "\u25CF";  // a filled circle, drawn as text centred on the point

void draw_series(plstream& pls, const std::vector<Series>& series, bool log_x, bool log_y) {
    for (std::size_t k = 0; k < series.size(); ++k) {
        const Series& s = series[k];
        const std::vector<double> x = to_axis(s.x, log_x), y = to_axis(s.y, log_y);
        const auto n = static_cast<PLINT>(x.size());
        pls.col0(colour_of(s, k));
        if (has_line(s.style)) {
            pls.width(2.0);
            pls.lsty(s.style == LineStyle::Dashed ? 3 : s.style == LineStyle::Dotted ? 2 : 1);
            pls.line(n, x.data(), y.data());
            pls.lsty(1);
        }
        if (has_points(s.style)) {
            pls.width(1.0);
            pls.schr(0.0, 0.6);
            pls.string(n, x.data(), y.data(), kMarker);
            pls.schr(0.0, 0.95);
        }
    }
    pls.width(1.0);
}

// The legend inside the viewport, at its top right unless told (a 3-D box fills that corner).
void draw_legend(plstream& pls, const std::vector<Series>& series,
                 PLINT position = PL_POSITION_TOP | PL_POSITION_RIGHT) {
    std::vector<std::size_t> shown;
    for (std::size_t k = 0; k < series.size(); ++k)
        if (!series[k].label.empty()) shown.push_back(k);
    if (shown.empty()) return;
    const auto n = shown.size();
    std::vector<PLINT> opt(n), text_colours(n, kInk), colours(n), styles(n), box_colours(n, 0),
        box_patterns(n, 0), symbol_numbers(n, 1);
    std::vector<PLFLT> widths(n, 2.0), box_scales(n, 1.0), box_widths(n, 1.0),
        symbol_scales(n, 0.6);
    std::vector<const char*> text(n), symbols(n, kMarker);
    for (std::size_t m = 0; m < n; ++m) {
        const Series& s = series[shown[m]];
        opt[m] = (has_line(s.style) ? PL_LEGEND_LINE : 0) | (has_points(s.style) ? PL_LEGEND_SYMBOL : 0);
        text[m] = s.label.c_str();
        colours[m] = colour_of(s, shown[m]);
        styles[m] = s.style == LineStyle::Dashed ? 3 : s.style == LineStyle::Dotted ? 2 : 1;
    }
    PLFLT width = 0.0, height = 0.0;
    pls.legend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
               position | PL_POSITION_INSIDE, 0.02, 0.02, 0.08,
               kBackground, kInk, 1, 0, 0, static_cast<PLINT>(n), opt.data(), 1.0, 0.85, 2.0, 0.0,
               text_colours.data(), text.data(), box_colours.data(), box_patterns.data(),
               box_scales.data(), box_widths.data(), colours.data(), styles.data(), widths.data(),
               colours.data(), symbol_scales.data(), symbol_numbers.data(), symbols.data());
}

std::string box_options(bool both_sides, bool log, bool vertical) {
    std::string o = both_sides ? "bcnst" : "bnst";
    if (log) o += "l";
    if (vertical) o += "v";
    return o;
}

void check_secondary(const std::optional<SecondaryAxis>& axis, const char* name) {
    if (axis && (!std::isfinite(axis->factor) || !(axis->factor > 0.0))) {
        std::ostringstream os;
        os << "write_chart: secondary axis " << name << " factor must be > 0, got " << axis->factor;
        throw Error(os.str());
    }
}

// Primary axes (bottom, left), grid, secondary axes (top, right) and the labels.
void draw_axes(plstream& pls, const std::string& title, const std::string& x_label,
               const std::string& y_label, std::pair<double, double> xr,
               std::pair<double, double> yr, bool log_x, bool log_y,
               const std::optional<SecondaryAxis>& x2, const std::optional<SecondaryAxis>& y2) {
    pls.col0(kGrid);
    pls.box(log_x ? "gl" : "g", 0, 0, log_y ? "gl" : "g", 0, 0);
    pls.col0(kInk);
    pls.box(box_options(!x2, log_x, false).c_str(), 0, 0, box_options(!y2, log_y, true).c_str(), 0, 0);
    if (x2) {
        const double f = log_x ? std::log10(x2->factor) : x2->factor;
        log_x ? pls.wind(xr.first + f, xr.second + f, yr.first, yr.second)
              : pls.wind(xr.first * f, xr.second * f, yr.first, yr.second);
        pls.box(log_x ? "cmstl" : "cmst", 0, 0, "", 0, 0);
        pls.mtex("t", log_x ? 3.4 : 2.4, 0.5, 0.5, x2->label.c_str());
    }
    if (y2) {
        const double f = log_y ? std::log10(y2->factor) : y2->factor;
        log_y ? pls.wind(xr.first, xr.second, yr.first + f, yr.second + f)
              : pls.wind(xr.first, xr.second, yr.first * f, yr.second * f);
        pls.box("", 0, 0, log_y ? "cmstvl" : "cmstv", 0, 0);
        pls.mtex("r", 5.0, 0.5, 0.5, y2->label.c_str());
    }
    pls.wind(xr.first, xr.second, yr.first, yr.second);
    pls.mtex("b", 3.0, 0.5, 0.5, x_label.c_str());
    pls.mtex("l", 5.0, 0.5, 0.5, y_label.c_str());
    pls.schr(0.0, 1.2);
    pls.mtex("t", x2 ? 4.6 : 1.5, 0.5, 0.5, title.c_str());
    pls.schr(0.0, 0.95);
}

// A grid surface z[i*ny + j] over increasing x[i], y[j]: sizes, finite values, log axes > 0.
void check_grid(const std::string& what, const std::vector<double>& x, const std::vector<double>& y,
                const std::vector<double>& z, bool log_x, bool log_y) {
    const std::size_t nx = x.size(), ny = y.size();
    if (nx < 2 || ny < 2 || z.size() != nx * ny) {
        throw Error("write_chart: " + what + " needs at least 2 x and 2 y grid values and nx*ny = " +
                    std::to_string(nx) + "*" + std::to_string(ny) + " z values, got " +
                    std::to_string(z.size()));
    }
    check_values(x, log_x, "x");
    check_values(y, log_y, "y");
    check_values(z, false, "z");
    for (const auto* grid : {&x, &y}) {
        if (!std::is_sorted(grid->begin(), grid->end(), std::less_equal<>())) {
            throw Error("write_chart: " + what + " grid values must increase strictly");
        }
    }
}

// The z range of a grid, widened when flat so that a colour scale and an axis can be drawn.
std::pair<double, double> height_range(const std::vector<double>& z) {
    const auto [lo_it, hi_it] = std::minmax_element(z.begin(), z.end());
    double lo = *lo_it, hi = *hi_it;
    if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {
        lo -= 0.5;
        hi += 0.5;
    }
    return {lo, hi};
}

// Colour map 1: dark blue through teal and green to yellow (viridis-like, prints in grey).
void set_height_colours(plstream& pls) {
    const std::array<PLFLT, 5> at{0.0, 0.25, 0.5, 0.75, 1.0};
    const std::array<PLFLT, 5> r{0.267, 0.230, 0.128, 0.369, 0.993};
    const std::array<PLFLT, 5> g{0.005, 0.322, 0.567, 0.789, 0.906};
    const std::array<PLFLT, 5> b{0.329, 0.546, 0.551, 0.383, 0.144};
    pls.scmap1l(true, 5, at.data(), r.data(), g.data(), b.data(), nullptr);
}

// A log10 axis value as the number it stands for, 3 significant digits ("40.7", "1200").
void log_value_label(PLINT, PLFLT value, char* text, PLINT length, PLPointer) {
    std::snprintf(text, static_cast<std::size_t>(length), "%.3g", std::pow(10.0, value));
}

// A colour bar on the right of the viewport, shaded in steps at `values`; `kind` adds
// PL_COLORBAR_SHADE_LABEL to tick every step; step_lines draws a thin line between steps.
void draw_colour_bar(plstream& pls, PLINT kind, const std::string& label, std::vector<PLFLT> values,
                     bool step_lines, const char* axis = "bcvtm") {
    pls.col0(kInk);
    PLFLT width = 0.0, height = 0.0;
    std::array<PLINT, 1> label_opts{PL_COLORBAR_LABEL_RIGHT}, sub_ticks{0},
        n_values{static_cast<PLINT>(values.size())};
    std::array<PLFLT, 1> ticks{0.0};
    const std::array<const char*, 1> labels{label.c_str()}, axis_opts{axis};
    const std::array<const PLFLT*, 1> value_rows{values.data()};
    pls.colorbar(&width, &height, kind, PL_POSITION_RIGHT | PL_POSITION_OUTSIDE, 0.03, 0.0, 0.035,
                 0.8, kBackground, kInk, 1, 0.0, 0.0, kInk, step_lines ? 0.5 : 0.0, 1, label_opts.data(), labels.data(), 1,
                 axis_opts.data(), ticks.data(), sub_ticks.data(), n_values.data(), value_rows.data());
}

}  // namespace

void write_chart(const LineChart& chart, const std::filesystem::path& file) {
    driver_for(file);
    if (chart.series.empty()) throw Error("write_chart: line chart '" + chart.title + "' has no series");
    check_series(chart.series, chart.log_x, chart.log_y);
    check_secondary(chart.x2, "x2");
    check_secondary(chart.y2, "y2");
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
    for (const Series& s : chart.series) {
        x_lo = std::min(x_lo, *std::min_element(s.x.begin(), s.x.end()));
        x_hi = std::max(x_hi, *std::max_element(s.x.begin(), s.x.end()));
        y_lo = std::min(y_lo, *std::min_element(s.y.begin(), s.y.end()));
        y_hi = std::max(y_hi, *std::max_element(s.y.begin(), s.y.end()));
    }
    for (const Band& b : chart.bands) {
        if (!std::isfinite(b.x0) || !std::isfinite(b.x1) || !(b.x0 < b.x1) ||
            (chart.log_x && !(b.x0 > 0.0))) {
            std::ostringstream os;
            os << "write_chart: band '" << b.label << "' from " << b.x0 << " to " << b.x1
               << " must be finite and increasing" << (chart.log_x ? ", and > 0 on a log axis" : "");
            throw Error(os.str());
        }
    }
    for (const Annotation& a : chart.annotations) {
        if (!std::isfinite(a.x) || !std::isfinite(a.y) || (chart.log_x && !(a.x > 0.0)) ||
            (chart.log_y && !(a.y > 0.0))) {
            throw Error("write_chart: annotation '" + a.text + "' is not at a valid position");
        }
    }
    const auto xr = axis_range(chart.x_range, x_lo, x_hi, chart.log_x, 0.0, "x");
    const auto yr = axis_range(chart.y_range, y_lo, y_hi, chart.log_y, 0.06, "y");

    std::lock_guard<std::mutex> lock(plplot_mutex());
    {
        ChartStream pls(file);
        pls->vpor(0.11, chart.y2 ? 0.89 : 0.95, 0.12, chart.x2 ? 0.83 : 0.91);
        pls->wind(xr.first, xr.second, yr.first, yr.second);
        for (const Band& b : chart.bands) {
            const double x0 = to_axis(b.x0, chart.log_x), x1 = to_axis(b.x1, chart.log_x);
            const std::array<PLFLT, 4> bx{x0, x1, x1, x0}, by{yr.first, yr.first, yr.second, yr.second};
            pls->col0(kBandFill);
            pls->fill(4, bx.data(), by.data());
        }
        draw_axes(*pls, chart.title, chart.x_label, chart.y_label, xr, yr, chart.log_x, chart.log_y,
                  chart.x2, chart.y2);
        pls->col0(kInk);
        for (const Band& b : chart.bands) {
            const double xm = 0.5 * (to_axis(b.x0, chart.log_x) + to_axis(b.x1, chart.log_x));
            pls->ptex(xm, yr.second - 0.05 * (yr.second - yr.first), 1.0, 0.0, 0.5, b.label.c_str());
        }
        draw_series(*pls, chart.series, chart.log_x, chart.log_y);
        pls->col0(kInk);
        for (const Annotation& a : chart.annotations) {
            pls->ptex(to_axis(a.x, chart.log_x), to_axis(a.y, chart.log_y), 1.0, 0.0, 0.0, a.text.c_str());
        }
        draw_legend(*pls, chart.series);
    }
    check_written(file);
}

void write_chart(const ContourChart& chart, const std::filesystem::path& file) {
    driver_for(file);
    const std::size_t nx = chart.x.size(), ny = chart.y.size();
    if (chart.levels < 2) {
        throw Error("write_chart: contour '" + chart.title + "' needs levels >= 2, got " +
                    std::to_string(chart.levels));
    }
    check_grid("contour '" + chart.title + "'", chart.x, chart.y, chart.z, chart.log_x, chart.log_y);
    check_series(chart.points, chart.log_x, chart.log_y);
    if (chart.log_z) check_values(chart.z, true, "contour z (log scale)");
    for (const ContourLine& l : chart.lines) {
        if (!std::isfinite(l.value) || (chart.log_z && !(l.value > 0.0)) || l.color < 0 || l.color >= kSeriesColours) {
            std::ostringstream os;
            os << "write_chart: contour line '" << l.label << "' at " << l.value << " (colour " << l.color
               << ") needs a finite value" << (chart.log_z ? " > 0 on a log z scale" : "") << " and a colour 0.."
               << kSeriesColours - 1;
            throw Error(os.str());
        }
    }

    std::vector<double> gx = to_axis(chart.x, chart.log_x), gy = to_axis(chart.y, chart.log_y);
    const std::vector<double> z = to_axis(chart.z, chart.log_z);
    const auto [z_lo, z_hi] = height_range(z);
    std::vector<PLFLT> edges(static_cast<std::size_t>(chart.levels) + 1);
    for (std::size_t k = 0; k < edges.size(); ++k) edges[k] = z_lo + (z_hi - z_lo) * k / chart.levels;
    std::vector<const PLFLT*> rows(nx);
    for (std::size_t i = 0; i < nx; ++i) rows[i] = z.data() + i * ny;
    PLcGrid grid{gx.data(), gy.data(), nullptr, static_cast<PLINT>(nx), static_cast<PLINT>(ny), 0};
    const std::pair<double, double> xr{gx.front(), gx.back()}, yr{gy.front(), gy.back()};
    // The legend holds the contour lines after the markers.
    std::vector<Series> legend = chart.points;
    for (const ContourLine& l : chart.lines) {
        Series entry;
        entry.label = l.label;
        entry.color = l.color;
        legend.push_back(entry);
    }

    std::lock_guard<std::mutex> lock(plplot_mutex());
    {
        ChartStream pls(file);
        set_height_colours(*pls);
        pls->vpor(0.11, 0.80, 0.12, 0.91);
        pls->wind(xr.first, xr.second, yr.first, yr.second);
        pls->shades(rows.data(), static_cast<PLINT>(nx), static_cast<PLINT>(ny), nullptr, xr.first,
                    xr.second, yr.first, yr.second, edges.data(), static_cast<PLINT>(edges.size()),
                    1.0, kInk, 0.5, plcallback::fill, true, plcallback::tr1, &grid);
        for (const ContourLine& l : chart.lines) {
            const PLFLT level = to_axis(l.value, chart.log_z);
            pls->col0(kFirstSeries + l.color);
            pls->width(3.0);
            pls->cont(rows.data(), static_cast<PLINT>(nx), static_cast<PLINT>(ny), 1, static_cast<PLINT>(nx), 1,
                      static_cast<PLINT>(ny), &level, 1, plcallback::tr1, &grid);
            pls->width(1.0);
        }
        pls->col0(kInk);
        pls->box(box_options(true, chart.log_x, false).c_str(), 0, 0,
                 box_options(true, chart.log_y, true).c_str(), 0, 0);
        pls->mtex("b", 3.0, 0.5, 0.5, chart.x_label.c_str());
        pls->mtex("l", 5.0, 0.5, 0.5, chart.y_label.c_str());
        pls->schr(0.0, 1.2);
        pls->mtex("t", 1.5, 0.5, 0.5, chart.title.c_str());
        pls->schr(0.0, 0.95);
        draw_series(*pls, chart.points, chart.log_x, chart.log_y);
        draw_legend(*pls, legend);
        if (chart.log_z) {
            // Every step edge labelled with its value (PLplot's own log labels show only whole
            // decades, so a bar spanning less than one had no numbers): "o" calls the function.
            pls->slabelfunc(log_value_label, nullptr);
            draw_colour_bar(*pls, PL_COLORBAR_SHADE | PL_COLORBAR_SHADE_LABEL, chart.z_label, edges, true, "bcvtmo");
            pls->slabelfunc(nullptr, nullptr);
        } else
            draw_colour_bar(*pls, PL_COLORBAR_SHADE | PL_COLORBAR_SHADE_LABEL, chart.z_label, edges, true);
    }
    check_written(file);
}

void write_chart(const SurfaceChart& chart, const std::filesystem::path& file) {
    driver_for(file);
    const std::string what = "surface '" + chart.title + "'";
    check_grid(what, chart.x, chart.y, chart.z, chart.log_x, chart.log_y);
    if (!(chart.altitude >= 0.0 && chart.altitude <= 90.0) ||
        !(chart.azimuth >= -360.0 && chart.azimuth <= 360.0)) {
        std::ostringstream os;
        os << "write_chart: " << what << " view altitude " << chart.altitude << " and azimuth "
           << chart.azimuth << " (degrees) must be in 0..90 and -360..360";
        throw Error(os.str());
    }
    for (const Points3& p : chart.points) {
        const std::string name = "points '" + p.label + "'";
        if (p.x.empty() || p.x.size() != p.y.size() || p.x.size() != p.z.size()) {
            throw Error("write_chart: " + name + " have " + std::to_string(p.x.size()) + " x, " +
                        std::to_string(p.y.size()) + " y and " + std::to_string(p.z.size()) +
                        " z values; give the same, non-zero number");
        }
        if (p.color < -1 || p.color >= kSeriesColours) {
            throw Error("write_chart: " + name + " have colour " + std::to_string(p.color) +
                        "; use -1 (automatic) or a palette index 0.." + std::to_string(kSeriesColours - 1));
        }
        check_values(p.x, chart.log_x, name + " x");
        check_values(p.y, chart.log_y, name + " y");
        check_values(p.z, false, name + " z");
    }

    const std::size_t nx = chart.x.size(), ny = chart.y.size();
    const std::vector<double> gx = to_axis(chart.x, chart.log_x), gy = to_axis(chart.y, chart.log_y);
    // The colours span the surface; the box also holds the markers (a computed value may lie
    // off the fitted surface).
    const auto [z_lo, z_hi] = height_range(chart.z);
    double box_lo = z_lo, box_hi = z_hi;
    for (const Points3& p : chart.points) {
        box_lo = std::min(box_lo, *std::min_element(p.z.begin(), p.z.end()));
        box_hi = std::max(box_hi, *std::max_element(p.z.begin(), p.z.end()));
    }
    std::vector<const PLFLT*> rows(nx);
    for (std::size_t i = 0; i < nx; ++i) rows[i] = chart.z.data() + i * ny;
    // Markers drawn as Series for the legend (label, colour, symbol).
    std::vector<Series> legend;
    for (const Points3& p : chart.points) legend.push_back({p.label, {}, {}, LineStyle::Points, p.color});
    const std::string x_opt = chart.log_x ? "bnstul" : "bnstu", y_opt = chart.log_y ? "bnstul" : "bnstu";

    std::lock_guard<std::mutex> lock(plplot_mutex());
    {
        ChartStream pls(file);
        set_height_colours(*pls);
        pls->vpor(0.02, 0.84, 0.03, 0.92);
        // Fits the box as plw3d projects it at the default view, with room for the legend below.
        pls->wind(-1.0, 1.0, -0.75, 1.2);
        pls->w3d(1.0, 1.0, 1.0, gx.front(), gx.back(), gy.front(), gy.back(), box_lo, box_hi,
                 chart.altitude, chart.azimuth);
        pls->col0(kInk);
        pls->box3(x_opt.c_str(), chart.x_label.c_str(), 0.0, 0, y_opt.c_str(), chart.y_label.c_str(), 0.0, 0,
                  "bdfnstu", chart.z_label.c_str(), 0.0, 0);
        pls->surf3d(gx.data(), gy.data(), rows.data(), static_cast<PLINT>(nx), static_cast<PLINT>(ny),
                    MAG_COLOR, nullptr, 0);
        for (std::size_t k = 0; k < chart.points.size(); ++k) {
            const Points3& p = chart.points[k];
            const std::vector<double> px = to_axis(p.x, chart.log_x), py = to_axis(p.y, chart.log_y);
            pls->col0(colour_of(legend[k], k));
            pls->schr(0.0, 0.6);
            pls->string3(static_cast<PLINT>(px.size()), px.data(), py.data(), p.z.data(), kMarker);
        }
        pls->schr(0.0, 1.2);
        pls->col0(kInk);
        pls->mtex("t", 1.5, 0.5, 0.5, chart.title.c_str());
        pls->schr(0.0, 0.95);
        draw_legend(*pls, legend, PL_POSITION_BOTTOM | PL_POSITION_RIGHT);
        // A finely stepped bar with ordinary ticks, not PL_COLORBAR_GRADIENT: the pngcairo
        // driver never frees the cairo pattern of a gradient (seen by LeakSanitizer).
        constexpr int kSteps = 64;
        std::vector<PLFLT> steps(kSteps + 1);
        for (int k = 0; k <= kSteps; ++k) steps[static_cast<std::size_t>(k)] = z_lo + (z_hi - z_lo) * k / kSteps;
        draw_colour_bar(*pls, PL_COLORBAR_SHADE, chart.z_label, steps, false);
    }
    check_written(file);
}

}  // namespace crushpad::core
