// Study kind `sled`: running the variants, their charts, animations, report.md and summary.json.
// The schema and the inputs are in kind_sled_inputs.cpp.
#include "studies/runner/kinds/kind_sled.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/criteria.hpp"
#include "core/csv.hpp"
#include "core/quality.hpp"
#include "fe_head/head_impact_model.hpp"
#include "occupant/animation.hpp"
#include "occupant/charts.hpp"
#include "occupant/definition.hpp"
#include "occupant/sled.hpp"
#include "occupant/sled_model.hpp"
#include "studies/runner/kinds/head_impact_report.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/kinds/model_study.hpp"
#include "studies/runner/kinds/sled_run.hpp"
#include "studies/runner/kinds/sled_tests_report.hpp"
#include "studies/runner/kinds/us_units.hpp"
#include "studies/runner/schema/study_file.hpp"
#include "studies/runner/results/summary.hpp"

namespace crushpad::studies {
namespace {

using namespace us_units;




// "bulkhead/head at 92-101 ms, 1234 lbf, HIC 456 (95.1-99.8 ms)", or "none".
std::string strike_text(const occupant::HeadStrike& s) {
    if (!s.struck) return "none";
    return s.what + " at " + fmt("%.1f", s.t_start * 1e3) + "-" + fmt("%.1f", s.t_end * 1e3) + " ms, peak " +
           fmt("%.0f", s.peak_force / lbf) + " lbf, HIC " + fmt("%.0f", s.hic) + " (" + fmt("%.1f", s.hic_t1 * 1e3) +
           "-" + fmt("%.1f", s.hic_t2 * 1e3) + " ms)";
}

// The restraint load compared with reference.belt_load: the shoulder straps when there are any
// (the seed's "shoulder harness load"), else the lap belt.
double restraint_load(const std::map<std::string, double>& responses) {
    for (const char* k : {"shoulder_belt_lb", "lap_belt_lb"})
        if (const auto it = responses.find(k); it != responses.end()) return it->second;
    return 0.0;
}

struct Compared {
    std::string quantity, unit, format, key;
    double model = 0.0;
    std::optional<double> reference;
};

std::vector<Compared> comparisons(const VariantRun& run) {
    const auto& r = run.responses;
    const SledReference& ref = run.variant->reference;
    auto get = [&](const char* k) { return r.count(k) ? r.at(k) : 0.0; };
    return {
        {"HIC", "", "%.4g", "hic", get("hic"), ref.hic},
        {"HIC36", "", "%.4g", "hic36", get("hic36"), ref.hic36},
        {"head peak", "g", "%.1f", "head_g", get("head_g"), ref.head_g},
        {"chest peak", "g", "%.1f", "chest_g", get("chest_g"), ref.chest_g},
        {"pelvis peak", "g", "%.1f", "pelvis_g", get("pelvis_g"), ref.pelvis_g},
        {"lumbar compression", "lbf", "%.0f", "lumbar_lb", get("lumbar_lb"), ref.lumbar_lb},
        {"head excursion", "in", "%.2f", "head_excursion_in", get("head_excursion_in"), ref.head_excursion_in},
        {"head-neck angle", "deg", "%.1f", "head_neck_angle_deg", get("head_neck_angle_deg"), ref.head_neck_angle_deg},
        {"restraint load", "lbf", "%.0f", "restraint_lb", restraint_load(r), ref.belt_lb},
    };
}

bool within(double model, double reference, double factor) {
    if (reference <= 0.0) return model <= 0.0;
    const double ratio = model / reference;
    return ratio >= 1.0 / factor && ratio <= factor;
}

struct OrderingResult {
    const SledOrdering* ordering = nullptr;
    std::vector<double> values;
    bool reproduced = false;
};

OrderingResult evaluate(const SledOrdering& o, const std::vector<VariantRun>& runs) {
    OrderingResult out{&o, {}, true};
    for (const std::string& name : o.variants)
        for (const VariantRun& run : runs)
            if (run.variant->name == name)
                out.values.push_back(run.responses.count(o.response) ? run.responses.at(o.response) : 0.0);
    for (std::size_t i = 1; i < out.values.size(); ++i) out.reproduced = out.reproduced && out.values[i - 1] > out.values[i];
    if (o.separator && !out.values.empty()) {
        out.reproduced = out.reproduced && out.values.front() > *o.separator;
        for (std::size_t i = 1; i < out.values.size(); ++i) out.reproduced = out.reproduced && out.values[i] < *o.separator;
    }
    return out;
}

std::string ordering_text(const OrderingResult& r) {
    const SledOrdering& o = *r.ordering;
    std::string text = o.response + ": ";
    for (std::size_t i = 0; i < o.variants.size(); ++i) {
        if (i > 0) text += " > ";
        text += o.variants[i] + " (" + fmt("%.4g", r.values[i]) + ")";
        if (i == 0 && o.separator) text += " > " + fmt("%g", *o.separator);
    }
    return text;
}

bool has_channel(const occupant::SledResult& r, const std::string& name) {
    return std::any_of(r.channels.begin(), r.channels.end(), [&](const core::TimeSeries& c) { return c.name == name; });
}

void write_charts(const std::vector<VariantRun>& runs, const core::InjuryLimits& limits, ResultDir& results) {
    const bool many = runs.size() > 1;
    auto chart = [](const std::string& title, const std::string& y_label) {
        core::LineChart c;
        c.title = title;
        c.x_label = "time after pulse onset (ms)";
        c.y_label = y_label;
        return c;
    };
    core::LineChart head = chart("Head resultant acceleration (CFC 1000)", "acceleration (g)");
    core::LineChart lumbar = chart("Lumbar compression (CFC 600)", "compression (lbf)");
    core::LineChart excursion = chart("Forward head excursion relative to the seat", "excursion (in)");
    core::LineChart belts = chart("Restraint loads (CFC 60)", "load (lbf)");
    core::LineChart pulse = chart("Sled deceleration", "deceleration (g)");
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const occupant::SledResult& r = runs[i].result;
        const std::string& name = runs[i].variant->name;
        const int color = static_cast<int>(i % 10);
        head.series.push_back(occupant::time_series(r.channel("head_ar_g"), many ? name : "resultant", core::LineStyle::Solid, color));
        if (!many) head.bands.push_back({r.peaks.hic_t1 * 1e3, r.peaks.hic_t2 * 1e3, "HIC " + fmt("%.0f", r.peaks.hic)});
        lumbar.series.push_back(occupant::time_series(r.channel("lumbar_compression_lbf"), name, core::LineStyle::Solid, color));
        excursion.series.push_back(occupant::time_series(r.channel("head_x_in"), name, core::LineStyle::Solid, color));
        pulse.series.push_back(occupant::time_series(r.channel("sled_g"), name, core::LineStyle::Solid, color));
        const std::vector<std::pair<std::string, core::LineStyle>> belt_styles = {
            {"lap_belt", core::LineStyle::Solid}, {"shoulder_belt", core::LineStyle::Dashed}, {"crotch_strap", core::LineStyle::Dotted}};
        for (const auto& [belt, style] : belt_styles)
            if (has_channel(r, belt + "_lbf"))
                belts.series.push_back(occupant::time_series(r.channel(belt + "_lbf"), many ? name + " " + belt : belt, style, color));
    }
    // The limit as a grey dashed line over the run.
    core::Series limit;
    limit.label = "limit " + fmt("%.0f", limits.lumbar_n / lbf) + " lbf";
    limit.x = {0.0, runs.front().result.channel("lumbar_compression_lbf").t.back() * 1e3};
    limit.y = {limits.lumbar_n / lbf, limits.lumbar_n / lbf};
    limit.style = core::LineStyle::Dashed;
    limit.color = 7;
    lumbar.series.push_back(limit);
    results.write_chart("head_acceleration", head);
    results.write_chart("lumbar_load", lumbar);
    results.write_chart("head_excursion", excursion);
    if (!belts.series.empty()) results.write_chart("belt_loads", belts);
    results.write_chart("sled_pulse", pulse);
}

core::CsvTable histories_table(const occupant::SledResult& r) {
    core::CsvTable t;
    t.names.push_back("time");
    t.units.push_back("s");
    t.columns.push_back(r.channels.front().t);
    for (const core::TimeSeries& c : r.channels) {
        t.names.push_back(c.name);
        t.units.push_back(c.unit);
        t.columns.push_back(c.y);
    }
    return t;
}

std::string restraint_text(const occupant::SledSpec& s) {
    return occupant::restraint_name(s.seat.restraint.kind) + " (" + s.seat.restraint.webbing + ")";
}

std::string cushion_text(const occupant::SledSpec& s) {
    for (const occupant::Surface& surface : s.seat.surfaces)
        if (surface.name == "seat_pan") return surface.cushion.name;
    return "none";
}

std::string file_for(const std::string& stem, const std::string& ext, const std::string& variant, bool many) {
    return many ? stem + "_" + variant + "." + ext : stem + "." + ext;
}

// A head_impact study run to give a bulkhead its head padding: its result and the force-crush
// file the sled reads.
struct PaddingRun {
    std::string file;  ///< the study file's name
    std::string csv;   ///< the force-crush file written to the results
    fe::HeadImpactResult result;
};

// Runs each bulkhead.padding_study once (variants may share one), writes its force-crush curve
// and lays out again the specs of the variants that use it with that curve as their padding.
std::map<std::filesystem::path, PaddingRun> run_padding_studies(SledInputs& inputs, ResultDir& results,
                                                               const Progress& progress) {
    std::map<std::filesystem::path, PaddingRun> runs;
    for (SledVariant& v : inputs.variants) {
        if (!v.padding_study) continue;
        auto it = runs.find(*v.padding_study);
        if (it == runs.end()) {
            progress(0.0, "running the padding study " + v.padding_study->filename().string());
            const ModelStudy model = load_model_study(*v.padding_study);
            const auto* impact = dynamic_cast<const fe::HeadImpactModel*>(model.model.get());
            if (!impact)
                throw Error(v.padding_study->string() + ": bulkhead.padding_study must name a head_impact study (it is a " +
                            model.study.kind->name + " study)");
            PaddingRun pad;
            pad.file = v.padding_study->filename().string();
            pad.csv = "padding_" + v.padding_study->stem().string() + "_force_crush.csv";
            pad.result = impact->run({});
            results.write_csv(pad.csv, force_crush_table(pad.result));
            it = runs.emplace(*v.padding_study, std::move(pad)).first;
        }
        // Absolute: a relative bulkhead.padding is read from the study's folder, and the results
        // directory is relative to where crushpad runs (results/<study> by default).
        v.setup.bulkhead_padding = std::filesystem::absolute(results.directory() / it->second.csv).string();
        try {
            v.spec = occupant::sled_spec(v.setup);
        } catch (const core::ParameterError& e) {
            throw Error(v.name + ": the padding of " + it->second.file + ": " + e.what());
        }
    }
    return runs;
}

std::string report_markdown(const StudyFile& study, const SledInputs& inputs, const std::vector<VariantRun>& runs,
                            const std::vector<OrderingResult>& orderings, const core::InjuryLimits& limits,
                            const std::map<std::filesystem::path, PaddingRun>& paddings) {
    const bool many = runs.size() > 1;
    std::string md = "# " + study.name + "\n\n";
    if (!study.description.empty()) md += study.description + "\n\n";
    md += "Sled test with the planar occupant model (`occupant`), " + runs.front().variant->spec.dummy.name +
          "; limits checked: " + inputs.occupant + " (HIC " + fmt("%.0f", limits.hic) + ", lumbar " +
          fmt("%.0f", limits.lumbar_n / lbf) + " lbf, femur " + fmt("%.0f", limits.femur_n / lbf) + " lbf).\n\n";
    if (study.values.has("model.parameter_file")) {
        const auto& params = runs.front().variant->setup.parameters;
        md += "Model parameters from `" + study.values.string("model.parameter_file") + "` (with this study's own " +
              "[[parameters]] on top):";
        for (const auto& [name, value] : params) md += " " + name + " = " + fmt("%.6g", value) + ";";
        md += "\n\n";
    }
    md += "| variant | restraint | cushion | pulse | HIC | head g | chest g | pelvis g | lumbar lbf | excursion in | "
          "head-neck deg | restraint lbf | verdict |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const VariantRun& run : runs) {
        const auto& r = run.responses;
        auto g = [&](const char* k) { return r.count(k) ? r.at(k) : 0.0; };
        // An invalid run's HIC and lumbar load are the estimate's, not the design's.
        const std::string unproven = run.result.quality.valid ? "" : " (not a result)";
        md += "| " + run.variant->name + " | " + restraint_text(run.variant->spec) + " | " + cushion_text(run.variant->spec) +
              " | " + run.variant->pulse_text + " | " + fmt("%.0f", g("hic")) + unproven + " | " + fmt("%.1f", g("head_g")) + " | " +
              fmt("%.1f", g("chest_g")) + " | " + fmt("%.1f", g("pelvis_g")) + " | " + fmt("%.0f", g("lumbar_lb")) + unproven + " | " +
              fmt("%.2f", g("head_excursion_in")) + " | " + fmt("%.1f", g("head_neck_angle_deg")) + " | " +
              fmt("%.0f", restraint_load(r)) + " | " +
              (run.verdict == core::Verdict::Pass ? "PASS" : "**" + core::to_string(run.verdict) + "**") + " |\n";
    }
    md += "\nA verdict is PASS only for a valid run whose every check passes; an INVALID run's numbers are set by an "
          "estimate (a law's linear extension past its data, a joint's stop), not by the design.\n";
    md += "\n## Run quality and head strike\n\n| variant | quality | head strike (FAR 25.562(c)(5): HIC over the contact) |\n"
          "|---|---|---|\n";
    for (const VariantRun& run : runs)
        md += "| " + run.variant->name + " | " + run.result.quality.text() + " | " + strike_text(run.result.head_strike) +
              " |\n";
    md += "\nThe HIC column above is the whole-trace HIC (unlimited window, " + std::string("the seed's and the FAR check's") +
          "); the head-strike HIC is taken over the head's contact alone (head contact force above " +
          fmt("%.0f", runs.front().variant->spec.quality.head_strike_force / lbf) + " lbf, report.head_strike_force).\n";
    md += "\n## Model against the reference\n\n";
    bool any = false;
    std::string table = "| variant | quantity | model | reference | model / reference | within a factor of " +
                        fmt("%g", inputs.agreement_factor) + " | source |\n|---|---|---|---|---|---|---|\n";
    for (const VariantRun& run : runs)
        for (const Compared& c : comparisons(run)) {
            if (!c.reference) continue;
            any = true;
            const std::string unit = c.unit.empty() ? "" : " " + c.unit;
            table += "| " + run.variant->name + " | " + c.quantity + " | " + fmt(c.format.c_str(), c.model) + unit + " | " +
                     fmt(c.format.c_str(), *c.reference) + unit + " | " +
                     (*c.reference > 0 ? fmt("%.2f", c.model / *c.reference) : std::string("-")) + " | " +
                     (within(c.model, *c.reference, inputs.agreement_factor) ? "yes" : "**no**") + " | " +
                     run.variant->reference.source + " |\n";
        }
    md += any ? table : "No reference values given.\n";
    md += tests_markdown(inputs, runs);
    if (!orderings.empty()) {
        md += "\n## Orderings\n\n";
        for (const OrderingResult& o : orderings)
            md += "- expected " + ordering_text(o) + ": **" + (o.reproduced ? "reproduced" : "NOT reproduced") + "**" +
                  (o.ordering->source.empty() ? "" : " (" + o.ordering->source + ")") + "\n";
    }
    if (!paddings.empty()) {
        md += "\n## Bulkhead padding\n\nThe bulkhead's head padding comes from a head_impact run of the padding "
              "(bulkhead.padding_study): its force-crush curve, loading branch, in series with the head's flesh.\n\n"
              "| padding study | verdict of its run | its HIC | its max crush | force-crush file | variants |\n"
              "|---|---|---|---|---|---|\n";
        for (const auto& [path, pad] : paddings) {
            std::string users;
            for (const VariantRun& run : runs)
                if (run.variant->padding_study && *run.variant->padding_study == path)
                    users += (users.empty() ? "" : ", ") + run.variant->name;
            md += "| " + pad.file + " | " + pad.result.quality.text() + " | " +
                  (pad.result.quality.valid ? fmt("%.0f", pad.result.hic.hic) : std::string("not a result")) + " | " +
                  fmt("%.1f", pad.result.max_crush * 1e3) + " mm | [" + pad.csv + "](" + pad.csv + ") | " + users + " |\n";
        }
        md += "\nHead strike with and without the padding:\n\n| variant | padding | head strike |\n|---|---|---|\n";
        for (const VariantRun& run : runs)
            md += "| " + run.variant->name + " | " +
                  (run.variant->padding_study ? run.variant->padding_study->filename().string() : std::string("none")) +
                  " | " + strike_text(run.result.head_strike) + " |\n";
    }
    md += "\n## Checks\n\n| variant | criterion | value | limit | verdict |\n|---|---|---|---|---|\n";
    for (const VariantRun& run : runs)
        for (const core::CriterionCheck& c : run.checks) {
            const std::string unit = c.unit.empty() ? "" : " " + c.unit;
            md += "| " + run.variant->name + " | " + c.criterion + " | " + fmt("%.0f", c.value) + unit + " | " +
                  fmt("%.0f", c.limit) + unit + " | " + (c.pass ? "pass" : "**FAIL**") + " |\n";
        }
    md += "\n## Charts\n\n";
    for (const char* c : {"head_acceleration", "lumbar_load", "head_excursion", "belt_loads", "sled_pulse"})
        md += std::string("![") + c + "](" + c + ".png)\n\n";
    for (const SledTest& test : inputs.tests)
        for (const char* c : {"lumbar_axial_", "lumbar_shear_", "accelerations_"})
            md += std::string("![") + c + test.name + "](" + c + test.name + ".png)\n\n";
    md += "Vector versions: the same names with .svg. Animations (open in a browser):";
    for (const VariantRun& run : runs) {
        const std::string f = file_for("animation", "html", run.variant->name, many);
        md += " [" + f + "](" + f + ")";
    }
    md += ". Histories (every channel, filtered as SAE J211 asks):";
    for (const VariantRun& run : runs) {
        const std::string f = file_for("histories", "csv", run.variant->name, many);
        md += " [" + f + "](" + f + ")";
    }
    md += "; inputs and numbers: [summary.json](summary.json).\n";
    return md;
}


nlohmann::json padding_json(const std::map<std::filesystem::path, PaddingRun>& paddings) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& [path, pad] : paddings)
        out.push_back({{"study", pad.file}, {"force_crush", pad.csv}, {"quality", quality_json(pad.result.quality)},
                       {"hic", pad.result.hic.hic}, {"max_crush_m", pad.result.max_crush}, {"peak_g", pad.result.peak_g}});
    return out;
}

StudyOutcome run_sled(const StudyFile& study, ResultDir& results, const Progress& progress) {
    SledInputs inputs = sled_inputs(study.values);
    const std::map<std::filesystem::path, PaddingRun> paddings = run_padding_studies(inputs, results, progress);
    const core::InjuryLimits limits =
        core::injury_limits(inputs.occupant == "child" ? core::Occupant::Child3yo : core::Occupant::Adult50th);
    const bool many = inputs.variants.size() > 1;
    std::vector<VariantRun> runs;
    for (std::size_t i = 0; i < inputs.variants.size(); ++i) {
        const SledVariant& v = inputs.variants[i];
        progress(0.8 * static_cast<double>(i) / static_cast<double>(inputs.variants.size()), "running " + v.name);
        VariantRun run;
        run.variant = &v;
        run.result = occupant::run_sled_test(v.spec);
        run.responses = run.result.responses();
        run.checks = run.result.checks;
        run.pass = run.result.pass;
        if (v.padding_study) {
            const PaddingRun& pad = paddings.at(*v.padding_study);
            if (!pad.result.quality.valid)
                run.result.quality.invalidate("bulkhead padding: its head_impact run (" + pad.file + ") is " +
                                              pad.result.quality.text() + ": its force-crush curve is not the padding's");
        }
        run.verdict = core::verdict(run.checks, run.result.quality);
        runs.push_back(std::move(run));
    }
    progress(0.8, "writing histories, charts and animations");
    for (const VariantRun& run : runs) {
        results.write_csv(file_for("histories", "csv", run.variant->name, many), histories_table(run.result));
        // The library writes the file itself: write it aside, then put it in atomically and
        // recorded like every other result.
        const std::string html = file_for("animation", "html", run.variant->name, many);
        const std::filesystem::path aside = results.directory() / ("." + html + ".part");
        occupant::write_animation(run.result, run.variant->spec, aside);
        std::ifstream file(aside, std::ios::binary);
        std::ostringstream text;
        text << file.rdbuf();
        file.close();
        std::filesystem::remove(aside);
        results.write_text(html, text.str());
    }
    write_charts(runs, limits, results);
    write_test_charts(inputs, runs, results);
    std::vector<OrderingResult> orderings;
    for (const SledOrdering& o : inputs.orderings) orderings.push_back(evaluate(o, runs));

    nlohmann::json variants = nlohmann::json::array();
    bool pass = true, valid = true;
    for (const VariantRun& run : runs) {
        pass = pass && run.pass;
        valid = valid && run.result.quality.valid;
        const nlohmann::json checks = checks_json(run.checks, run.variant->spec.limits ? *run.variant->spec.limits : run.variant->spec.dummy.occupant);
        nlohmann::json compared = nlohmann::json::array();
        for (const Compared& c : comparisons(run)) {
            if (!c.reference) continue;
            compared.push_back({{"quantity", c.key}, {"unit", c.unit}, {"model", c.model}, {"reference", *c.reference},
                                {"within_factor", within(c.model, *c.reference, inputs.agreement_factor)}});
        }
        const SledReference& ref = run.variant->reference;
        const occupant::SledPeaks& p = run.result.peaks;
        variants.push_back({
            {"name", run.variant->name},
            {"restraint", occupant::restraint_name(run.variant->spec.seat.restraint.kind)},
            {"webbing", run.variant->spec.seat.restraint.webbing},
            {"cushion", cushion_text(run.variant->spec)},
            {"pulse", run.variant->pulse_text},
            {"pitch_rad", run.variant->spec.pitch},
            {"parameters", run.variant->spec.parameters},
            {"outputs", run.responses},
            {"hic_window_s", {p.hic_t1, p.hic_t2}},
            {"contact_peaks_lbf", p.contact_lbf},
            {"reference",
             {{"source", ref.source}, {"hic", opt_json(ref.hic)}, {"hic36", opt_json(ref.hic36)}, {"head_g", opt_json(ref.head_g)},
              {"chest_g", opt_json(ref.chest_g)}, {"pelvis_g", opt_json(ref.pelvis_g)},
              {"lumbar_lb", opt_json(ref.lumbar_lb)}, {"head_excursion_in", opt_json(ref.head_excursion_in)},
              {"head_neck_angle_deg", opt_json(ref.head_neck_angle_deg)}, {"restraint_lb", opt_json(ref.belt_lb)}}},
            {"compared", compared},
            {"checks", checks},
            {"quality", quality_json(run.result.quality)},
            {"head_strike",
             run.result.head_strike.struck
                 ? nlohmann::json{{"struck", true}, {"what", run.result.head_strike.what},
                                  {"window_s", {run.result.head_strike.t_start, run.result.head_strike.t_end}},
                                  {"peak_force_lbf", run.result.head_strike.peak_force / lbf},
                                  {"hic", run.result.head_strike.hic},
                                  {"hic_window_s", {run.result.head_strike.hic_t1, run.result.head_strike.hic_t2}}}
                 : nlohmann::json{{"struck", false}}},
            {"verdict", core::to_string(run.verdict)},
            {"padding_study", run.variant->padding_study ? nlohmann::json(run.variant->padding_study->filename().string())
                                                          : nlohmann::json(nullptr)},
            {"pass", run.pass},
        });
    }
    nlohmann::json ordering_json = nlohmann::json::array();
    for (const OrderingResult& o : orderings)
        ordering_json.push_back({{"response", o.ordering->response}, {"expected_descending", o.ordering->variants},
                                 {"separator", opt_json(o.ordering->separator)}, {"values", o.values},
                                 {"source", o.ordering->source}, {"reproduced", o.reproduced}});

    progress(0.9, "writing report.md and summary.json");
    results.write_text("report.md", report_markdown(study, inputs, runs, orderings, limits, paddings));
    write_summary(study, results, {
        {"inputs", study.values.to_json()},
        {"occupant_limits", inputs.occupant},
        {"agreement_factor", inputs.agreement_factor},
        {"variants", variants},
        {"orderings", ordering_json},
        {"comparison", tests_json(inputs, runs)},
        {"padding_runs", padding_json(paddings)},
        {"verdict", core::to_string(!valid ? core::Verdict::Invalid : pass ? core::Verdict::Pass : core::Verdict::Fail)},
        {"pass", pass},
    });
    progress(1.0, "done");

    StudyOutcome outcome;
    outcome.verdict = !valid ? core::Verdict::Invalid : pass ? core::Verdict::Pass : core::Verdict::Fail;
    {
        std::string why;
        for (const VariantRun& run : runs) {
            if (run.verdict == core::Verdict::Pass) continue;
            const std::string line = core::verdict_line(run.checks, run.result.quality);
            why += (why.empty() ? "" : "; ") + (many ? run.variant->name + " " : "") + line;
        }
        outcome.verdict_text = why.empty() ? "PASS" : many ? core::to_string(*outcome.verdict) + " (" + why + ")" : why;
    }
    for (const VariantRun& run : runs) {
        const auto& r = run.responses;
        outcome.lines.push_back(run.variant->name + ": HIC " + fmt("%.0f", r.at("hic")) + ", lumbar " +
                                fmt("%.0f", r.at("lumbar_lb")) + " lbf, head excursion " +
                                fmt("%.1f", r.at("head_excursion_in")) + " in (" + core::to_string(run.verdict) + ")" +
                                (run.result.head_strike.struck ? "; head strike: " + strike_text(run.result.head_strike) : ""));
    }
    for (const OrderingResult& o : orderings)
        outcome.lines.push_back(std::string(o.reproduced ? "reproduced: " : "NOT reproduced: ") + ordering_text(o));
    for (std::string& line : growth_lines(inputs, runs)) outcome.lines.push_back(std::move(line));
    return outcome;
}

}  // namespace

StudyKind sled_kind() {
    StudyKind k{"sled",
            "A FAR 23.562 / 25.562 sled test with the planar occupant model (occupant): Hybrid II 50th male or a "
            "3-year-old child, a FAR, triangular or measured pulse at a pitch, seat cushion, restraint and webbing, "
            "optional bulkhead; one run or several [[variants]] side by side, with reference values and expected "
            "orderings; named [[tests]] run with each spine model beside the test and other codes' results, and the "
            "growth from one test to another. Writes histories*.csv, head_acceleration/lumbar_load/head_excursion/"
            "belt_loads/sled_pulse .svg/.png (per test: lumbar_axial_/lumbar_shear_/accelerations_<test>), "
            "animation*.html, summary.json and report.md.",
            sled_schema(), [](const StudyFile& study) { sled_inputs(study.values); }, run_sled, nullptr};
    // A sled study of one run is a model (the doe, optimize and calibrate kinds run it).
    k.model = [](const StudyFile& study) -> std::unique_ptr<core::Model> {
        const SledInputs in = sled_inputs(study.values);
        if (in.variants.size() != 1)
            throw study.values.error("variants", "a sled study used as a model must be one run; this one has " +
                                                     std::to_string(in.variants.size()) + " variants");
        return std::make_unique<occupant::SledModel>(in.variants.front().setup, study.file);
    };
    return k;
}

}  // namespace crushpad::studies
