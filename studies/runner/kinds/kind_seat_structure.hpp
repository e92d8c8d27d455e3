#pragma once
// Study kind `seat_structure`: the seed's five-hinge aviation seat (chapter 7) solved three ways on
// one geometry (structures::run_seat_structure): plastic hinges (the Dynamic Analysis Program),
// rigid-flexible (RIFLEX) and fibre beam FE (COSMOS/M). The report sets Table 7.1 (linear static
// displacements at the loaded and hinge nodes) beside the seed's two columns, the nonlinear push
// (Figures 7.12-7.13), and the dynamic response to the step load with Table 7.2's initial
// velocities (seat-pan acceleration as Figure 7.17), with the geometry assumptions written out.
// Each formulation's dynamic run gets a verdict: INVALID when its energy balance is broken, else
// PASS or FAIL against the optional limits (the loaded node's set, the pan acceleration).
#include <optional>
#include <string>
#include <vector>

#include "core/criteria.hpp"
#include "core/quality.hpp"
#include "structures/seat_structure.hpp"
#include "studies/runner/results/results.hpp"
#include "studies/runner/schema/schema.hpp"

namespace crushpad::studies {

struct StudyFile;

/// The typed inputs of a seat_structure study (SI).
struct SeatStudyInputs {
    structures::SeatStructureInput seat;
    std::optional<double> load_node_set_limit;     ///< m: the loaded node's displacement at the end of the run
    std::optional<double> pan_acceleration_limit;  ///< m/s^2: peak filtered resultant pan acceleration
    double max_energy_error = 0.01;                ///< fraction of the energy scale; above: INVALID
    double table71_tolerance = 0.05;               ///< normalised Table 7.1 shapes "agree" within this

    /// From validated values; Error at the key for checks across keys (wall within the radius...).
    static SeatStudyInputs from(const Values& values);
};

/// One formulation's dynamic run judged: its quality, its checks and the verdict.
struct SeatRunVerdict {
    structures::Formulation formulation = structures::Formulation::PlasticHinge;
    core::Quality quality;
    std::vector<core::CriterionCheck> checks;
    core::Verdict verdict = core::Verdict::Pass;
};

/// Judges each run of `result` (energy balance -> quality; the limits -> checks).
std::vector<SeatRunVerdict> judge_seat(const SeatStudyInputs& inputs, const structures::SeatStructureResult& result);

/// The seat_structure schema (for tests and the documentation).
Schema seat_structure_schema();

/// "plastic hinges", "rigid-flexible", "beam FE".
std::string formulation_label(structures::Formulation formulation);

/// report.md of a run (seat_structure_report.cpp).
std::string seat_report_markdown(const StudyFile& study, const SeatStudyInputs& inputs,
                                 const structures::SeatStructureResult& result,
                                 const std::vector<SeatRunVerdict>& verdicts, double wall_time);

/// Writes table71.csv, push_<formulation>.csv, histories_<formulation>.csv and the charts
/// (seat_report.cpp).
void write_seat_data(const structures::SeatStructureResult& result, ResultDir& results);

}  // namespace crushpad::studies
