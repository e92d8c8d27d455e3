#include "studies/runner/kinds/mesh_convergence_series.hpp"

#include <cmath>
#include <limits>

#include "studies/runner/results/summary.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool usable(const ConvergenceRun& r) { return r.ok && r.quality.valid && std::isfinite(r.values[0]); }

// The observed order, extrapolation and GCI from the three finest runs (f1 finest), when their
// sizes have one ratio (within 1%) and the change is monotone.
void richardson(ConvergenceSeries& s) {
    const std::size_t n = s.runs.size();
    if (n < 3) return;
    const ConvergenceRun &c3 = s.runs[n - 3], &c2 = s.runs[n - 2], &c1 = s.runs[n - 1];
    if (!usable(c3) || !usable(c2) || !usable(c1)) return;
    const double r21 = c2.size / c1.size, r32 = c3.size / c2.size;
    if (std::abs(r21 / r32 - 1.0) > 0.01) return;
    const double f1 = c1.values[0], f2 = c2.values[0], f3 = c3.values[0];
    const double e21 = f2 - f1, e32 = f3 - f2;
    if (!(e21 * e32 > 0.0)) return;  // oscillating, or no change: no order
    const double p = std::log(e32 / e21) / std::log(r21);
    const double denom = std::pow(r21, p) - 1.0;
    if (!(p > 0.0) || !(denom > 0.0)) return;  // diverging
    s.order = p;
    s.extrapolated = f1 + (f1 - f2) / denom;
    s.gci = 1.25 * std::abs((f1 - f2) / f1) / denom;
}

std::string judge(ConvergenceSeries& s, const ConvergenceInputs& in) {
    const std::size_t n = s.runs.size();
    const ConvergenceRun &fine = s.runs[n - 1], &next = s.runs[n - 2];
    const std::string& lead = in.responses.front();
    for (const ConvergenceRun* r : {&fine, &next}) {
        if (!r->ok) return "NOT converged: the run at " + in.value_text(r->size) + " failed (" + r->error + ")";
        if (!r->quality.valid) return "NOT converged: the run at " + in.value_text(r->size) + " is invalid (" + r->quality.text() + ")";
        if (!std::isfinite(r->values[0])) return "NOT converged: no " + lead + " at " + in.value_text(r->size);
    }
    s.change = (fine.values[0] - next.values[0]) / std::abs(next.values[0]);
    s.converged = std::abs(*s.change) <= in.tolerance;
    std::string v = std::string(s.converged ? "converged" : "NOT converged") + ": " + lead + " " + fmt("%.4g", next.values[0]) +
                    " -> " + fmt("%.4g", fine.values[0]) + " (" + fmt("%+.1f", 100.0 * *s.change) + "%" +
                    (s.converged ? " <= " : " > ") + fmt("%.0f", 100.0 * in.tolerance) + "%) on the two finest meshes";
    if (s.order)
        v += "; observed order " + fmt("%.2f", *s.order) + ", extrapolated " + fmt("%.4g", *s.extrapolated) + ", GCI " +
             fmt("%.1f", 100.0 * *s.gci) + "%";
    return v;
}

std::string cell(const ConvergenceRun& r, std::size_t k) {
    if (!r.ok || !std::isfinite(r.values[k])) return "-";
    const std::string v = fmt("%.4g", r.values[k]);
    return r.quality.valid ? v : "(" + v + ")";
}

}  // namespace

std::vector<ConvergenceSeries> analyse_series(const ConvergenceInputs& in, const std::vector<doe::CaseRecord>& cases) {
    std::vector<ConvergenceSeries> out;
    const std::size_t nl = in.sizes.size();
    for (std::size_t v = 0; v < in.variants.size(); ++v) {
        ConvergenceSeries s;
        s.name = in.variants[v].name;
        s.label = in.variants[v].label;
        s.set_text = in.variants[v].set_text;
        for (std::size_t l = 0; l < nl; ++l) {
            const doe::CaseRecord& c = cases.at(v * nl + l);
            ConvergenceRun r;
            r.size = in.sizes[l];
            r.ok = c.status == doe::CaseStatus::Ok;
            r.error = c.error;
            r.quality = c.responses.quality;
            for (const std::string& name : in.responses) {
                const auto it = c.responses.scalars.find(name);
                r.values.push_back(r.ok && it != c.responses.scalars.end() ? it->second : nan);
            }
            s.runs.push_back(std::move(r));
        }
        richardson(s);
        s.verdict = judge(s, in);
        out.push_back(std::move(s));
    }
    return out;
}

std::string mesh_convergence_report(const StudyFile& study, const ConvergenceInputs& in,
                                    const std::vector<ConvergenceSeries>& series, const std::vector<std::string>& units) {
    std::string md = "# " + study.name + ": mesh convergence of " + in.responses.front() + "\n\n";
    if (!study.description.empty()) md += study.description + "\n\n";
    md += "Model `" + in.model_file.filename().string() + "`, refined through `" + in.key.path + "` (";
    for (std::size_t l = 0; l < in.sizes.size(); ++l) md += (l ? ", " : "") + in.value_text(in.sizes[l]);
    md += ")";
    for (const ModelKey& k : in.scaled_keys) md += ", `" + k.path + "` scaled with it";
    md += ". A series is converged when its " + in.responses.front() + " changes by at most " +
          fmt("%.0f", 100.0 * in.tolerance) + "% between its two finest meshes and both runs are valid. Values in "
          "parentheses come from invalid runs: they are not results.\n\n## Verdicts\n\n";
    for (const ConvergenceSeries& s : series) md += "- **" + s.label + "**: " + s.verdict + "\n";
    for (const ConvergenceSeries& s : series) {
        md += "\n## " + s.label + "\n\n";
        if (!s.set_text.empty()) {
            md += "Sets:";
            for (const std::string& t : s.set_text) md += " `" + t + "`";
            md += "\n\n";
        }
        md += "| " + in.key.path;
        for (std::size_t k = 0; k < in.responses.size(); ++k)
            md += " | " + in.responses[k] + (units[k].empty() ? "" : " (" + units[k] + ")");
        md += " | quality |\n|---";
        for (std::size_t k = 0; k <= in.responses.size(); ++k) md += "|---";
        md += "|\n";
        for (const ConvergenceRun& r : s.runs) {
            md += "| " + in.value_text(r.size);
            for (std::size_t k = 0; k < in.responses.size(); ++k) md += " | " + cell(r, k);
            md += " | " + (r.ok ? r.quality.text() : "failed: " + r.error) + " |\n";
        }
    }
    md += "\n## Side by side on the finest mesh\n\n| variant | " + in.responses.front() + " | converged | extrapolated |\n"
          "|---|---|---|---|\n";
    for (const ConvergenceSeries& s : series)
        md += "| " + s.label + " | " + cell(s.runs.back(), 0) + " | " + (s.converged ? "yes" : "no") + " | " +
              (s.extrapolated ? fmt("%.4g", *s.extrapolated) : std::string("-")) + " |\n";
    if (!in.reference_label.empty())
        md += "| " + in.reference_label + " (reference) | " + fmt("%.4g", in.reference_value) + " | | |\n";
    md += "\nCharts: ";
    for (std::size_t k = 0; k < in.responses.size(); ++k) md += (k ? ", " : "") + std::string("convergence_") + in.responses[k] + ".png";
    md += ". Every run is a row of cases.csv (variant, level = mesh index from the coarsest), its histories in histories/.\n";
    return md;
}

}  // namespace crushpad::studies
