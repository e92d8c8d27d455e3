#include "studies/runner/kinds/kind_crush_chart.hpp"
#include "studies/runner/results/summary.hpp"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <cstdio>
#include <set>

#include <nlohmann/json.hpp>

#include "core/crush.hpp"
#include "core/hic.hpp"
#include "studies/runner/cli/hic_window.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/kinds/us_units.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies {
namespace {

using core::Dimension;
using namespace us_units;

Schema crush_chart_schema() {
    Schema s;
    s.quantity("velocity.min", Dimension::Velocity, "lowest impact velocity of the chart").default_text("10 ft/s").above(0.0);
    s.quantity("velocity.max", Dimension::Velocity, "highest impact velocity of the chart (above velocity.min)")
        .default_text("50 ft/s").above(0.0).at_most(100.0);
    s.integer("velocity.points", "number of velocities, evenly spaced from min to max").default_value(81).at_least(2).at_most(100000);

    Schema limit;
    limit.string("name", "short name of the limit, used in CSV column names (e.g. adult)").file_safe_name();
    limit.number("hic", "the HIC limit").above(0.0).at_most(100000.0);
    limit.string("label", "legend text (default: the name)").default_text("");
    s.tables("limits", std::move(limit), "the HIC limits drawn, one [[limits]] section each")
        .default_toml("[{name = \"adult\", hic = 1000}, {name = \"child\", hic = 1200}]")
        .items(1, 12);
    s.strings("hic.windows", "HIC windows drawn for every limit: none (unlimited), 36ms (HIC36), 15ms (HIC15)")
        .default_texts({"none", "36ms", "15ms"}).one_of({"none", "36ms", "15ms"}).items(1, 3);
    s.quantity("hic.gravity", Dimension::Acceleration,
               "the g of eq. 3.4 and of the acceleration in g that HIC uses (the seed used 9.81 m/s^2)")
        .default_text("9.80665 m/s^2").above(0.0).at_most(100.0);
    s.quantities("report.reference_velocities", Dimension::Velocity,
                 "velocities tabulated in the report and summary.json (and checked when padding.available_crush is given)")
        .default_texts({"36 ft/s"}).above(0.0).at_most(100.0).items(0, 20);
    s.quantity("padding.available_crush", Dimension::Length,
               "crush depth the padding offers (usable thickness); when given, each curve is checked at the "
               "reference velocities and its highest admissible velocity is reported")
        .make_optional().above(0.0).at_most(10.0);
    // FE curves.
    Schema material;
    material.string("name", "the material's name in the legend and the tables (e.g. seed_rigid_foam)").file_safe_name();
    material.string("model", "a head_impact study file (relative to this one): headform, padding with this material, "
                             "solver; its thickness and velocity are set by the search");
    s.tables("fe.materials", std::move(material),
             "padding materials whose minimum thickness is found with fe_head, one [[fe.materials]] section each; "
             "none: only the ideal curves")
        .make_optional()
        .items(1, 8);
    s.quantities("fe.velocities", Dimension::Velocity, "impact velocities of the FE points (each a root search)")
        .default_texts({"10 ft/s", "20 ft/s", "30 ft/s", "40 ft/s", "50 ft/s"})
        .above(0.0)
        .at_most(100.0)
        .items(1, 40);
    s.strings("fe.limits", "names of the [[limits]] searched for (empty: every limit)").default_texts({}).items(0, 12);
    s.string("fe.response", "the HIC of the FE run held at the limit: hic (unlimited window), hic36 or hic15")
        .default_text("hic")
        .one_of({"hic", "hic36", "hic15"});
    s.string("fe.thickness_key", "the model key of the thickness searched over").default_text("padding.layers[1].thickness");
    s.string("fe.velocity_key", "the model key of the impact velocity").default_text("headform.velocity");
    s.quantity("fe.thickness_min", Dimension::Length, "thinnest padding the search may try").default_text("5 mm").above(0.0);
    s.quantity("fe.thickness_max", Dimension::Length, "thickest padding the search may try (above fe.thickness_min)")
        .default_text("0.6 m")
        .above(0.0)
        .at_most(10.0);
    s.number("fe.hic_tolerance", "a thickness is accepted when its HIC is within this fraction of the limit")
        .default_value(0.02)
        .above(0.0)
        .at_most(0.5);
    s.quantity("fe.thickness_tolerance", Dimension::Length, "or when the bracket is narrower than this")
        .default_text("0.5 mm")
        .above(0.0);
    s.integer("fe.threads", "searches run at once (each FE run single-threaded); 0: every core").default_value(0).at_least(0).at_most(1024);
    return s;
}

std::string curve_key(const CrushCurve& c) {
    const std::string w = std::isinf(c.max_window) ? "unlimited" : "hic" + fmt("%g", c.max_window * 1e3);
    return c.limit + "_" + w;
}

std::string curve_label(const CrushChartInputs::Limit& limit, double window) {
    const std::string who = limit.label.empty() ? limit.name : limit.label;
    return who + ", HIC " + fmt("%g", limit.hic) +
           (std::isinf(window) ? ", unlimited window" : ", " + hic_window_criterion(window));
}

const CrushChartInputs::Limit& limit_of(const CrushChartInputs& in, const CrushCurve& c) {
    for (const auto& l : in.limits)
        if (l.name == c.limit) return l;
    throw Error("internal: no limit " + c.limit);
}

core::CsvTable curves_table(const CrushChartResult& r) {
    core::CsvTable t;
    t.names = {"velocity", "velocity_ft_s"};
    t.units = {"m/s", "ft/s"};
    t.columns.push_back(r.velocity);
    std::vector<double> v_ft;
    for (double v : r.velocity) v_ft.push_back(v / ft);
    t.columns.push_back(v_ft);
    for (const CrushCurve& c : r.curves) {
        t.names.push_back("crush_" + curve_key(c));
        t.units.push_back("m");
        t.columns.push_back(c.crush);
    }
    for (const CrushCurve& c : r.curves) {
        t.names.push_back("crush_" + curve_key(c) + "_in");
        t.units.push_back("in");
        std::vector<double> inches;
        for (double x : c.crush) inches.push_back(x / in);
        t.columns.push_back(inches);
    }
    return t;
}

core::LineChart chart_of(const CrushChartInputs& inputs, const CrushChartResult& r, const FeCrushResult* fe) {
    static const int palette[] = {0, 1, 2, 3, 4, 5, 6, 8, 9};  // core::write_chart's palette, grey (7) left out
    core::LineChart chart;
    chart.title = fe ? "Minimum crush: ideal padding (seed eq. 3.4) and FE padding materials"
                     : "Minimum crush of an ideal padding (seed eq. 3.4)";
    chart.x_label = "impact velocity (m/s)";
    chart.y_label = "minimum crush (m)";
    chart.x2 = core::SecondaryAxis{1.0 / ft, "impact velocity (ft/s)"};
    chart.y2 = core::SecondaryAxis{1.0 / in, "minimum crush (in)"};
    for (const CrushCurve& c : r.curves) {
        std::size_t li = 0, wi = 0;
        while (inputs.limits[li].name != c.limit) ++li;
        while (inputs.windows[wi] != c.max_window) ++wi;
        core::Series s;
        s.label = curve_label(inputs.limits[li], c.max_window);
        s.x = r.velocity;
        s.y = c.crush;
        s.style = wi == 0 ? core::LineStyle::Solid : wi == 1 ? core::LineStyle::Dashed : core::LineStyle::Dotted;
        s.color = palette[li % std::size(palette)];
        chart.series.push_back(std::move(s));
    }
    if (inputs.available_crush) {
        core::Series a;
        a.label = "available crush " + fmt("%.3g", *inputs.available_crush) + " m (" +
                  fmt("%.3g", *inputs.available_crush / in) + " in)";
        a.x = {r.velocity.front(), r.velocity.back()};
        a.y = {*inputs.available_crush, *inputs.available_crush};
        a.style = core::LineStyle::Dotted;
        a.color = 7;  // grey
        chart.series.push_back(std::move(a));
    }
    if (fe) {
        static const int fe_palette[] = {5, 4, 9, 8, 6};  // brown, purple, cyan, olive, pink
        for (std::size_t ci = 0; ci < fe->curves.size(); ++ci) {
            const FeCrushCurve& c = fe->curves[ci];
            std::size_t mi = 0, li = 0;
            while (inputs.fe.materials[mi].name != c.material) ++mi;
            while (inputs.limits[li].name != c.limit) ++li;
            core::Series s;
            s.label = "FE: " + c.material + ", HIC " + fmt("%g", c.hic);
            for (std::size_t i = 0; i < c.velocity.size(); ++i)
                if (c.points[i].converged) {
                    s.x.push_back(c.velocity[i]);
                    s.y.push_back(c.points[i].x);
                }
            if (s.x.empty()) continue;
            // One colour per material; the first limit joined by lines, the others points only
            // (a padding on the verge of bottoming out meets both limits at the same thickness).
            s.style = li == 0 ? core::LineStyle::LinePoints : core::LineStyle::Points;
            s.color = fe_palette[mi % std::size(fe_palette)];
            chart.series.push_back(std::move(s));
        }
    }
    chart.x_range = std::make_pair(r.velocity.front(), r.velocity.back());
    // core::write_chart puts the legend in the top right corner, where these curves end: leave
    // the upper part of the plot to the legend.
    double top = inputs.available_crush.value_or(0.0);
    for (const CrushCurve& c : r.curves) top = std::max(top, c.crush.back());
    if (fe)
        for (const FeCrushCurve& c : fe->curves)
            for (const auto& p : c.points)
                if (p.converged) top = std::max(top, p.x);
    chart.y_range = std::make_pair(0.0, top * (1.25 + 0.1 * static_cast<double>(chart.series.size())));
    return chart;
}

// One row per FE point of a curve: where its search ended and how.
core::CsvTable fe_table(const FeCrushCurve& c) {
    core::CsvTable t;
    t.names = {"velocity", "velocity_ft_s", "thickness", "thickness_in", "hic", "converged", "fe_runs", "ideal_crush",
               "ratio_to_ideal"};
    t.units = {"m/s", "ft/s", "m", "in", "1", "1", "1", "m", "1"};
    t.columns.resize(t.names.size());
    for (std::size_t i = 0; i < c.velocity.size(); ++i) {
        const doe::RootResult& p = c.points[i];
        const double nan = std::nan("");
        const std::vector<double> row = {c.velocity[i], c.velocity[i] / ft, p.converged ? p.x : nan,
                                         p.converged ? p.x / in : nan, p.value, p.converged ? 1.0 : 0.0,
                                         static_cast<double>(p.evaluations), c.ideal_crush[i],
                                         p.converged ? p.x / c.ideal_crush[i] : nan};
        for (std::size_t k = 0; k < row.size(); ++k) t.columns[k].push_back(row[k]);
    }
    return t;
}

nlohmann::json fe_json(const FeCrushResult& fe) {
    nlohmann::json curves = nlohmann::json::array();
    for (const FeCrushCurve& c : fe.curves) {
        nlohmann::json points = nlohmann::json::array();
        for (std::size_t i = 0; i < c.velocity.size(); ++i) {
            const doe::RootResult& p = c.points[i];
            points.push_back({{"velocity_m_s", c.velocity[i]},
                              {"converged", p.converged},
                              {"thickness_m", p.converged ? nlohmann::json(p.x) : nlohmann::json(nullptr)},
                              {"hic", p.value},
                              {"fe_runs", p.evaluations},
                              {"ideal_crush_m", c.ideal_crush[i]},
                              {"message", p.message}});
        }
        curves.push_back({{"material", c.material}, {"limit", c.limit}, {"hic_limit", c.hic}, {"points", points}});
    }
    return {{"curves", curves}, {"fe_runs", fe.runs}, {"reused_runs", fe.reused}, {"failed_runs", fe.failed}, {"invalid_points", fe.invalid}, {"wall_time_s", fe.wall_time}};
}

std::string fe_report(const CrushChartInputs& inputs, const FeCrushResult& fe) {
    std::string md = "## Real padding materials (fe_head)\n\n";
    md += "For each material, limit and velocity, the least thickness of the padding whose FE head-impact run keeps " +
          inputs.fe.response + " at the limit (within " + fmt("%g", 100.0 * inputs.fe.hic_tolerance) +
          "%), found by a bracketing root search over thickness (Brent), the searches in parallel. Each material is "
          "its own head_impact model:\n\n";
    for (const auto& m : inputs.fe.materials) md += "- " + m.name + ": `" + m.model.string() + "`\n";
    md += "\n" + std::to_string(fe.runs) + " FE runs in " + fmt("%.1f", fe.wall_time) + " s of wall time (" +
          std::to_string(fe.reused) + " reused from fe_runs.csv; " + std::to_string(fe.failed) +
          " failed, the padding crushed flat, and counted as failing the limit; a run that bottomed out counts as failing "
          "it too; " + std::to_string(fe.invalid) + " points whose own run is INVALID are left out, not results, with "
          "the reasons in the table below). Each point keeps HIC within the tolerance "
          "of the limit or, where HIC jumps across the limit within the thickness tolerance (a padding on the verge "
          "of bottoming out), is the thinnest padding tried at and above which every one tried passes. Drawn on the chart as points joined by lines; "
          "data per curve in fe_crush_<material>_<limit>.csv.\n\n";
    md += "| material | limit | velocity (ft/s) | thickness (m) | (in) | HIC there | x ideal crush | FE runs | note |\n"
          "|---|---|---|---|---|---|---|---|---|\n";
    for (const FeCrushCurve& c : fe.curves)
        for (std::size_t i = 0; i < c.velocity.size(); ++i) {
            const doe::RootResult& p = c.points[i];
            md += "| " + c.material + " | " + c.limit + " (" + fmt("%g", c.hic) + ") | " + fmt("%.1f", c.velocity[i] / ft) + " | " +
                  (p.converged ? fmt("%.4f", p.x) + " | " + fmt("%.2f", p.x / in) : std::string("- | -")) + " | " +
                  fmt("%.0f", p.value) + " | " + (p.converged ? fmt("%.2f", p.x / c.ideal_crush[i]) : std::string("-")) + " | " +
                  std::to_string(p.evaluations) + " | " + (p.converged ? std::string() : p.message) + " |\n";
        }
    md += "\nA real padding needs more than the ideal crush: its force builds up instead of starting at the plateau, "
          "it rises as the foam densifies, and the head must stop before the padding bottoms out on the backing. "
          "Where no thickness in the search range meets the limit the row says why; every FE run is in fe_runs.csv.\n";
    return md;
}

struct ReferencePoint {
    double velocity;
    struct Row {
        const CrushCurve* curve;
        core::IdealStop stop;
        std::optional<bool> pass;
    };
    std::vector<Row> rows;
};

std::vector<ReferencePoint> reference_points(const CrushChartInputs& inputs, const CrushChartResult& r) {
    std::vector<ReferencePoint> out;
    for (double v : inputs.reference_velocities) {
        ReferencePoint p{v, {}};
        for (const CrushCurve& c : r.curves) {
            ReferencePoint::Row row{&c, core::ideal_stop(v, c.hic, c.max_window, inputs.gravity), std::nullopt};
            if (inputs.available_crush) row.pass = row.stop.crush <= *inputs.available_crush;
            p.rows.push_back(row);
        }
        out.push_back(std::move(p));
    }
    return out;
}

std::string report_markdown(const StudyFile& study, const CrushChartInputs& inputs, const CrushChartResult& r,
                            const std::vector<ReferencePoint>& refs) {
    std::string md = "# " + study.name + ": minimum crush of an ideal padding\n\n";
    if (!study.description.empty()) md += study.description + "\n\n";
    md += "Study kind `crush_chart`, from `" + study.file + "`.\n\n";
    md += "![Minimum crush versus impact velocity](crush_chart.png)\n\n";
    md += "Vector version: [crush_chart.svg](crush_chart.svg). Data: [crush_chart.csv](crush_chart.csv) "
          "(every curve, in m and in). Inputs and numbers: [summary.json](summary.json).\n\n";
    md += "## What the chart shows\n\n"
          "An ideal padding crushes at a constant force, so the head sees a rectangular deceleration "
          "pulse of level A (in g) and length T. For such a pulse HIC = T A^2.5 (seed eq. 3.2), the "
          "velocity change is dv = g A T and the crush is dx = dv T / 2 (eq. 3.3). Eliminating T "
          "and A gives the least crush that keeps HIC at the limit (seed eq. 3.4):\n\n"
          "    dx = dv^(8/3) * [1 / (8 HIC^2 g^5)]^(1/3)\n\n"
          "With a capped window w (HIC36: 36 ms, HIC15: 15 ms) only w A^2.5 counts once the pulse is "
          "longer than w, so a longer, gentler pulse passes and the crush needed is\n\n"
          "    dx = dv^2 / (2 g) * (w / HIC)^(2/5)   when T > w   (otherwise eq. 3.4 holds)\n\n"
          "The head is assumed to stop completely (dv = impact velocity), as in the seed. Any real "
          "padding needs more than this: it is not perfectly rectangular, and it must not bottom out. "
          "This is the chart of the seed's section 3.5 (its text calls it Figure 3.9; its list of "
          "figures captions it FIGURE 3.10, \"variation of minimum required crush with impact "
          "velocity resulting in a HIC of 1000\"); here it is drawn for each HIC limit and window.\n\n";
    md += "## Key numbers\n\n";
    md += "- g = " + fmt("%.5f", inputs.gravity) + " m/s^2. Coefficient of eq. 3.4 for HIC 1000: " +
          fmt("%.4f", core::min_crush_ideal(1.0, 1000.0, inputs.gravity) * 1e6) +
          "e-6 m/(m/s)^(8/3) (the seed's eq. 3.5 gives 111.2213e-6 with g = 9.81; crushpad with 9.81: " +
          fmt("%.4f", core::min_crush_ideal(1.0, 1000.0, 9.81) * 1e6) + "e-6).\n";
    md += "- The seed's check (section 3.5): dv = 15 m/s and HIC 1212 give " +
          fmt("%.4f", core::min_crush_ideal(15.0, 1212.0, inputs.gravity)) +
          " m (seed: 0.133 m; its rigid-foam FE run crushed 0.123 m).\n";
    for (const auto& limit : inputs.limits)
        for (double w : inputs.windows) {
            if (std::isinf(w)) continue;
            // The ideal pulse lengthens as T = 2 dx / dv ~ dv^(5/3): the cap acts above this velocity.
            const double v_cap = std::pow(w / core::ideal_stop(1.0, limit.hic, core::unlimited_window, inputs.gravity).duration, 3.0 / 5.0);
            md += "- " + hic_window_criterion(w) + " at HIC " + fmt("%g", limit.hic) + ": the ideal pulse is longer than " +
                  fmt("%g", w * 1e3) + " ms above " + fmt("%.2f", v_cap) + " m/s (" + fmt("%.1f", v_cap / ft) +
                  " ft/s); below that the curve equals the unlimited-window one.\n";
        }
    md += "- Velocities " + fmt("%.3f", inputs.velocity_min) + " to " + fmt("%.3f", inputs.velocity_max) + " m/s (" +
          fmt("%.1f", inputs.velocity_min / ft) + " to " + fmt("%.1f", inputs.velocity_max / ft) + " ft/s), " +
          std::to_string(inputs.points) + " points.\n\n";
    for (const ReferencePoint& p : refs) {
        md += "### At " + fmt("%.2f", p.velocity) + " m/s (" + fmt("%.1f", p.velocity / ft) + " ft/s)\n\n";
        md += "| curve | minimum crush (m) | (in) | pulse length (ms) | level (g) |";
        md += inputs.available_crush ? " fits the available crush |\n|---|---|---|---|---|---|\n" : "\n|---|---|---|---|---|\n";
        for (const auto& row : p.rows) {
            md += "| " + curve_label(limit_of(inputs, *row.curve), row.curve->max_window) + " | " +
                  fmt("%.4f", row.stop.crush) + " | " + fmt("%.2f", row.stop.crush / in) + " | " +
                  fmt("%.1f", row.stop.duration * 1e3) + " | " + fmt("%.1f", row.stop.acceleration_g) + " |";
            if (row.pass) md += *row.pass ? " pass |" : " **FAIL** |";
            md += "\n";
        }
        md += "\n";
    }
    if (inputs.available_crush) {
        md += "## With the available crush of " + fmt("%.4f", *inputs.available_crush) + " m (" +
              fmt("%.2f", *inputs.available_crush / in) + " in)\n\n| curve | highest impact velocity (m/s) | (ft/s) |\n|---|---|---|\n";
        for (const CrushCurve& c : r.curves)
            md += "| " + curve_label(limit_of(inputs, c), c.max_window) + " | " + fmt("%.3f", *c.max_velocity) +
                  " | " + fmt("%.1f", *c.max_velocity / ft) + " |\n";
        md += "\n";
    }
    return md;
}

StudyOutcome run_crush_chart(const StudyFile& study, ResultDir& results, const Progress& progress) {
    const CrushChartInputs inputs = CrushChartInputs::from(study.values);
    progress(0.0, "computing curves");
    const CrushChartResult r = compute_crush_chart(inputs);
    const auto refs = reference_points(inputs, r);

    progress(0.3, "writing crush_chart.csv");
    results.write_csv("crush_chart.csv", curves_table(r));
    progress(0.5, "drawing crush_chart.svg and .png");
    std::optional<FeCrushResult> fe;
    if (!inputs.fe.materials.empty()) {
        progress(0.05, "FE root searches over thickness");
        FeCrushSpec spec = inputs.fe;
        spec.cache = results.directory() / "fe_runs.csv";
        fe = compute_fe_crush_curves(spec);
        for (const FeCrushCurve& c : fe->curves) results.write_csv("fe_crush_" + c.material + "_" + c.limit + ".csv", fe_table(c));
    }
    results.write_chart("crush_chart", chart_of(inputs, r, fe ? &*fe : nullptr));

    nlohmann::json curves = nlohmann::json::array();
    for (const CrushCurve& c : r.curves) {
        nlohmann::json j = {{"name", curve_key(c)},
                            {"limit", c.limit},
                            {"hic_limit", c.hic},
                            {"window", hic_window_label(c.max_window)},
                            {"coefficient_m_per_mps_8_3", core::min_crush_ideal(1.0, c.hic, inputs.gravity)},
                            {"crush_at_velocity_min_m", c.crush.front()},
                            {"crush_at_velocity_max_m", c.crush.back()}};
        if (c.max_velocity) j["max_velocity_for_available_crush_m_s"] = *c.max_velocity;
        curves.push_back(j);
    }
    nlohmann::json reference = nlohmann::json::array(), checks = nlohmann::json::array();
    bool all_pass = true;
    for (const ReferencePoint& p : refs) {
        nlohmann::json rows = nlohmann::json::array();
        for (const auto& row : p.rows) {
            rows.push_back({{"curve", curve_key(*row.curve)},
                            {"crush_m", row.stop.crush},
                            {"crush_in", row.stop.crush / in},
                            {"duration_s", row.stop.duration},
                            {"acceleration_g", row.stop.acceleration_g}});
            if (row.pass) {
                all_pass = all_pass && *row.pass;
                checks.push_back({{"criterion", "required crush <= available crush"},
                                  {"curve", curve_key(*row.curve)},
                                  {"velocity_m_s", p.velocity},
                                  {"value_m", row.stop.crush},
                                  {"limit_m", *inputs.available_crush},
                                  {"pass", *row.pass},
                                  {"margin", 1.0 - row.stop.crush / *inputs.available_crush}});
            }
        }
        reference.push_back({{"velocity_m_s", p.velocity}, {"velocity_ft_s", p.velocity / ft}, {"curves", rows}});
    }
    const bool has_checks = !checks.empty();

    StudyOutcome outcome;
    if (has_checks) {
        outcome.verdict = all_pass ? core::Verdict::Pass : core::Verdict::Fail;
        outcome.verdict_text = all_pass ? "PASS" : "FAIL: a curve needs more crush than padding.available_crush offers";
    }
    for (const ReferencePoint& p : refs)
        for (const auto& row : p.rows)
            outcome.lines.push_back(fmt("%6.2f", p.velocity) + " m/s (" + fmt("%4.1f", p.velocity / ft) + " ft/s)  " +
                                    curve_label(limit_of(inputs, *row.curve), row.curve->max_window) + ": crush " +
                                    fmt("%.4f", row.stop.crush) + " m (" + fmt("%.2f", row.stop.crush / in) + " in)" +
                                    (row.pass ? (*row.pass ? "  pass" : "  FAIL") : ""));

    if (has_checks) {
        std::size_t failed = 0;
        for (const auto& c : checks) failed += c["pass"].get<bool>() ? 0 : 1;
        outcome.lines.push_back(std::to_string(failed) + " of " + std::to_string(checks.size()) +
                                " checks fail: the required crush exceeds the available " +
                                fmt("%.4g", *inputs.available_crush) + " m (" + fmt("%.3g", *inputs.available_crush / in) +
                                " in) at those velocities");
    }
    progress(0.8, "writing report.md and summary.json");
    std::string md = report_markdown(study, inputs, r, refs);
    if (fe) md += fe_report(inputs, *fe);
    results.write_text("report.md", md);
    write_summary(study, results, {
        {"inputs", study.values.to_json()},
        {"outputs", {{"curves", curves}, {"reference", reference}, {"fe", fe ? fe_json(*fe) : nlohmann::json(nullptr)}}},
        {"checks", checks},
        {"pass", has_checks ? nlohmann::json(all_pass) : nlohmann::json(nullptr)},
    });
    progress(1.0, "done");
    return outcome;
}

}  // namespace

CrushChartInputs CrushChartInputs::from(const Values& v) {
    CrushChartInputs in;
    in.velocity_min = v.number("velocity.min");
    in.velocity_max = v.number("velocity.max");
    if (in.velocity_max <= in.velocity_min)
        throw v.error("velocity.max", fmt("%g", in.velocity_max) + " m/s is not above velocity.min (" +
                                          fmt("%g", in.velocity_min) + " m/s); give a larger velocity.max");
    in.points = static_cast<int>(v.integer("velocity.points"));
    std::set<std::string> names;
    for (const Values& t : v.tables("limits")) {
        Limit l{t.string("name"), t.number("hic"), t.string("label")};
        if (!names.insert(l.name).second)
            throw t.error("name", "\"" + l.name + "\" names two limits; give each [[limits]] its own name");
        in.limits.push_back(std::move(l));
    }
    std::set<std::string> seen;
    for (const std::string& w : v.strings("hic.windows")) {
        if (!seen.insert(w).second) throw v.error("hic.windows", "\"" + w + "\" is listed twice; list each window once");
        in.windows.push_back(parse_hic_window(w));
    }
    in.gravity = v.number("hic.gravity");
    in.reference_velocities = v.numbers("report.reference_velocities");
    if (v.has("padding.available_crush")) in.available_crush = v.number("padding.available_crush");
    const std::filesystem::path here = std::filesystem::path(v.file()).parent_path();
    FeCrushSpec& fe = in.fe;
    std::set<std::string> materials;
    static const std::vector<Values> none;
    for (const Values& t : v.has("fe.materials") ? v.tables("fe.materials") : none) {
        if (!materials.insert(t.string("name")).second)
            throw t.error("name", "\"" + t.string("name") + "\" names two materials; give each its own name");
        fe.materials.push_back({t.string("name"), here / t.string("model")});
    }
    const auto& wanted = v.strings("fe.limits");
    for (const std::string& w : wanted)
        if (!names.count(w)) throw v.error("fe.limits", "\"" + w + "\" is not the name of a [[limits]] section");
    for (const Limit& l : in.limits)
        if (wanted.empty() || std::find(wanted.begin(), wanted.end(), l.name) != wanted.end())
            fe.limits.push_back({l.name, l.hic});
    fe.velocities = v.numbers("fe.velocities");
    fe.response = v.string("fe.response");
    fe.thickness_key = v.string("fe.thickness_key");
    fe.velocity_key = v.string("fe.velocity_key");
    fe.thickness_min = v.number("fe.thickness_min");
    fe.thickness_max = v.number("fe.thickness_max");
    if (!(fe.thickness_max > fe.thickness_min))
        throw v.error("fe.thickness_max", "must be above fe.thickness_min (" + fmt("%g", fe.thickness_min) + " m)");
    fe.hic_tolerance = v.number("fe.hic_tolerance");
    fe.thickness_tolerance = v.number("fe.thickness_tolerance");
    fe.threads = static_cast<int>(v.integer("fe.threads"));
    fe.gravity = in.gravity;
    for (std::size_t i = 0; i < fe.materials.size(); ++i) {
        FeCrushSpec one = fe;
        one.materials = {fe.materials[i]};
        try {
            check_fe_crush(one);
        } catch (const Error& e) {
            throw v.tables("fe.materials")[i].error("model", e.what());
        }
    }
    return in;
}

double min_crush(double velocity, double hic, double max_window, double gravity) {
    return std::isinf(max_window) ? core::min_crush_ideal(velocity, hic, gravity)
                                  : core::min_crush_ideal_windowed(velocity, hic, max_window, gravity);
}

double velocity_for_crush(double crush, double hic, double max_window, double gravity) {
    // The crush grows monotonically with velocity: bracket, then bisect to machine precision.
    double lo = 0.0, hi = 1.0;
    while (min_crush(hi, hic, max_window, gravity) < crush) {
        lo = hi;
        hi *= 2.0;
        if (hi > 1e6) throw Error("no velocity below 1e6 m/s needs a crush of " + fmt("%g", crush) + " m");
    }
    for (int i = 0; i < 200 && hi - lo > 1e-14 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (min_crush(mid, hic, max_window, gravity) < crush ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

CrushChartResult compute_crush_chart(const CrushChartInputs& in) {
    CrushChartResult r;
    const int n = in.points;
    for (int i = 0; i < n; ++i)
        r.velocity.push_back(i == n - 1 ? in.velocity_max
                                        : in.velocity_min + (in.velocity_max - in.velocity_min) * i / (n - 1));
    for (const auto& limit : in.limits)
        for (double w : in.windows) {
            CrushCurve c{limit.name, limit.hic, w, {}, std::nullopt};
            for (double v : r.velocity) c.crush.push_back(min_crush(v, limit.hic, w, in.gravity));
            if (in.available_crush) c.max_velocity = velocity_for_crush(*in.available_crush, limit.hic, w, in.gravity);
            r.curves.push_back(std::move(c));
        }
    return r;
}

StudyKind crush_chart_kind() {
    return {"crush_chart",
            "Minimum crush of an ideal padding versus impact velocity for named HIC limits and windows "
            "(seed eq. 3.4; the chart of its section 3.5). Writes crush_chart.csv, crush_chart.svg/.png, "
            "summary.json and report.md.",
            crush_chart_schema(), [](const StudyFile& study) { CrushChartInputs::from(study.values); },
            run_crush_chart,
            nullptr};
}

}  // namespace crushpad::studies
