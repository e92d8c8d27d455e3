#include "optimize/solver.hpp"

#include "core/enum_names.hpp"
#include "core/error.hpp"
#include "core/parameters.hpp"
#include "optimize/ipopt_backend.hpp"
#include "optimize/nlopt_backend.hpp"

namespace crushpad::optimize {

namespace {
constexpr core::EnumName<Algorithm> algorithm_names[] = {
    {Algorithm::Cobyla, "cobyla"},
    {Algorithm::Slsqp, "slsqp"},
    {Algorithm::Mma, "mma"},
    {Algorithm::Ccsaq, "ccsaq"},
    {Algorithm::Bobyqa, "bobyqa"},
    {Algorithm::DirectL, "direct_l"},
    {Algorithm::Isres, "isres"},
    {Algorithm::Crs2, "crs2"},
    {Algorithm::Mlsl, "mlsl"},
    {Algorithm::Ipopt, "ipopt"},
};
}  // namespace

std::string to_string(Algorithm a) { return std::string(core::enum_name(algorithm_names, a)); }

std::vector<Algorithm> all_algorithms() {
    std::vector<Algorithm> all;
    for (const core::EnumName<Algorithm>& row : algorithm_names) all.push_back(row.value);
    return all;
}

Algorithm algorithm_from_string(const std::string& name) {
    std::vector<std::string> names;
    for (Algorithm a : all_algorithms()) {
        if (core::canonical_choice(name) == to_string(a)) return a;
        names.push_back(to_string(a));
    }
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw Error("optimize: unknown algorithm '" + name + "'" + core::did_you_mean(core::canonical_choice(name), names) +
                " (algorithms: " + list + ")");
}

bool needs_gradients(Algorithm a) { return a == Algorithm::Slsqp || a == Algorithm::Mma || a == Algorithm::Ccsaq || a == Algorithm::Ipopt; }

bool is_global(Algorithm a) { return a == Algorithm::DirectL || a == Algorithm::Isres || a == Algorithm::Crs2 || a == Algorithm::Mlsl; }

void SolverOptions::validate() const {
    auto bad = [](const std::string& what) { throw Error("optimize: solver options: " + what); };
    if (max_evaluations < 1) bad("max_evaluations must be >= 1");
    if (!(max_time >= 0.0)) bad("max_time must be >= 0 (0: no limit)");
    if (!(x_tolerance >= 0.0) || !(f_tolerance >= 0.0) || (x_tolerance == 0.0 && f_tolerance == 0.0))
        bad("x_tolerance and f_tolerance must be >= 0 and not both 0");
    if (!(constraint_tolerance > 0.0 && constraint_tolerance < 1.0)) bad("constraint_tolerance must be in (0, 1)");
    if (population < 0) bad("population must be >= 0 (0: NLopt's default)");
    if (!(initial_step >= 0.0 && initial_step <= 1.0)) bad("initial_step must be in [0, 1] (scaled variables; 0: NLopt's choice)");
    if (!(global_share > 0.0 && global_share <= 1.0)) bad("global_share must be in (0, 1]");
    if (ipopt_hessian_memory < 1) bad("ipopt_hessian_memory must be >= 1");
}

SolverResult solve_nlp(const Nlp& nlp, const SolverOptions& options) {
    options.validate();
    if (nlp.n < 1) throw Error("optimize: the program has no variables");
    if (static_cast<int>(nlp.lower.size()) != nlp.n || static_cast<int>(nlp.upper.size()) != nlp.n ||
        static_cast<int>(nlp.start.size()) != nlp.n)
        throw Error("optimize: internal: bounds and start do not match the variables");
    for (int j = 0; j < nlp.n; ++j)
        if (!(nlp.lower[static_cast<std::size_t>(j)] < nlp.upper[static_cast<std::size_t>(j)]))
            throw Error("optimize: internal: scaled variable " + std::to_string(j + 1) + " has an empty range");
    if (!nlp.evaluate) throw Error("optimize: internal: the program has no evaluate()");
    if (needs_gradients(options.algorithm) && !nlp.has_gradients)
        throw Error("optimize: " + to_string(options.algorithm) + " needs gradients, which this program does not give");
    if (options.algorithm == Algorithm::Ipopt) return solve_with_ipopt(nlp, options);
    return solve_with_nlopt(nlp, options);
}

}  // namespace crushpad::optimize
