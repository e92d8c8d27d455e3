#pragma once
// What is optimised: variables (variable.hpp), load cases, an objective and constraints over named
// model responses, and the model (any core::Model: fe_head's head impact, occupant's sled test, a
// FunctionModel over plain functions, a SurrogateModel over fitted surfaces).
//
//   Problem p(model);
//   p.add_variable(Variable::continuous("padding.layers[1].thickness", 0.02, 0.15).named("thickness"));
//   p.add_load_case({"36 ft/s", {{{"headform.velocity", 10.97}}, {}}});
//   p.set_objective(Objective::minimize_variable("thickness"));
//   p.add_constraint(Constraint::injury("hic", core::Occupant::Adult50th));   // hic <= 1000
//   p.validate();   // Error / ParameterError naming the variable, key, response or case at fault
//
// A design is evaluated at every load case (in parallel); a constraint must hold in each case it
// applies to (the worst case governs), the objective aggregates its cases (worst or mean). A run
// whose core::ModelOutput::quality is invalid, or whose flag response named by invalid_when() is
// 1, or that returns a non-finite value the problem uses, is invalid: never feasible.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/criteria.hpp"
#include "core/model.hpp"
#include "optimize/variable.hpp"

namespace crushpad::optimize {

/// One loading of the design: what it sets on top of the problem's fixed settings (a pulse, an
/// impact velocity, the occupant), and optionally its own model (the child's sled rather than the
/// adult's). Its name appears in reports ("FAR test 1", "36 ft/s").
struct LoadCase {
    std::string name;
    core::ParameterPoint settings;
    std::shared_ptr<const core::Model> model;  ///< null: the problem's model
};

enum class Relation {
    AtMost,   ///< value <= limit
    AtLeast,  ///< value >= limit
    Equal,    ///< value == limit (within Problem::equality_tolerance of the scale, default 1e-8)
};

/// How the objective combines its load cases.
enum class Aggregation {
    Worst,  ///< the largest value when minimising (the smallest when maximising)
    Mean,
};

/// A limit on a named response, in every load case it applies to.
struct Constraint {
    std::string label;      ///< as reports show it (default "<response> <= <limit>")
    std::string response;   ///< a model response name ("hic", "lumbar_lb")
    Relation relation = Relation::AtMost;
    double limit = 0.0;     ///< in the response's own unit (lbf for lumbar_lb)
    std::vector<std::string> load_cases;  ///< the cases it applies to (empty: all)
    double scale = 0.0;     ///< normalisation of the value for the solvers (0: |limit|, or 1 for a zero limit)
    /// An injury criterion of core's limits ("hic", "lumbar", "femur"): the limit in the unit of
    /// the model's response (hic, lumbar_lb, femur_lb) is filled in when the problem is validated.
    std::optional<core::Occupant> occupant;
    std::string criterion;

    static Constraint at_most(std::string response, double limit);
    static Constraint at_least(std::string response, double limit);
    static Constraint equal(std::string response, double limit);
    /// "hic" (response hic), "lumbar" (lumbar_lb) or "femur" (femur_lb) at most the occupant's
    /// limit from core::injury_limits: HIC 1000 / 1500 lbf adult, HIC 1200 / 300 lbf child.
    static Constraint injury(const std::string& criterion, core::Occupant occupant);

    Constraint& labelled(std::string l) { label = std::move(l); return *this; }
    Constraint& in_cases(std::vector<std::string> cases) { load_cases = std::move(cases); return *this; }
    Constraint& scaled(double s) { scale = s; return *this; }
    /// An injury constraint on another response (hic36).
    Constraint& on_response(std::string r) { response = std::move(r); return *this; }
};

/// What is minimised (or maximised): a model response aggregated over load cases, or a variable's
/// own value (the padding thickness).
struct Objective {
    std::string name;             ///< response name, or variable name when of_variable
    bool of_variable = false;
    bool maximize = false;
    Aggregation aggregation = Aggregation::Worst;
    std::vector<std::string> load_cases;  ///< empty: all
    double scale = 0.0;           ///< normalisation for the solvers (0: |value at the start|, or 1)

    static Objective minimize(std::string response, Aggregation a = Aggregation::Worst);
    static Objective maximize_response(std::string response, Aggregation a = Aggregation::Worst);
    static Objective minimize_variable(std::string variable);
    Objective& in_cases(std::vector<std::string> cases) { load_cases = std::move(cases); return *this; }
    Objective& scaled(double s) { scale = s; return *this; }
};

class Problem {
public:
    /// Over a model the problem shares.
    explicit Problem(std::shared_ptr<const core::Model> model, std::string name = "");
    /// Over a model that outlives the problem and every solve of it.
    explicit Problem(const core::Model& model, std::string name = "");

    Problem& add_variable(Variable v);
    Problem& add_load_case(LoadCase c);
    Problem& add_constraint(Constraint c);
    Problem& set_objective(Objective o);
    /// A setting every run makes (a key held away from the model's base value).
    Problem& fix(std::string key, double value);
    Problem& fix(std::string key, std::string choice);
    /// A flag response (0/1, such as fe_head's bottomed_out) that marks a run invalid when 1.
    Problem& invalid_when(std::string flag_response);
    /// |value - limit| / scale within which an equality constraint holds (default 1e-8).
    Problem& set_equality_tolerance(double t);

    const std::string& name() const { return name_; }
    const core::Model& model() const { return *model_; }
    std::shared_ptr<const core::Model> model_pointer() const { return model_; }
    const std::vector<Variable>& variables() const { return variables_; }
    const std::vector<Constraint>& constraints() const { return constraints_; }
    const std::optional<Objective>& objective() const { return objective_; }
    const core::ParameterPoint& fixed() const { return fixed_; }
    const std::vector<std::string>& invalid_flags() const { return invalid_flags_; }
    double equality_tolerance() const { return equality_tolerance_; }

    /// The load cases, or one case named "base" that sets nothing when none was added.
    const std::vector<LoadCase>& load_cases() const;
    /// Whether load cases were added (else load_cases() is the one "base" case).
    bool has_load_cases() const { return !cases_.empty(); }
    const core::Model& model_of(std::size_t load_case) const;
    /// Indices of the load cases a list of names selects (empty: all); Error naming an unknown case.
    std::vector<std::size_t> case_indices(const std::vector<std::string>& names) const;
    /// Index of the variable of that name; Error listing the names.
    std::size_t variable_index(const std::string& name) const;
    /// The indices of the continuous variables, in order.
    std::vector<std::size_t> continuous_variables() const;
    /// The indices of the integer and categorical variables, in order.
    std::vector<std::size_t> discrete_variables() const;

    /// Checks everything a solve relies on; Error (or core::ParameterError for a key's value)
    /// naming the variable, key, response, load case or constraint at fault, with what is valid.
    /// The solve entry points call it; it also fills injury limits in.
    void validate();

    /// A constraint with its limit resolved (after validate()).
    const Constraint& constraint(std::size_t i) const { return constraints_.at(i); }

    /// Whether variable i is searched in log10.
    bool log_scaled(std::size_t i) const;
    /// Unit coordinate of a physical value of continuous variable i, and back; dx/dz.
    double to_unit(std::size_t i, double x) const;
    double from_unit(std::size_t i, double z) const;
    double unit_derivative(std::size_t i, double z) const;

    /// The start: one value per variable (continuous: SI; discrete: value index 0).
    std::vector<double> start() const;
    /// The model point of a design (one value per variable: SI for continuous, the value index for
    /// integer and categorical variables) in a load case: fixed settings, then the case's, then
    /// the variables'.
    core::ParameterPoint point(const std::vector<double>& values, std::size_t load_case) const;
    /// The SI value of a design's variable i (the integer itself for an integer variable; the
    /// option index for a categorical one).
    double value_of(const std::vector<double>& values, std::size_t i) const;
    /// The objective's scale and each constraint's (after validate()).
    double constraint_scale(std::size_t i) const;

private:
    void resolve_variable(Variable& v) const;

    std::shared_ptr<const core::Model> model_;
    std::string name_;
    std::vector<Variable> variables_;
    std::vector<bool> log_;  // per variable, resolved
    std::vector<LoadCase> cases_;
    std::vector<LoadCase> default_case_;
    std::vector<Constraint> constraints_;
    std::optional<Objective> objective_;
    core::ParameterPoint fixed_;
    std::vector<std::string> invalid_flags_;
    double equality_tolerance_ = 1e-8;
};

std::string to_string(Relation r);  ///< "<=", ">=", "=="

}  // namespace crushpad::optimize
