#pragma once
// Study kind `calibrate`: fits named parameters of model studies (sled studies of one run, or any
// kind that is a core::Model) to test data with the calibrate library, and predicts the tests
// each fit was not fitted to. A study declares:
//   [[parameters]]               the fitted model keys: start, bounds, scale, optional known truth
//   [[experiments]]              one test each: its model study, test file, time offset, and
//     [[experiments.channels]]   test channels against model histories (CFC class, unit, weight)
//     [[experiments.targets]]    scalar targets (a response, a history's peak, HIC with its window)
//       [[experiments.targets.codes]]  other codes' values of the target, shown beside the model's
//   [[fits]]                     which experiments each fit uses and which it predicts
// and writes report.md, summary.json, one overlay chart (PNG + SVG) per channel and fit, and one
// calibrated parameter file per fit, which sled studies load with `model.parameter_file`.
// The inputs are read in calibrate_inputs.cpp, the run and its report in kind_calibrate.cpp.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/fit.hpp"
#include "calibrate/synthetic_test.hpp"
#include "studies/runner/kinds/model_study.hpp"
#include "studies/runner/schema/schema.hpp"

namespace crushpad::studies {

/// A fitted parameter as the study gives it.
struct CalibrateParameter {
    calibrate::FitParameter fit;  ///< key, start, bounds, log scale (SI)
    ModelKey key;
    std::optional<double> truth;  ///< SI: the value the data were made with, when known
    const Values* item = nullptr;
};

/// Another code's (or the test's other source's) value of a target, for the report.
struct CodeValue {
    std::string code;
    double value = 0.0;  ///< in the target's unit
};

struct CalibrateExperiment {
    calibrate::Experiment experiment;  ///< model, test file, channels, targets, window, offset
    std::filesystem::path model_file;
    std::string fingerprint;           ///< of the model study's text
    std::vector<std::vector<CodeValue>> codes;  ///< per target
    std::optional<calibrate::SyntheticTest> synthetic;  ///< made by the study (synthetic.noise given)
    const Values* item = nullptr;
};

/// One calibration of the study: the experiments fitted jointly and those predicted.
struct CalibrateFit {
    std::string name;
    std::vector<std::string> fit, predict;  ///< experiment names
    /// The [[parameters]] keys this fit fits; empty: every one that applies to a fitted experiment.
    /// The others are not part of the fit: its runs take the model's values for them.
    std::vector<std::string> parameters;
    std::string description;
};

struct CalibrateInputs {
    std::vector<CalibrateParameter> parameters;
    std::vector<CalibrateExperiment> experiments;
    std::vector<CalibrateFit> fits;
    calibrate::ProblemOptions problem;
    calibrate::FitOptions fit;
    calibrate::CovarianceOptions covariance;

    /// The calibration spec of one fit (its experiments' test data read).
    calibrate::CalibrationSpec spec(const CalibrateFit& fit) const;
    const CalibrateExperiment& experiment(const std::string& name) const;
};

/// Writes each synthetic experiment's test as ISO-MME in `directory`/<experiment name>/ and points
/// the experiment at it, reading its data back from the file (the whole path a lab's file takes).
void write_synthetic_tests(CalibrateInputs& in, const std::filesystem::path& directory);

/// The calibrate kind's keys.
Schema calibrate_schema();
/// Reads the study: loads each experiment's model study and test file and checks every key
/// against the model (Error at the file, line and key).
CalibrateInputs calibrate_inputs(const StudyFile& study);
/// The load-time check: the inputs, then each experiment's comparison prepared against one run of
/// its model at the start values, so that a channel that maps to no history, units that do not
/// convert or a test record too short fail before anything is written, at the key's line.
void check_calibrate_study(const StudyFile& study);

}  // namespace crushpad::studies
