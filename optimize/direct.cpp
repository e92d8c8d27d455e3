// solve_direct: a solver on the model itself. The start design runs first (it fixes the
// objective's scale); with starts > 1 a scrambled Sobol screen of the box runs in one parallel
// batch and the best screened designs (ranks_before) start further local searches.
#include <algorithm>
#include <numeric>
#include <optional>

#include "core/enum_names.hpp"
#include "core/error.hpp"
#include "doe/space_filling.hpp"
#include "optimize/categorical.hpp"
#include "optimize/strategies.hpp"

namespace crushpad::optimize {

void DirectOptions::validate() const {
    solver.validate();
    if (starts < 1) throw Error("optimize: direct options: starts must be >= 1");
    if (screen_points < 0) throw Error("optimize: direct options: screen_points must be >= 0 (0: 8 per extra start)");
    if (!(gradients.step > 0.0 && gradients.step < 0.1)) throw Error("optimize: direct options: the finite-difference step must be in (0, 0.1)");
}

namespace {

CombinationResult solve_combination(const Problem& problem, Runner& runner, const Combination& combo, const DirectOptions& o) {
    Subproblem sp(problem, runner, combo.values, combo.index, o.gradients, o.solver.constraint_tolerance);
    const bool gradients = needs_gradients(o.solver.algorithm);
    Nlp nlp = sp.nlp(gradients);
    sp.set_phase(Phase::Start);
    sp.evaluate(nlp.start, false);

    std::vector<std::vector<double>> starts = {nlp.start};
    if (o.starts > 1) {
        const int n = o.screen_points > 0 ? o.screen_points : 8 * (o.starts - 1);
        std::vector<doe::Factor> unit;
        for (int k = 0; k < nlp.n; ++k) unit.push_back(doe::Factor::continuous(std::string("z").append(std::to_string(k + 1)), 0.0, 1.0));
        const doe::Design screen = doe::sobol(unit, n, o.seed);
        std::vector<std::vector<double>> designs;
        for (int i = 0; i < screen.size(); ++i) {
            std::vector<double> z(static_cast<std::size_t>(nlp.n));
            for (int k = 0; k < nlp.n; ++k) z[static_cast<std::size_t>(k)] = screen.unit(i, k);
            designs.push_back(sp.design_at(z));
        }
        const std::vector<int> idx = runner.run(designs, Phase::Design, 0, combo.index);
        std::vector<int> order = idx;
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return ranks_before(problem, runner.at(a), runner.at(b)); });
        for (int k = 0; k < o.starts - 1 && k < static_cast<int>(order.size()); ++k) starts.push_back(sp.unit_of(runner.at(order[k]).values));
    }

    CombinationResult r;
    r.converged = true;
    sp.set_phase(Phase::Search);
    for (std::size_t s = 0; s < starts.size(); ++s) {
        nlp.start = starts[s];
        const SolverResult found = solve_nlp(nlp, o.solver);
        r.converged = r.converged && found.converged;
        if (s == 0) {
            r.termination = found.termination;
            r.message = found.message;
        } else if (!found.converged) {
            r.termination += "; start " + std::to_string(s + 1) + ": " + found.termination;
        }
    }
    if (starts.size() > 1) r.message += (r.message.empty() ? "" : "; ") + std::to_string(starts.size()) + " local searches";

    // No feasible design: search for the least-violating one (the largest normalised violation,
    // any invalid run worse than every valid one), with half the budget again, so that an
    // infeasible problem reports the design closest to meeting its limits.
    if (nlp.m() > 0 && !runner.at(runner.best(combo.index)).feasible) {
        Nlp least;
        least.n = nlp.n;
        least.lower = nlp.lower;
        least.upper = nlp.upper;
        least.start = sp.unit_of(runner.at(runner.best(combo.index)).values);
        least.equality_tolerance = nlp.equality_tolerance;
        const std::vector<bool> equality = nlp.equality;
        const double margin = o.solver.constraint_tolerance;
        // The merit the report ranks by: the largest violation, any invalid run worse than every
        // valid one.
        least.evaluate = [&sp, &runner, equality, margin](const std::vector<double>& z, bool) {
            const NlpValues v = sp.evaluate(z, false);
            NlpValues out;
            for (std::size_t i = 0; i < v.g.size(); ++i)
                out.f = std::max(out.f, equality[i] ? std::abs(v.g[i]) : v.g[i] - margin);
            if (!runner.at(sp.last_evaluation()).valid) out.f += 1e3;
            return out;
        };
        // A global search (DIRECT-L, then COBYLA from its best): the valid region of an
        // infeasible problem is often a narrow band that a local search loses at its edge.
        SolverOptions lo = o.solver;
        lo.algorithm = Algorithm::DirectL;
        lo.polish = true;
        lo.max_evaluations = std::max(20, o.solver.max_evaluations / 2);
        const SolverResult found = solve_nlp(least, lo);
        r.converged = false;
        r.termination += "; no feasible design: least-violation search " + found.termination;
    }
    if (gradients) r.notes.push_back("gradients: " + sp.gradient_source());
    r.best = runner.best(combo.index);
    r.iterations = records_from_history(problem, runner, combo.index, {Phase::Start, Phase::Search});
    return r;
}

}  // namespace

EnumerationSettings enumeration_settings(const std::string& strategy, const std::string& algorithm,
                                         const CommonOptions& common) {
    EnumerationSettings s;
    s.strategy = strategy;
    s.algorithm = algorithm;
    s.threads = common.threads;
    s.max_combinations = common.max_combinations;
    s.histories = common.histories;
    return s;
}

Result solve_direct(const Problem& problem, const DirectOptions& options) {
    options.validate();
    const std::string algorithm = to_string(options.solver.algorithm);
    const EnumerationSettings settings = enumeration_settings("direct", algorithm, options.common);
    return enumerate_and_solve(problem, settings, [&](Runner& runner, const Combination& c) {
        return solve_combination(runner.problem(), runner, c, options);
    });
}

namespace {
constexpr core::EnumName<Strategy> strategy_names[] = {
    {Strategy::Direct, "direct"}, {Strategy::Surrogate, "surrogate"}, {Strategy::Srsm, "srsm"}};
}  // namespace

std::string to_string(Strategy s) { return std::string(core::enum_name(strategy_names, s)); }

Strategy strategy_from_string(const std::string& name) {
    if (const std::optional<Strategy> s = core::enum_value(strategy_names, name)) return *s;
    throw Error("optimize: unknown strategy '" + name + "' (strategies: " + core::enum_names_text(strategy_names) + ")");
}

Result solve(const Problem& problem, const SolveOptions& options) {
    switch (options.strategy) {
        case Strategy::Direct: return solve_direct(problem, options.direct);
        case Strategy::Surrogate: return solve_surrogate(problem, options.surrogate);
        case Strategy::Srsm: return solve_srsm(problem, options.srsm);
    }
    throw Error("optimize: unknown strategy");
}

}  // namespace crushpad::optimize
