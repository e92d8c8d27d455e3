#include "optimize/result.hpp"

#include <sstream>

#include "core/enum_names.hpp"
#include "core/parameters.hpp"

namespace crushpad::optimize {

namespace {
constexpr core::EnumName<Outcome> outcome_names[] = {
    {Outcome::Optimum, "optimum"}, {Outcome::Feasible, "feasible, not converged"}, {Outcome::Infeasible, "infeasible"}};
}  // namespace

std::string to_string(Outcome o) { return std::string(core::enum_name(outcome_names, o)); }

DesignReport report_design(const Problem& problem, const Evaluation& e) {
    DesignReport d;
    d.evaluation = e.index;
    for (std::size_t i = 0; i < problem.variables().size(); ++i) {
        const Variable& v = problem.variables()[i];
        VariableValue vv;
        vv.name = v.name;
        vv.key = v.key;
        vv.unit = v.unit;
        vv.kind = v.kind;
        vv.value = e.values[i];
        if (v.kind == VariableKind::Categorical) {
            vv.choice = v.label(static_cast<int>(e.values[i]));
        } else if (v.kind == VariableKind::Integer) {
            vv.choice = core::shortest_number(e.values[i]);
        } else {
            const double z = problem.to_unit(i, e.values[i]);
            vv.at_bound = z <= 1e-6 || z >= 1.0 - 1e-6;
        }
        d.variables.push_back(vv);
    }
    d.objective = e.objective;
    const auto& cases = problem.load_cases();
    for (std::size_t i = 0; i < problem.constraints().size(); ++i) {
        const Constraint& k = problem.constraint(i);
        const ConstraintValue& cv = e.constraints[i];
        ConstraintReport r;
        static_cast<ConstraintValue&>(r) = cv;
        r.label = k.label;
        r.response = k.response;
        for (const core::ResponseInfo& info : problem.model_of(problem.case_indices(k.load_cases).front()).responses())
            if (info.name == k.response) r.unit = info.unit;
        r.relation = k.relation;
        r.limit = k.limit;
        const std::vector<std::size_t> idx = problem.case_indices(k.load_cases);
        for (std::size_t j = 0; j < idx.size(); ++j) r.per_case.emplace_back(cases[idx[j]].name, cv.values[j]);
        d.constraints.push_back(r);
    }
    d.valid = e.valid;
    d.quality_reasons = e.invalid_reasons;
    d.feasible = e.feasible;
    d.max_violation = e.max_violation;
    d.runs = e.runs;
    return d;
}

namespace {

std::string num(double v) { return core::message_number(v); }

std::string design_text(const DesignReport& d) {
    std::string s;
    for (const VariableValue& v : d.variables) {
        s += (s.empty() ? "" : ", ") + v.name + " = ";
        if (v.kind == VariableKind::Continuous) s += num(v.value) + (v.unit.empty() ? "" : " " + v.unit) + (v.at_bound ? " (at bound)" : "");
        else s += v.choice;
    }
    return s;
}

}  // namespace

std::string Result::brief_report() const {
    std::ostringstream os;
    int met = 0;
    for (const ConstraintReport& c : best.constraints) met += c.pass ? 1 : 0;
    os << strategy << " (" << algorithm << "): " << to_string(outcome) << ", " << termination << "; objective " << num(best.objective);
    if (!best.constraints.empty()) os << "; " << met << " of " << best.constraints.size() << " constraints met";
    if (!best.valid) os << "; best design INVALID";
    os << "; " << evaluations << " evaluations (" << model_runs << " model runs) in " << num(wall_time) << " s";
    return os.str();
}

std::string Result::full_report() const {
    std::ostringstream os;
    os << brief_report() << "\n";
    if (!message.empty()) os << "  " << message << "\n";
    os << (outcome == Outcome::Infeasible ? "least-violating design: " : "best design: ") << design_text(best) << "\n";
    os << "  objective " << num(best.objective) << (best.valid ? ", valid run" : ", INVALID run") << (best.feasible ? ", limits met" : ", limits NOT met")
       << "\n";
    for (const std::string& r : best.quality_reasons) os << "  invalid: " << r << "\n";
    for (const ConstraintReport& c : best.constraints)
        os << "  " << (c.pass ? "PASS " : "FAIL ") << c.label << ": " << num(c.value) << (c.unit.empty() ? "" : " " + c.unit) << " in "
           << c.load_case << ", margin " << num(100.0 * c.margin) << "%\n";
    if (confirmation) {
        os << "confirming run (round " << confirmation->round << "): " << (confirmation->agrees ? "agrees" : "disagrees")
           << " with the surrogate, " << (confirmation->design.feasible ? "limits met" : "limits NOT met") << "\n";
        for (const Prediction& p : confirmation->predictions)
            os << "  " << p.response << " (" << p.load_case << "): predicted " << num(p.predicted) << ", model " << num(p.model)
               << ", cross-validated RMSE " << num(p.cv_rmse) << (p.agrees ? "" : "  (disagrees)") << "\n";
    }
    if (!choices.empty()) {
        os << "choices:\n";
        for (const ChoiceRow& row : choices) {
            std::string labels;
            for (const std::string& l : row.labels) labels += (labels.empty() ? "" : " / ") + l;
            os << "  " << labels << ": " << to_string(row.outcome) << ", objective " << num(row.best.objective) << ", " << row.evaluations
               << " evaluations\n";
        }
    }
    for (const std::string& n : notes) os << "note: " << n << "\n";
    return os.str();
}

}  // namespace crushpad::optimize
