#include "optimize/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/enum_names.hpp"
#include "core/error.hpp"
#include "core/parameters.hpp"

namespace crushpad::optimize {

namespace {
constexpr core::EnumName<Phase> phase_names[] = {
    {Phase::Start, "start"}, {Phase::Search, "search"},
    {Phase::Gradient, "gradient"}, {Phase::Design, "design"},
    {Phase::Confirmation, "confirmation"}, {Phase::Choice, "choice"},
};
}  // namespace

std::string to_string(Phase p) { return std::string(core::enum_name(phase_names, p)); }

namespace {

double response(const Problem& p, const CaseRun& run, const std::string& name, std::size_t c) {
    const auto it = run.scalars.find(name);
    if (it == run.scalars.end())
        throw Error("optimize: the " + p.model_of(c).kind() + " model '" + p.model_of(c).label() + "' declares response '" + name +
                    "' but its run of load case '" + run.load_case + "' did not return it");
    return it->second;
}

}  // namespace

double signed_objective(const Problem& problem, double objective) { return problem.objective()->maximize ? -objective : objective; }

Evaluation score(const Problem& problem, std::vector<double> values, std::vector<CaseRun> runs) {
    const auto& cases = problem.load_cases();
    if (runs.size() != cases.size()) throw Error("optimize: internal: runs do not match the load cases");
    Evaluation e;
    e.values = std::move(values);
    e.runs = std::move(runs);
    auto invalid = [&](const std::string& why) {
        e.valid = false;
        e.invalid_reasons.push_back(why);
    };
    // Quality and flags.
    for (std::size_t c = 0; c < cases.size(); ++c) {
        const CaseRun& r = e.runs[c];
        if (!r.quality.valid) {
            if (r.quality.reasons.empty()) invalid(r.load_case + ": the run is invalid");
            for (const std::string& why : r.quality.reasons) invalid(r.load_case + ": " + why);
        }
        for (const std::string& flag : problem.invalid_flags())
            if (response(problem, r, flag, c) != 0.0) invalid(r.load_case + ": " + flag + " = 1");
    }
    // Objective.
    const Objective& o = *problem.objective();
    if (o.of_variable) {
        e.objective = e.values[problem.variable_index(o.name)];
    } else {
        const std::vector<std::size_t> idx = problem.case_indices(o.load_cases);
        double sum = 0.0, worst = o.maximize ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
        for (std::size_t c : idx) {
            const double v = response(problem, e.runs[c], o.name, c);
            if (!std::isfinite(v)) invalid(e.runs[c].load_case + ": objective " + o.name + " is not finite");
            sum += v;
            worst = o.maximize ? std::min(worst, v) : std::max(worst, v);
        }
        e.objective = o.aggregation == Aggregation::Mean ? sum / static_cast<double>(idx.size()) : worst;
    }
    // Constraints.
    bool all_pass = true;
    for (std::size_t i = 0; i < problem.constraints().size(); ++i) {
        const Constraint& k = problem.constraint(i);
        const double scale = problem.constraint_scale(i);
        ConstraintValue cv;
        cv.margin = std::numeric_limits<double>::infinity();
        for (std::size_t c : problem.case_indices(k.load_cases)) {
            const double v = response(problem, e.runs[c], k.response, c);
            cv.values.push_back(v);
            double margin = 0.0;
            if (!std::isfinite(v)) {
                invalid(e.runs[c].load_case + ": " + k.response + " is not finite");
                margin = -std::numeric_limits<double>::infinity();
            } else if (k.relation == Relation::AtMost) {
                margin = (k.limit - v) / scale;
            } else if (k.relation == Relation::AtLeast) {
                margin = (v - k.limit) / scale;
            } else {
                margin = -std::abs(v - k.limit) / scale;
            }
            if (margin < cv.margin || cv.load_case.empty()) {
                cv.margin = margin;
                cv.value = v;
                cv.load_case = e.runs[c].load_case;
            }
        }
        cv.pass = k.relation == Relation::Equal ? cv.margin >= -problem.equality_tolerance() : cv.margin >= 0.0;
        if (!cv.pass) {
            all_pass = false;
            e.max_violation = std::max(e.max_violation, std::isfinite(cv.margin) ? -cv.margin : std::numeric_limits<double>::max());
        }
        e.constraints.push_back(cv);
    }
    e.feasible = e.valid && all_pass;
    return e;
}

bool ranks_before(const Problem& problem, const Evaluation& a, const Evaluation& b) {
    if (a.feasible != b.feasible) return a.feasible;
    if (a.feasible) return signed_objective(problem, a.objective) < signed_objective(problem, b.objective);
    if (a.valid != b.valid) return a.valid;
    if (a.max_violation != b.max_violation) return a.max_violation < b.max_violation;
    return signed_objective(problem, a.objective) < signed_objective(problem, b.objective);
}

}  // namespace crushpad::optimize
