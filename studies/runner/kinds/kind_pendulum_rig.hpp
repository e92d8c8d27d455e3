#pragma once
// Study kind `pendulum_rig`: the seed's pendulum head-strike rig (chapter 4) with the structures
// library: one rig run (the striking pendulum as beam elements swinging from its release angle,
// arrested by the shocks; its largest bending stress against yield, the shock stroke against its
// limit, the rotation), the six rows of Table 4.1 computed beside the seed's Yield and Shock Fail
// columns (each disagreeing row rerun at the speed that would flip it), optionally their
// sensitivity to the release angle, and the trial test of section 4.7 with a drag estimate.
// The rig run gets the verdict: INVALID when its energy balance breaks or the swing had not turned
// back by the end of the run, else PASS or FAIL on the stress and the strokes.
#include <string>
#include <vector>

#include "core/criteria.hpp"
#include "core/quality.hpp"
#include "structures/pendulum_rig.hpp"
#include "studies/runner/results/results.hpp"
#include "studies/runner/schema/schema.hpp"

namespace crushpad::studies {

struct StudyFile;

/// The typed inputs of a pendulum_rig study (SI).
struct RigStudyInputs {
    structures::PendulumRigInput rig;
    std::string shock_law;            ///< constant, power_law or exponential
    double max_energy_error = 0.01;   ///< of the initial kinetic energy; above: INVALID
    bool table41 = true;
    structures::Table41Assumptions table41_assumptions;
    std::vector<double> sensitivity_angles;  ///< rad: Table 4.1 rerun at each release angle
    bool trial = true;
    structures::TrialTestInput trial_input;

    /// From validated values; Error at the key for checks across keys.
    static RigStudyInputs from(const Values& values);
};

/// A Table 4.1 row that disagrees with the seed, rerun at the speed that would make it agree
/// (stress and stroke grow about linearly with the speed under constant damping).
struct Table41Flip {
    std::size_t row = 0;              ///< 0-based
    bool yield = false;               ///< the Yield column (else Shock Fail)
    double speed_factor = 1.0;        ///< on the row's impact velocity
    structures::PendulumRigResult rerun;
};

struct RigStudyResult {
    structures::PendulumRigResult rig;
    core::Quality quality;
    std::vector<core::CriterionCheck> checks;
    core::Verdict verdict = core::Verdict::Pass;
    std::vector<structures::Table41Row> table41;
    std::vector<Table41Flip> flips;
    std::vector<std::vector<structures::Table41Row>> sensitivity;  ///< one table per sensitivity angle
    structures::TrialTestResult trial;
    double rig_time = 0.0, table41_time = 0.0, wall_time = 0.0;  ///< s
};

/// Runs everything the inputs ask for.
RigStudyResult run_rig_study(const RigStudyInputs& inputs);

/// What the reader must know beside the verdict: a shock law used far beyond its measured rates.
std::vector<std::string> rig_warnings(const RigStudyInputs& inputs, const structures::PendulumRigResult& result);

/// The pendulum_rig schema (for tests and the documentation).
Schema pendulum_rig_schema();

/// report.md (pendulum_rig_report.cpp).
std::string rig_report_markdown(const StudyFile& study, const RigStudyInputs& inputs, const RigStudyResult& result);

/// histories.csv, table41.csv, stress_along_beam.csv and the charts (pendulum_rig_report.cpp).
void write_rig_data(const RigStudyResult& result, ResultDir& results);

}  // namespace crushpad::studies
