#pragma once
// What a solve returns: the outcome and why it stopped (a Ceres-style brief report), the best
// design with each constraint's margin and its quality state, the confirming run of a surrogate
// strategy, the iteration history, every model run, the table of discrete choices, the
// evaluations used and the wall time. Everything a study report needs; the library prints
// nothing.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "optimize/evaluation.hpp"
#include "optimize/problem.hpp"

namespace crushpad::optimize {

enum class Outcome {
    Optimum,     ///< the best design meets every limit in a valid run and the search converged
    Feasible,    ///< the best design meets every limit in a valid run, but the search stopped on a budget
                 ///< (or the surrogate and the model still disagree)
    Infeasible,  ///< no valid design met every limit: `best` is the least-violating design, not an answer
};
std::string to_string(Outcome o);  ///< "optimum", "feasible, not converged", "infeasible"

struct VariableValue {
    std::string name, key, unit;
    VariableKind kind = VariableKind::Continuous;
    double value = 0.0;      ///< SI (continuous, integer); the option index (categorical)
    std::string choice;      ///< the option's label (categorical, integer)
    bool at_bound = false;   ///< continuous: within 1e-6 of the range (in unit coordinates) of a bound
};

/// A constraint's value at a design (what the evaluation gave: worst value, where it governs, its
/// margin and pass) with what the constraint is.
struct ConstraintReport : ConstraintValue {
    std::string label, response, unit;
    Relation relation = Relation::AtMost;
    double limit = 0.0;
    std::vector<std::pair<std::string, double>> per_case;  ///< load case name, value
};

struct DesignReport {
    int evaluation = -1;        ///< index in Result::history (-1: none)
    std::vector<VariableValue> variables;
    double objective = 0.0;
    std::vector<ConstraintReport> constraints;
    bool valid = false;
    std::vector<std::string> quality_reasons;  ///< "<load case>: <reason>" of an invalid run
    bool feasible = false;                     ///< valid and every constraint passes: the limits are met
    double max_violation = 0.0;
    std::vector<CaseRun> runs;                 ///< per load case: every scalar, quality, warnings, histories (kept)
};

/// A surrogate's prediction of one response at its optimum against the model's confirming run.
struct Prediction {
    std::string response, load_case;
    double predicted = 0.0, model = 0.0;
    double cv_rmse = 0.0;      ///< the surface's cross-validated RMSE
    bool agrees = false;       ///< |model - predicted| <= agreement factor x cv_rmse
};

struct Confirmation {
    DesignReport design;       ///< the model run at the surrogate's optimum
    std::vector<Prediction> predictions;
    bool agrees = false;       ///< every prediction agrees
    int round = 0;             ///< the round (surrogate strategy) or iteration (SRSM) it closed
};

/// One iteration of a strategy (direct: each point the solver asked for; surrogate: each round;
/// SRSM: each iteration with its subregion).
struct IterationRecord {
    int iteration = 0;
    int combination = 0;
    int evaluations = 0;          ///< designs evaluated so far (in its combination)
    int model_runs = 0;           ///< model runs so far (designs x load cases, all combinations)
    std::vector<double> design;   ///< the iterate (one value per variable)
    double objective = 0.0;       ///< at the iterate (model run; SRSM/surrogate: the confirming run)
    double predicted_objective = std::nan("");  ///< surrogate strategies: the surface's value at the iterate
    double max_violation = 0.0;
    bool feasible = false;
    double best_objective = std::nan("");  ///< the best feasible objective so far (NaN: none yet)
    std::vector<double> region_lower, region_upper;  ///< SRSM: the subregion (one per variable; discrete: their value)
    double design_change = std::nan(""), objective_change = std::nan("");  ///< SRSM convergence measures
    std::string note;
};

/// One row of the discrete-choice table: a combination of integer and categorical values, optimised
/// over the continuous variables.
struct ChoiceRow {
    int combination = 0;
    std::vector<std::string> labels;  ///< one per discrete variable, in the problem's order
    Outcome outcome = Outcome::Infeasible;
    std::string termination;
    DesignReport best;                ///< its best design
    int evaluations = 0;              ///< designs evaluated for it
};

struct Result {
    std::string problem;            ///< the problem's name
    std::string strategy;           ///< "direct", "surrogate", "srsm"
    std::string algorithm;          ///< the solver ("cobyla", "slsqp + polynomial", ...)
    Outcome outcome = Outcome::Infeasible;
    std::string termination;        ///< why it stopped: "converged (x tolerance)", "evaluation limit", ...
    std::string message;            ///< more words, for the report

    DesignReport best;              ///< the reported design (Outcome says whether it meets the limits)
    std::optional<Confirmation> confirmation;  ///< surrogate strategies: the final confirming run
    std::vector<IterationRecord> iterations;
    std::vector<Evaluation> history;           ///< every design run, in order (histories only for reported ones)
    std::vector<ChoiceRow> choices;            ///< empty without discrete variables
    std::vector<std::string> variable_names;   ///< the problem's variables, for history columns
    std::vector<std::string> constraint_labels;
    std::vector<std::string> notes;            ///< e.g. "gradients by central finite differences: the model has no derivatives"

    int evaluations = 0;            ///< designs evaluated (each a run of every load case)
    int model_runs = 0;             ///< model runs (designs x load cases)
    int surrogate_evaluations = 0;  ///< predictions made by the surrogate strategies' inner solves
    double wall_time = 0.0;         ///< s

    /// True when the best design meets every limit in a valid run (Optimum or Feasible).
    bool limits_met() const { return outcome != Outcome::Infeasible && best.feasible; }
    /// One line, as Ceres' Summary::BriefReport: "srsm: optimum, converged (design change 0.4%);
    /// objective 0.0827 m; 2 constraints met; 68 evaluations (136 runs) in 0.1 s".
    std::string brief_report() const;
    /// Several lines: the brief report, the best design, each constraint with its margin and
    /// governing case, the quality state, the confirmation, the choice table.
    std::string full_report() const;
};

/// The report of an evaluated design.
DesignReport report_design(const Problem& problem, const Evaluation& e);

}  // namespace crushpad::optimize
