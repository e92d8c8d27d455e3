// Charts: files written, valid (SVG parses as XML with the title in it, PNG has its signature),
// and every bad input an Error.
#include "core/chart.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"

namespace crushpad::core {
namespace {

namespace fs = std::filesystem;

class ChartTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("crushpad_chart_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        if (!std::getenv("CRUSHPAD_KEEP_CHARTS")) fs::remove_all(dir_);
    }
    fs::path dir_;
};

std::string read(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A light XML well-formedness check: one root, every tag closed in order, no stray '<'.
bool well_formed_xml(const std::string& text) {
    std::vector<std::string> open;
    std::size_t pos = 0;
    bool root_seen = false;
    while ((pos = text.find('<', pos)) != std::string::npos) {
        const std::size_t end = text.find('>', pos);
        if (end == std::string::npos) return false;
        const std::string tag = text.substr(pos + 1, end - pos - 1);
        pos = end + 1;
        if (tag.empty()) return false;
        if (tag[0] == '?' || tag[0] == '!') continue;  // declaration, comment, doctype
        if (tag[0] == '/') {
            const std::string name = tag.substr(1, tag.find_first_of(" \t\n") - 1);
            if (open.empty() || open.back() != name) return false;
            open.pop_back();
            continue;
        }
        const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
        if (open.empty()) {
            if (root_seen) return false;
            root_seen = true;
        }
        if (tag.back() != '/') open.push_back(name);
    }
    return root_seen && open.empty();
}

// The document with character references decoded (PLplot's SVG driver writes every character
// of a text as &#xNN;), ASCII only: enough to find the labels.
std::string decoded(const std::string& xml) {
    std::string out;
    for (std::size_t k = 0; k < xml.size(); ++k) {
        if (xml.compare(k, 3, "&#x") == 0) {
            const std::size_t end = xml.find(';', k);
            out += static_cast<char>(std::stoul(xml.substr(k + 3, end - k - 3), nullptr, 16));
            k = end;
        } else {
            out += xml[k];
        }
    }
    return out;
}

// The texts of the SVG's <tspan> elements, joined by newlines.
std::string svg_texts(const std::string& xml) {
    const std::string text = decoded(xml);
    std::string out;
    std::size_t pos = 0;
    while ((pos = text.find("<tspan", pos)) != std::string::npos) {
        const std::size_t start = text.find('>', pos) + 1, end = text.find("</tspan>", start);
        out += text.substr(start, end - start) + "\n";
        pos = end;
    }
    return out;
}

LineChart hic_like_chart() {
    LineChart c;
    c.title = "Head acceleration, HIC36 = 812";
    c.x_label = "time (ms)";
    c.y_label = "resultant acceleration (g)";
    Series pulse{"head resultant", {}, {}, LineStyle::Solid, -1};
    Series limit{"80 g", {0.0, 40.0}, {80.0, 80.0}, LineStyle::Dashed, 1};
    for (int k = 0; k <= 400; ++k) {
        const double t = 0.1 * k;
        pulse.x.push_back(t);
        pulse.y.push_back(t > 5 && t < 25 ? 120.0 * std::sin(3.14159265 * (t - 5) / 20) : 0.0);
    }
    c.series = {pulse, limit};
    c.bands = {{8.3, 21.7, "HIC window"}};
    c.annotations = {{26.0, 100.0, "HIC = 812"}};
    c.y2 = SecondaryAxis{9.80665, "acceleration (m/s#u2#d)"};
    return c;
}

TEST_F(ChartTest, LineChartToSvgAndPng) {
    const LineChart c = hic_like_chart();
    write_chart(c, dir_ / "hic.svg");
    write_chart(c, dir_ / "hic.png");
    const std::string svg = read(dir_ / "hic.svg");
    ASSERT_GT(svg.size(), 1000u);
    EXPECT_TRUE(well_formed_xml(svg));
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    const std::string texts = svg_texts(svg);
    EXPECT_NE(texts.find("Head acceleration, HIC36 = 812\n"), std::string::npos) << texts;
    EXPECT_NE(texts.find("time (ms)\n"), std::string::npos);
    EXPECT_NE(texts.find("resultant acceleration (g)\n"), std::string::npos);
    EXPECT_NE(texts.find("head resultant\n"), std::string::npos);
    EXPECT_NE(texts.find("HIC window\n"), std::string::npos);
    EXPECT_NE(texts.find("HIC = 812\n"), std::string::npos);
    const std::string png = read(dir_ / "hic.png");
    ASSERT_GT(png.size(), 1000u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST_F(ChartTest, SecondaryAxesAndLogAxes) {
    LineChart c;
    c.title = "Minimum crush of an ideal padding";
    c.x_label = "impact velocity (m/s)";
    c.y_label = "crush (m)";
    c.x2 = SecondaryAxis{1.0 / 0.3048, "impact velocity (ft/s)"};
    c.y2 = SecondaryAxis{1.0 / 0.0254, "crush (in)"};
    Series s{"HIC 1000", {}, {}, LineStyle::LinePoints, -1};
    for (int k = 1; k <= 15; ++k) {
        s.x.push_back(k);
        s.y.push_back(111.2e-6 * std::pow(k, 8.0 / 3.0));
    }
    c.series = {s};
    write_chart(c, dir_ / "crush.svg");
    const std::string texts = svg_texts(read(dir_ / "crush.svg"));
    EXPECT_NE(texts.find("crush (in)\n"), std::string::npos) << texts;
    EXPECT_NE(texts.find("impact velocity (ft/s)\n"), std::string::npos);
    c.log_x = c.log_y = true;
    c.title = "Minimum crush, log-log";
    write_chart(c, dir_ / "crush_log.png");
    write_chart(c, dir_ / "crush_log.svg");
    EXPECT_TRUE(well_formed_xml(read(dir_ / "crush_log.svg")));
}

TEST_F(ChartTest, ContourWithColourBarAndMarkers) {
    ContourChart c;
    c.title = "HIC response surface";
    c.x_label = "yield stress (kPa)";
    c.y_label = "modulus (MPa)";
    c.z_label = "HIC";
    for (int i = 0; i < 30; ++i) c.x.push_back(5.0 + i);
    for (int j = 0; j < 20; ++j) c.y.push_back(0.1 * std::pow(1.2, j));
    for (double x : c.x)
        for (double y : c.y) c.z.push_back(600 + 0.8 * std::pow(x - 18, 2) + 300 * std::pow(std::log10(y / 0.8), 2));
    c.log_y = true;
    c.points = {{"design points", {10, 20, 30}, {0.2, 1.0, 2.0}, LineStyle::Points, 1},
                {"optimum", {18}, {0.8}, LineStyle::Points, 3}};
    write_chart(c, dir_ / "surface.svg");
    write_chart(c, dir_ / "surface.png");
    const std::string svg = read(dir_ / "surface.svg");
    EXPECT_TRUE(well_formed_xml(svg));
    EXPECT_NE(svg_texts(svg).find("HIC response surface\n"), std::string::npos);
    EXPECT_EQ(read(dir_ / "surface.png").substr(1, 3), "PNG");
}

SurfaceChart bowl_surface() {
    SurfaceChart c;
    c.title = "HIC over yield stress and modulus";
    c.x_label = "yield stress (kPa)";
    c.y_label = "modulus (Pa)";
    c.z_label = "HIC";
    for (int i = 0; i < 25; ++i) c.x.push_back(5.0 + i);
    for (int j = 0; j < 21; ++j) c.y.push_back(1e6 * std::pow(10.0, 0.1 * j));
    for (double x : c.x)
        for (double y : c.y) c.z.push_back(600 + 0.8 * std::pow(x - 18, 2) + 300 * std::pow(std::log10(y / 1e7), 2));
    c.log_y = true;
    // A computed value above the fitted surface's range: the box must hold it.
    c.points = {{"design points", {10, 20, 28}, {2e6, 1e7, 8e7}, {700, 640, 1200}, 1},
                {"minimum", {18}, {1e7}, {600}, 3}};
    return c;
}

TEST_F(ChartTest, SurfaceWithMarkersToSvgAndPng) {
    const SurfaceChart c = bowl_surface();
    write_chart(c, dir_ / "surface3d.svg");
    write_chart(c, dir_ / "surface3d.png");
    const std::string svg = read(dir_ / "surface3d.svg");
    ASSERT_GT(svg.size(), 20000u);  // 24 x 20 shaded facets, not an empty frame
    EXPECT_TRUE(well_formed_xml(svg));
    const std::string texts = svg_texts(svg);
    for (const char* text : {"HIC over yield stress and modulus\n", "yield stress (kPa)\n", "modulus (Pa)\n",
                             "HIC\n", "design points\n", "minimum\n"})
        EXPECT_NE(texts.find(text), std::string::npos) << text << " not in\n" << texts;
    const std::string png = read(dir_ / "surface3d.png");
    ASSERT_GT(png.size(), 1000u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    SurfaceChart turned = c;
    turned.altitude = 60.0;
    turned.azimuth = -120.0;
    write_chart(turned, dir_ / "turned.svg");
    EXPECT_NE(read(dir_ / "turned.svg"), svg);  // the view angles reach PLplot
}

TEST_F(ChartTest, ChartsFromSeveralThreadsAreSerialised) {
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k) {
        threads.emplace_back([&, k] { write_chart(hic_like_chart(), dir_ / ("t" + std::to_string(k) + ".svg")); });
    }
    for (auto& t : threads) t.join();
    const std::string first = read(dir_ / "t0.svg");
    for (int k = 1; k < 4; ++k) EXPECT_EQ(read(dir_ / ("t" + std::to_string(k) + ".svg")), first);
}

void expect_error(const std::function<void()>& f, const char* fragment) {
    try {
        f();
        FAIL() << "expected an Error containing '" << fragment << "'";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST_F(ChartTest, BadInputIsAnError) {
    const LineChart good = hic_like_chart();
    expect_error([&] { write_chart(good, dir_ / "x.pdf"); }, "has extension '.pdf'; use .svg or .png");
    expect_error([&] { write_chart(good, dir_ / "missing" / "x.svg"); }, "cannot write");
    LineChart empty = good;
    empty.series.clear();
    expect_error([&] { write_chart(empty, dir_ / "x.svg"); }, "has no series");
    LineChart mismatched = good;
    mismatched.series[0].y.pop_back();
    expect_error([&] { write_chart(mismatched, dir_ / "x.svg"); }, "has 401 x and 400 y values");
    LineChart log_zero = good;
    log_zero.log_y = true;
    expect_error([&] { write_chart(log_zero, dir_ / "x.svg"); }, "is not > 0 on a log axis");
    LineChart nan = good;
    nan.series[1].y[0] = std::nan("");
    expect_error([&] { write_chart(nan, dir_ / "x.svg"); }, "not finite");
    LineChart range = good;
    range.x_range = std::pair{5.0, 1.0};
    expect_error([&] { write_chart(range, dir_ / "x.svg"); }, "x_range (5, 1) must be finite and increasing");
    LineChart band = good;
    band.bands[0].x1 = 1.0;
    expect_error([&] { write_chart(band, dir_ / "x.svg"); }, "band 'HIC window'");
    LineChart colour = good;
    colour.series[0].color = 12;
    expect_error([&] { write_chart(colour, dir_ / "x.svg"); }, "palette index 0..9");
    LineChart factor = good;
    factor.y2->factor = 0.0;
    expect_error([&] { write_chart(factor, dir_ / "x.svg"); }, "y2 factor must be > 0");
    ContourChart c;
    c.x = {1, 2};
    c.y = {1, 2, 3};
    c.z = {1, 2, 3, 4, 5};
    expect_error([&] { write_chart(c, dir_ / "c.svg"); }, "nx*ny = 2*3 z values, got 5");
    c.z.push_back(6);
    c.levels = 1;
    expect_error([&] { write_chart(c, dir_ / "c.svg"); }, "levels >= 2, got 1");
    c.levels = 5;
    c.x = {2, 1};
    expect_error([&] { write_chart(c, dir_ / "c.svg"); }, "grid values must increase strictly");
    SurfaceChart surface = bowl_surface();
    surface.z.pop_back();
    expect_error([&] { write_chart(surface, dir_ / "s.svg"); }, "nx*ny = 25*21 z values, got 524");
    surface = bowl_surface();
    surface.altitude = 95.0;
    expect_error([&] { write_chart(surface, dir_ / "s.svg"); }, "altitude 95 and azimuth 45 (degrees) must be in");
    surface = bowl_surface();
    surface.points[0].z.pop_back();
    expect_error([&] { write_chart(surface, dir_ / "s.svg"); }, "have 3 x, 3 y and 2 z values");
    surface = bowl_surface();
    surface.points[1].y[0] = -1.0;
    expect_error([&] { write_chart(surface, dir_ / "s.svg"); }, "is not > 0 on a log axis");
    surface = bowl_surface();
    surface.points[1].color = 10;
    expect_error([&] { write_chart(surface, dir_ / "s.svg"); }, "palette index 0..9");
    surface = bowl_surface();
    surface.y[3] = surface.y[2];
    expect_error([&] { write_chart(surface, dir_ / "s.svg"); }, "surface 'HIC over yield stress and modulus' grid values");
}

}  // namespace
}  // namespace crushpad::core
