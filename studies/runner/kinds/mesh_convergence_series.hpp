#pragma once
// What a mesh_convergence study makes of its runs: per variant, the refinement series, whether it
// converged (the lead response's change between the two finest meshes, both runs valid, within
// the tolerance) and, with three meshes at a constant ratio and a monotone change, the observed
// order p = ln(e32 / e21) / ln r, Richardson's extrapolation f1 + (f1 - f2) / (r^p - 1) and
// Roache's fine-grid convergence index 1.25 |(f1 - f2) / f1| / (r^p - 1) (Roache 1994, J. Fluids
// Eng. 116; ASME V&V 20-2009 sec. 2.4). And the report that sets them side by side.
#include <optional>
#include <string>
#include <vector>

#include "core/quality.hpp"
#include "doe/case_table.hpp"
#include "studies/runner/kinds/mesh_convergence_inputs.hpp"

namespace crushpad::studies {

struct ConvergenceRun {
    double size = 0.0;           ///< the refined key's value (SI)
    bool ok = false;             ///< the run finished (else `error`)
    std::string error;
    core::Quality quality;
    std::vector<double> values;  ///< per followed response (NaN when missing)
};

struct ConvergenceSeries {
    std::string name, label;
    std::vector<std::string> set_text;
    std::vector<ConvergenceRun> runs;  ///< coarsest first
    std::optional<double> change;       ///< lead response, finest against the next coarser (relative)
    std::optional<double> order, extrapolated, gci;
    bool converged = false;
    std::string verdict;  ///< one line: "converged: ...", "NOT converged: ..."
};

/// The series of every variant from the sweep's cases (index = variant * levels + level).
std::vector<ConvergenceSeries> analyse_series(const ConvergenceInputs& in, const std::vector<doe::CaseRecord>& cases);

/// report.md: the description, each series' table and verdict, the variants side by side.
std::string mesh_convergence_report(const StudyFile& study, const ConvergenceInputs& in,
                                    const std::vector<ConvergenceSeries>& series, const std::vector<std::string>& units);

}  // namespace crushpad::studies
