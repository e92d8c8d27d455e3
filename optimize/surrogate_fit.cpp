#include "optimize/surrogate_fit.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "optimize/strategies.hpp"
#include "optimize/surrogate_model.hpp"

namespace crushpad::optimize {

std::vector<std::pair<std::size_t, std::string>> needed_responses(const Problem& problem) {
    std::vector<std::pair<std::size_t, std::string>> out;
    auto add = [&](std::size_t c, const std::string& r) {
        if (std::find(out.begin(), out.end(), std::make_pair(c, r)) == out.end()) out.emplace_back(c, r);
    };
    const Objective& o = *problem.objective();
    if (!o.of_variable)
        for (std::size_t c : problem.case_indices(o.load_cases)) add(c, o.name);
    for (const Constraint& k : problem.constraints())
        for (std::size_t c : problem.case_indices(k.load_cases)) add(c, k.response);
    std::sort(out.begin(), out.end());
    return out;
}

doe::InputSpace continuous_space(const Problem& problem, const std::vector<double>& lower, const std::vector<double>& upper) {
    doe::InputSpace space;
    const std::vector<std::size_t> cont = problem.continuous_variables();
    for (std::size_t k = 0; k < cont.size(); ++k) {
        const Variable& v = problem.variables()[cont[k]];
        space.variables.push_back({v.key, v.unit, lower[k], upper[k], problem.log_scaled(cont[k])});
    }
    return space;
}

namespace {

bool inside(const doe::InputSpace& space, const Eigen::VectorXd& x) {
    for (int k = 0; k < space.size(); ++k) {
        const auto& v = space.variables[static_cast<std::size_t>(k)];
        const double tol = 1e-9 * (v.hi - v.lo);
        if (x(k) < v.lo - tol || x(k) > v.hi + tol) return false;
    }
    return true;
}

Eigen::VectorXd continuous_x(const Problem& problem, const Evaluation& e) {
    const std::vector<std::size_t> cont = problem.continuous_variables();
    Eigen::VectorXd x(static_cast<Eigen::Index>(cont.size()));
    for (std::size_t k = 0; k < cont.size(); ++k) x(static_cast<Eigen::Index>(k)) = e.values[cont[k]];
    return x;
}

// Training data over `space`: one row of xs and one value of ys per run.
doe::TrainingData training_data(const doe::InputSpace& space, const std::string& response, const std::vector<Eigen::VectorXd>& xs,
                                const std::vector<double>& ys) {
    doe::TrainingData data;
    data.space = space;
    data.response = response;
    data.x.resize(static_cast<Eigen::Index>(xs.size()), space.size());
    data.y.resize(static_cast<Eigen::Index>(ys.size()));
    for (std::size_t i = 0; i < xs.size(); ++i) {
        data.x.row(static_cast<Eigen::Index>(i)) = xs[i].transpose();
        data.y(static_cast<Eigen::Index>(i)) = ys[i];
    }
    return data;
}

// Best candidate by cross-validated RMSE; Error naming the response when none can be fitted.
std::pair<std::shared_ptr<const doe::Surrogate>, double> fit_one(const doe::TrainingData& data, const FitSpec& spec,
                                                                 const std::string& what) {
    try {
        doe::SurrogateSelection s = doe::select_surrogate(data, spec.candidates, spec.selection);
        const double rmse = s.scores[s.best].rmse;
        return {std::shared_ptr<const doe::Surrogate>(std::move(s.fitted[s.best])), rmse};
    } catch (const std::exception& e) {
        throw Error("optimize: no surrogate of " + what + " could be fitted on " + std::to_string(data.x.rows()) + " valid runs: " + e.what());
    }
}

}  // namespace

SurrogateFit fit_surrogates(const Problem& problem, const std::vector<const Evaluation*>& evaluations, const doe::InputSpace& space,
                            const FitSpec& spec) {
    SurrogateFit fit;
    std::vector<const Evaluation*> in;
    for (const Evaluation* e : evaluations)
        if (inside(space, continuous_x(problem, *e))) in.push_back(e);
    for (const auto& [c, name] : needed_responses(problem)) {
        std::vector<Eigen::VectorXd> xs;
        std::vector<double> ys;
        for (const Evaluation* e : in) {
            if (!e->valid) continue;
            const double y = e->runs[c].scalars.at(name);
            if (!std::isfinite(y)) continue;
            xs.push_back(continuous_x(problem, *e));
            ys.push_back(y);
        }
        const doe::TrainingData data = training_data(space, name, xs, ys);
        const std::string what = "'" + name + "' (load case '" + problem.load_cases()[c].name + "')";
        auto [surface, rmse] = fit_one(data, spec, what);
        fit.responses.push_back({c, name, surface, rmse});
    }
    // The invalid region, when some runs inside the box were invalid (and some valid).
    int invalid = 0;
    for (const Evaluation* e : in) invalid += e->valid ? 0 : 1;
    if (invalid > 0 && invalid < static_cast<int>(in.size())) {
        std::vector<Eigen::VectorXd> xs;
        std::vector<double> ys;
        for (const Evaluation* e : in) {
            xs.push_back(continuous_x(problem, *e));
            ys.push_back(e->valid ? -1.0 : 1.0);
        }
        const doe::TrainingData data = training_data(space, invalid_region_response, xs, ys);
        try {
            fit.invalid_region = doe::fit_surrogate(data, spec.invalid_region);
        } catch (const std::exception& e) {
            fit.notes.push_back(std::string("no surface of the invalid region could be fitted: ") + e.what());
        }
    }
    return fit;
}

Problem surrogate_problem(const Problem& problem, const SurrogateFit& fit, const std::vector<double>& lower,
                          const std::vector<double>& upper, const std::vector<double>& start, const std::vector<double>& tightening) {
    const auto& cases = problem.load_cases();
    // One SurrogateModel per load case that has fitted responses.
    std::vector<std::vector<SurrogateModel::Response>> per_case(cases.size());
    for (const FittedResponse& f : fit.responses) {
        std::string unit;
        for (const core::ResponseInfo& r : problem.model_of(f.load_case).responses())
            if (r.name == f.response) unit = r.unit;
        per_case[f.load_case].push_back({f.response, f.surface, unit});
    }
    std::size_t first = cases.size();
    for (std::size_t c = 0; c < cases.size(); ++c)
        if (!per_case[c].empty() && first == cases.size()) first = c;
    if (first == cases.size()) throw Error("optimize: the problem uses no model response: there is nothing to fit (use solve_direct)");
    if (fit.invalid_region) per_case[first].push_back({invalid_region_response, fit.invalid_region, ""});

    std::shared_ptr<const core::Model> base;
    std::vector<LoadCase> surrogate_cases;
    for (std::size_t c = 0; c < cases.size(); ++c) {
        if (per_case[c].empty()) continue;
        auto m = std::make_shared<SurrogateModel>("surrogate of " + problem.model_of(c).label() + ", " + cases[c].name, per_case[c]);
        if (!base) base = m;
        surrogate_cases.push_back({cases[c].name, {}, m});
    }
    Problem p(base, "surrogate of " + problem.name());
    const std::vector<std::size_t> cont = problem.continuous_variables();
    for (std::size_t k = 0; k < cont.size(); ++k) {
        Variable v = problem.variables()[cont[k]];
        v.lower = lower[k];
        v.upper = upper[k];
        v.scaling = problem.log_scaled(cont[k]) ? Scaling::Log : Scaling::Linear;
        v.start = std::clamp(start[k], lower[k], upper[k]);
        p.add_variable(v);
    }
    if (problem.has_load_cases())
        for (const LoadCase& lc : surrogate_cases) p.add_load_case(lc);
    p.set_objective(*problem.objective());
    for (std::size_t i = 0; i < problem.constraints().size(); ++i) {
        Constraint k = problem.constraint(i);
        k.occupant.reset();  // its limit is resolved already
        k.criterion.clear();
        k.scale = problem.constraint_scale(i);
        if (i < tightening.size() && tightening[i] > 0.0) {
            if (k.relation == Relation::AtMost) k.limit -= tightening[i] * k.scale;
            else if (k.relation == Relation::AtLeast) k.limit += tightening[i] * k.scale;
        }
        p.add_constraint(k);
    }
    if (fit.invalid_region) {
        Constraint k = Constraint::at_most(invalid_region_response, 0.0).labelled("valid run (surface of the invalid region)").scaled(1.0);
        if (problem.has_load_cases()) k.in_cases({cases[first].name});
        p.add_constraint(k);
    }
    p.set_equality_tolerance(problem.equality_tolerance());
    return p;
}

Prediction compare_prediction(const Problem& problem, const FittedResponse& f, const Evaluation& e,
                              const Eigen::VectorXd& x, double agreement) {
    Prediction p;
    p.response = f.response;
    p.load_case = problem.load_cases()[f.load_case].name;
    p.predicted = f.surface->predict(x);
    p.model = e.runs[f.load_case].scalars.at(f.response);
    p.cv_rmse = f.cv_rmse;
    p.agrees = std::abs(p.model - p.predicted) <= agreement * f.cv_rmse + 1e-12 * std::max(1.0, std::abs(p.model));
    return p;
}

SurrogateOptimum surrogate_optimum(const Problem& on_surfaces, const SolverOptions& solver, int starts,
                                      int screen_points, std::uint64_t seed, int& surrogate_evaluations) {
    DirectOptions inner;
    inner.solver = solver;
    inner.starts = starts;
    inner.screen_points = screen_points;
    inner.seed = seed;
    inner.common.threads = 1;
    inner.common.histories = HistoryPolicy::None;
    const Result found = solve_direct(on_surfaces, inner);
    surrogate_evaluations += found.evaluations;
    SurrogateOptimum optimum;
    for (const VariableValue& v : found.best.variables) optimum.continuous.push_back(v.value);
    optimum.predicted_objective = found.best.objective;
    optimum.feasible = found.best.feasible;
    return optimum;
}

}  // namespace crushpad::optimize
