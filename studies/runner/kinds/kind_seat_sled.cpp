// Study kind `seat_sled`: the seat frame under the occupant, coupled through the model interface.
// Two model studies are loaded as core::Models - a sled study of one run (occupant::SledModel) and
// a seat_structure study (structures::SeatStructureModel) - and neither library sees the other:
// the seat model is asked for the load its frame collapses at under a load on its pan (named
// parameters in: pan.load_angle, pan.push_displacement, formulation; named response out:
// pan_collapse_load), and the sled model is run twice, with a rigid seat (seat_pan.stroke_load = 0)
// and with the pan stroking at the frames' collapse load (seat_pan.stroke_load, stroke_limit):
// how much a yielding seat lowers the lumbar load, and the seat's permanent set.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/chart_series.hpp"
#include "core/criteria.hpp"
#include "core/units.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/kinds/limit_checks.hpp"
#include "studies/runner/kinds/model_study.hpp"
#include "studies/runner/kinds/us_units.hpp"
#include "studies/runner/results/summary.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies {
namespace {

using core::Dimension;
using namespace us_units;

Schema seat_sled_schema() {
    Schema s;
    s.string("sled.study", "a sled study of one run (relative to this file): the occupant, pulse, restraint and cushion").make_required();
    s.string("seat.study", "a seat_structure study (relative to this file): the seat frame's geometry, tube and material").make_required();
    s.string("seat.formulation", "the frame model asked: plastic_hinge, rigid_flexible or beam_fe")
        .default_text("plastic_hinge").one_of({"plastic_hinge", "rigid_flexible", "beam_fe"});
    s.quantity("seat.load_angle", Dimension::Angle,
               "direction of the occupant's load on the pan middle, from straight down in seat axes toward forward (the occupant "
               "model's pan strokes straight down)")
        .default_text("0 deg").at_least(-0.5 * core::pi).at_most(0.5 * core::pi);
    s.integer("seat.frames", "side frames sharing the occupant's load [EST: one each side of the pan; the seed's model is one planar frame]")
        .default_value(2).at_least(1).at_most(8);
    s.quantity("seat.stroke_limit", Dimension::Length,
               "how far the pan may stroke; the frame is pushed this far to find its collapse load [EST]")
        .default_text("4 in").above(0.0).at_most(0.3);
    s.numbers("seat.wall_factors", "the seat study's tube wall times each factor: one yielding seat each (1: the seat as given); the study's verdict is the first one's")
        .default_toml("[1.0]").above(0.0).at_most(1.0).items(1, 8);
    s.quantity("limits.permanent_set", Dimension::Length, "largest allowed permanent set of the seat pan (absent: not checked)")
        .make_optional().above(0.0);
    return s;
}

struct Run {
    std::string name;
    core::ModelOutput out;
    std::vector<core::CriterionCheck> checks;
    core::Verdict verdict = core::Verdict::Pass;
};

double scalar(const core::ModelOutput& o, const char* key) {
    const auto it = o.scalars.find(key);
    return it == o.scalars.end() ? 0.0 : it->second;
}

Run judge(std::string name, core::ModelOutput out, const std::optional<double>& set_limit, double stroke_limit, bool yielding) {
    Run r{std::move(name), std::move(out), {}, core::Verdict::Pass};
    core::InjuryMeasures m;
    m.hic = scalar(r.out, "hic");
    m.lumbar_n = scalar(r.out, "lumbar_lb") * lbf;
    r.checks = core::check_injury(m, core::injury_limits(core::Occupant::Adult50th));
    if (yielding) {
        if (set_limit) r.checks.push_back(limit_check("seat permanent set", scalar(r.out, "seat_pan_stroke_in"), *set_limit / in, "in"));
        if (scalar(r.out, "seat_pan_bottomed") > 0.5)
            r.out.quality.invalidate("the seat pan used its whole stroke (" + fmt("%.3g", stroke_limit / in) +
                                     " in, seat.stroke_limit): past it the frame's answer is not modelled");
    }
    r.verdict = core::verdict(r.checks, r.out.quality);
    return r;
}

// Loads one of the two model studies; an error in it is located at the key that names it.
ModelStudy load_model(const Values& v, const char* key, const std::string& kind) {
    const std::filesystem::path file = std::filesystem::path(v.file()).parent_path() / v.string(key);
    if (!std::filesystem::exists(file)) throw v.error(key, "no file " + file.string() + " (paths are relative to this study)");
    ModelStudy m = [&] {
        try {
            return load_model_study(file);
        } catch (const Error& e) {
            throw v.error(key, "its study does not load as a model: " + std::string(e.what()));
        }
    }();
    if (m.model->kind() != kind)
        throw v.error(key, "must name a " + kind + " study" + (kind == "sled" ? " of one run" : "") + " (it is a " + m.model->kind() + " study)");
    return m;
}

// One seat: the frame's answer (through the seat model) and the sled run on it (through the sled model).
struct SeatCase {
    double wall_factor = 1.0;
    double wall = 0.0;              ///< m
    core::ModelOutput seat;         ///< pan_collapse_load, pan_mean_load, ...
    double stroke_load = 0.0;       ///< N, all frames
    Run run;
};

std::string pct(double a, double b) { return b > 0 ? fmt("%+.1f", 100.0 * (a - b) / b) + "%" : std::string("-"); }

StudyOutcome run_seat_sled(const StudyFile& study, ResultDir& results, const Progress& progress) {
    const Values& v = study.values;
    const auto t0 = std::chrono::steady_clock::now();
    const ModelStudy seat = load_model(v, "seat.study", "seat_structure");
    const ModelStudy sled = load_model(v, "sled.study", "sled");
    const double stroke_limit = v.number("seat.stroke_limit");
    const int frames = static_cast<int>(v.integer("seat.frames"));
    std::optional<double> set_limit;
    if (v.has("limits.permanent_set")) set_limit = v.number("limits.permanent_set");
    const double base_wall = seat.model->base_value("tube.wall");

    progress(0.0, "the sled run on a rigid seat");
    core::ParameterPoint rigid_point;
    rigid_point.numbers = {{"seat_pan.stroke_load", 0.0}};
    const Run rigid = judge("rigid seat", sled.model->evaluate(rigid_point), set_limit, stroke_limit, false);
    std::vector<SeatCase> cases;
    const std::vector<double>& factors = v.numbers("seat.wall_factors");
    for (std::size_t i = 0; i < factors.size(); ++i) {
        progress(0.1 + 0.8 * static_cast<double>(i) / static_cast<double>(factors.size()), "seat case " + std::to_string(i + 1));
        SeatCase c;
        c.wall_factor = factors[i];
        c.wall = base_wall * factors[i];
        core::ParameterPoint pan;
        pan.numbers = {{"pan.load_angle", v.number("seat.load_angle")}, {"pan.push_displacement", stroke_limit}, {"tube.wall", c.wall}};
        pan.choices = {{"formulation", v.string("seat.formulation")}};
        try {
            c.seat = seat.model->evaluate(pan);
        } catch (const core::ParameterError& e) {
            throw v.error("seat.wall_factors", "factor " + fmt("%g", factors[i]) + " makes a seat the seat model refuses: " + e.what());
        } catch (const Error& e) {
            // A push the frame model cannot follow: with rigid links (plastic_hinge) a load along the
            // legs is carried axially and the mechanism locks.
            throw v.error("seat.formulation", "the " + v.string("seat.formulation") + " frame could not be pushed at its pan " +
                                                  fmt("%.0f", v.number("seat.load_angle") * 180.0 / core::pi) + " deg from straight down (" +
                                                  e.what() + "); rigid links carry a load along the legs axially, so use beam_fe or "
                                                  "rigid_flexible, or another seat.load_angle");
        }
        c.stroke_load = frames * c.seat.scalars.at("pan_mean_load");
        core::ParameterPoint yield_point;
        yield_point.numbers = {{"seat_pan.stroke_load", c.stroke_load}, {"seat_pan.stroke_limit", stroke_limit}};
        c.run = judge("wall x " + fmt("%g", factors[i]), sled.model->evaluate(yield_point), set_limit, stroke_limit, true);
        cases.push_back(std::move(c));
    }
    const double wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    progress(0.9, "writing charts, report.md and summary.json");
    core::LineChart lumbar = core::line_chart("Lumbar compression on a rigid and on yielding seats (CFC 600)", "time (ms)", "compression (lbf)");
    core::LineChart stroke = core::line_chart("Seat pan stroke (the seat's set)", "time (ms)", "stroke (in)");
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const int colour = static_cast<int>(i % 7);
        lumbar.series.push_back(core::series_of(cases[i].run.name, cases[i].run.out.history("lumbar_compression_lbf"), 1e3, 1.0, core::LineStyle::Solid, colour));
        stroke.series.push_back(core::series_of(cases[i].run.name, cases[i].run.out.history("seat_pan_stroke_in"), 1e3, 1.0, core::LineStyle::Solid, colour));
    }
    // The rigid seat last, dashed, so that it shows over the seats that do not yield.
    lumbar.series.push_back(core::series_of("rigid seat", rigid.out.history("lumbar_compression_lbf"), 1e3, 1.0, core::LineStyle::Dashed, 7));
    const double t_end = stroke.series.front().x.back();
    stroke.series.push_back(core::level_line("seat.stroke_limit", 0.0, t_end, stroke_limit / in));
    if (set_limit) stroke.series.push_back(core::level_line("limits.permanent_set", 0.0, t_end, *set_limit / in));
    for (core::LineChart* c : {&lumbar, &stroke}) {
        double hi = 0.0;
        for (const core::Series& s : c->series)
            for (double y : s.y) hi = std::max(hi, y);
        c->y_range = std::make_pair(0.0, hi * (1.2 + 0.08 * static_cast<double>(c->series.size())));
    }
    results.write_chart("seat_sled_lumbar", lumbar);
    results.write_chart("seat_sled_stroke", stroke);

    const double lr = scalar(rigid.out, "lumbar_lb");
    // How hard the occupant presses the pan on the rigid seat (its pan contacts, summed in time).
    double pan_force = 0.0;
    {
        const core::TimeSeries& pelvis = rigid.out.history("contact_seat_pan_pelvis_lbf");
        const core::TimeSeries& legs = rigid.out.history("contact_seat_pan_upper_leg_lbf");
        for (std::size_t k = 0; k < pelvis.size() && k < legs.size(); ++k) pan_force = std::max(pan_force, pelvis.y[k] + legs.y[k]);
    }
    std::string md = "# " + study.name + ": the seat frame under the occupant\n\n";
    if (!study.description.empty()) md += study.description + "\n\n";
    md += "Study kind `seat_sled`, from `" + study.file + "`, " + fmt("%.2f", wall_time) + " s. The two models are coupled through the "
          "model interface only: the seat model (`" + seat.study.file + "`, " + v.string("seat.formulation") + ") is pushed at its pan "
          "middle, " + fmt("%.0f", v.number("seat.load_angle") * 180.0 / core::pi) + " deg from straight down, to " +
          fmt("%.2f", stroke_limit / in) + " in (parameters pan.load_angle, pan.push_displacement, tube.wall, formulation; responses "
          "pan_collapse_load, pan_mean_load); the sled model (`" + sled.study.file + "`) runs on a rigid seat and on a seat pan that "
          "strokes at " + std::to_string(frames) + " frames' mean push load (parameters seat_pan.stroke_load, seat_pan.stroke_limit; "
          "responses lumbar_lb, hic, seat_pan_stroke_in).\n\n";
    md += "Assumptions [EST]: " + std::to_string(frames) + " side frames share the occupant's load (the seed's model is one planar "
          "frame); the seat is rigid-plastic: the occupant model's pan strokes straight down at a constant load (the push's work over "
          "its displacement, so it absorbs what the frame would) once its contacts press harder than that, and never returns, so the "
          "stroke at the end is the seat's permanent set; the frame's elastic deflection and hardening are left out; the wall "
          "factors thin the tube (" + fmt("%.3f", base_wall / in) + " in) to show what a weaker frame does.\n\n";
    md += "On the rigid seat the occupant presses the pan with up to " + fmt("%.0f", pan_force) + " lbf (pelvis and thighs, "
          "contact_seat_pan_*): a seat whose stroke load is above that does not yield, and its lumbar load is the rigid seat's.\n\n";
    md += "| seat | tube wall | frame: largest / mean push load (lbf) | stroke load, all frames (lbf) | lumbar (lbf) | vs rigid | HIC | "
          "permanent set (in) | verdict |\n|---|---|---|---|---|---|---|---|---|\n";
    md += "| rigid seat | - | - | - | " + fmt("%.0f", lr) + " | - | " + fmt("%.0f", scalar(rigid.out, "hic")) + " | 0 | " +
          limits_verdict_line(rigid.checks, rigid.out.quality) + " |\n";
    for (const SeatCase& c : cases) {
        const double ly = scalar(c.run.out, "lumbar_lb");
        md += "| " + c.run.name + " | " + fmt("%.3f", c.wall / in) + " in | " + fmt("%.0f", c.seat.scalars.at("pan_collapse_load") / lbf) + " / " +
              fmt("%.0f", c.seat.scalars.at("pan_mean_load") / lbf) + " | " + fmt("%.0f", c.stroke_load / lbf) + " | " + fmt("%.0f", ly) +
              " | " + pct(ly, lr) + " | " + fmt("%.0f", scalar(c.run.out, "hic")) + " | " + fmt("%.2f", scalar(c.run.out, "seat_pan_stroke_in")) +
              (scalar(c.run.out, "seat_pan_bottomed") > 0.5 ? " (bottomed)" : "") + " | " +
              limits_verdict_line(c.run.checks, c.run.out.quality) + " |\n";
    }
    md += "\nA verdict is PASS only for a valid run whose checks all pass (lumbar " +
          fmt("%.0f", core::injury_limits(core::Occupant::Adult50th).lumbar_n / lbf) + " lbf and HIC " +
          fmt("%.0f", core::injury_limits(core::Occupant::Adult50th).hic) + ", adult" +
          (set_limit ? ", permanent set " + fmt("%.3g", *set_limit / in) + " in [EST]" : std::string()) +
          "); a pan that uses its whole stroke is INVALID (past it the frame is not modelled).\n\n";
    for (const SeatCase& c : cases)
        for (const std::string& w : c.seat.warnings) md += "- " + c.run.name + ", seat model: " + w + ".\n";
    md += "\n![Lumbar compression](seat_sled_lumbar.png)\n\n![Seat pan stroke](seat_sled_stroke.png)\n\n"
          "Vector versions: the same names with .svg; inputs and numbers: [summary.json](summary.json).\n";
    results.write_text("report.md", md);
    auto run_json = [](const Run& r) {
        return nlohmann::json{{"name", r.name}, {"outputs", r.out.scalars}, {"checks", limit_checks_json(r.checks)},
                              {"quality", quality_json(r.out.quality)}, {"verdict", core::to_string(r.verdict)},
                              {"pass", r.verdict == core::Verdict::Pass}};
    };
    nlohmann::json seats = nlohmann::json::array();
    for (const SeatCase& c : cases)
        seats.push_back({{"wall_factor", c.wall_factor}, {"tube_wall_m", c.wall}, {"seat_outputs", c.seat.scalars},
                         {"seat_warnings", c.seat.warnings}, {"stroke_load_n", c.stroke_load}, {"run", run_json(c.run)},
                         {"lumbar_change", lr > 0 ? nlohmann::json((scalar(c.run.out, "lumbar_lb") - lr) / lr) : nlohmann::json(nullptr)}});
    const core::Verdict overall = cases.front().run.verdict;
    nlohmann::json checks = limit_checks_json(rigid.checks, rigid.name);
    for (const SeatCase& c : cases)
        for (const auto& k : limit_checks_json(c.run.checks, c.run.name)) checks.push_back(k);
    write_summary(study, results, {
        {"inputs", v.to_json()},
        {"frames", frames},
        {"rigid_pan_force_lbf", pan_force},
        {"rigid", run_json(rigid)},
        {"seats", seats},
        {"checks", checks},
        {"wall_time_s", wall_time},
        {"verdict", core::to_string(overall)},
        {"pass", overall == core::Verdict::Pass},
    });
    progress(1.0, "done");
    StudyOutcome o;
    o.verdict = overall;
    o.verdict_text = cases.front().run.name + " " + limits_verdict_line(cases.front().run.checks, cases.front().run.out.quality);
    o.lines.push_back("rigid seat: lumbar " + fmt("%.0f", lr) + " lbf (" + limits_verdict_line(rigid.checks, rigid.out.quality) + ")");
    for (const SeatCase& c : cases)
        o.lines.push_back(c.run.name + " (" + fmt("%.3f", c.wall / in) + " in wall): frame mean push load " +
                          fmt("%.0f", c.seat.scalars.at("pan_mean_load") / lbf) + " lbf, stroke load " + fmt("%.0f", c.stroke_load / lbf) +
                          " lbf; lumbar " + fmt("%.0f", scalar(c.run.out, "lumbar_lb")) + " lbf (" + pct(scalar(c.run.out, "lumbar_lb"), lr) +
                          "), permanent set " + fmt("%.2f", scalar(c.run.out, "seat_pan_stroke_in")) + " in (" + core::to_string(c.run.verdict) + ")");
    o.lines.push_back("run time " + fmt("%.2f", wall_time) + " s");
    return o;
}

}  // namespace

StudyKind seat_sled_kind() {
    StudyKind k;
    k.name = "seat_sled";
    k.summary =
        "The seat frame under the occupant, coupled through the model interface: a seat_structure study's frame (structures) "
        "gives its collapse load under the pan, and a sled study of one run (occupant) is run on a rigid seat and on the pan "
        "stroking at that load: the lumbar load each way and the seat's permanent set. Writes seat_sled_lumbar/seat_sled_stroke "
        ".svg/.png, summary.json and report.md.";
    k.schema = seat_sled_schema();
    k.check = [](const StudyFile& study) {
        load_model(study.values, "seat.study", "seat_structure");
        load_model(study.values, "sled.study", "sled");
    };
    k.run = run_seat_sled;
    k.model = nullptr;
    return k;
}

}  // namespace crushpad::studies
