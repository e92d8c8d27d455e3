#pragma once
// The registry of study kinds. A kind lives in its own file (kind_<name>.cpp) and provides a
// function returning its StudyKind: the schema of its keys and the function that runs it.
// Adding a kind: write kind_<name>.cpp with `StudyKind <name>_kind()`, declare it below and add
// it to the list in kinds.cpp; its keys then appear in `crushpad schema` and must be documented
// in studies/README.md (regenerate with `crushpad schema --update studies/README.md`).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/model.hpp"
#include "core/quality.hpp"
#include "studies/runner/results/results.hpp"
#include "studies/runner/schema/schema.hpp"

namespace crushpad::studies {

struct StudyFile;

/// What a run tells the CLI: an overall verdict when the kind checks limits (PASS, FAIL, or
/// INVALID when a run is not a result), in words ("FAIL: lumbar 2112 lbf > 1500 lbf"), and a few
/// lines of key numbers for the terminal (the full story is in the result directory).
struct StudyOutcome {
    std::optional<core::Verdict> verdict;
    std::string verdict_text;
    std::vector<std::string> lines;
};

/// Reports progress: fraction done in [0, 1] and what is being done. Never prints by itself.
using Progress = std::function<void(double fraction, std::string_view what)>;

struct StudyKind {
    std::string name;         ///< the value of study.kind
    std::string summary;      ///< one line for the documentation
    Schema schema;            ///< the kind's keys (the common [study] keys are added by the runner)
    /// Checks that involve several keys (throw values.error(...)); load_study calls it, so a
    /// study that fails them writes nothing. May be empty.
    std::function<void(const StudyFile& study)> check;
    /// Runs a validated study, writing its results into `results`. Throws Error.
    std::function<StudyOutcome(const StudyFile& study, ResultDir& results, const Progress& progress)> run;
    /// A study of this kind as a core::Model, for the engines that run it many times (doe,
    /// optimize, calibrate): its parameters by key, its responses. Empty when the kind is not a
    /// model (a doe or a crush chart). Throws Error located in the study.
    std::function<std::unique_ptr<core::Model>(const StudyFile& study)> model;
};

/// Every registered kind, in documentation order.
const std::vector<StudyKind>& study_kinds();
/// The kind of that name, or nullptr.
const StudyKind* find_kind(std::string_view name);

/// The kinds (one function per file kind_<name>.cpp).
StudyKind calibrate_kind();
StudyKind crush_chart_kind();
StudyKind doe_kind();
StudyKind head_impact_kind();
StudyKind mesh_convergence_kind();
StudyKind optimize_kind();
StudyKind pendulum_rig_kind();
StudyKind seat_sled_kind();
StudyKind seat_structure_kind();
StudyKind sled_kind();

}  // namespace crushpad::studies
