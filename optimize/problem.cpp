#include "optimize/problem.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/enum_names.hpp"
#include "core/error.hpp"
#include "core/parameters.hpp"
#include "core/units.hpp"

namespace crushpad::optimize {
namespace {

struct NonOwning {
    void operator()(const core::Model*) const {}
};

std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
    return out.empty() ? "none" : out;
}

// Error unless the model gives the response; `user` says who asks ("constraint 'HIC <= 1000'").
void require_response(const core::Model& m, const std::string& name, const std::string& user) {
    std::vector<std::string> names;
    for (const core::ResponseInfo& r : m.responses()) {
        if (r.name == name) return;
        names.push_back(r.name);
    }
    throw Error("optimize: " + user + " uses response '" + name + "', which the " + m.kind() + " model '" + m.label() +
                "' does not give" + core::did_you_mean(name, names) + " (it gives: " + join(names) + ")");
}

std::optional<core::ResponseInfo> find_response(const core::Model& m, const std::string& name) {
    for (const core::ResponseInfo& r : m.responses())
        if (r.name == name) return r;
    return std::nullopt;
}

// The model's declaration of a key, with the variable's name in the message of an unknown key.
core::ParameterInfo declaration(const core::Model& m, const std::string& key, const std::string& user) {
    try {
        return m.parameter(key);
    } catch (const core::ParameterError& e) {
        throw core::ParameterError(key, user + ": " + e.problem());
    }
}

void check_number(const core::Model& m, const std::string& key, double value, const std::string& user) {
    const core::ParameterInfo info = declaration(m, key, user);
    if (!info.numeric())
        throw core::ParameterError(key, user + ": the key is a " + core::type_name(info.type) +
                                            ", not a number (a categorical key is a Variable::choice)");
    if (const std::string problem = info.value_problem(value); !problem.empty())
        throw core::ParameterError(key, user + ": " + problem);
}

void check_choice(const core::Model& m, const std::string& key, const std::string& choice, const std::string& user) {
    const core::ParameterInfo info = declaration(m, key, user);
    if (info.numeric())
        throw core::ParameterError(key, user + ": the key takes a number, not the choice '" + choice + "'");
    if (const std::string problem = info.choice_problem(choice); !problem.empty())
        throw core::ParameterError(key, user + ": " + problem);
}

std::vector<std::string> keys_of(const core::ParameterPoint& p) {
    std::vector<std::string> k;
    for (const auto& [key, v] : p.numbers) k.push_back(key);
    for (const auto& [key, v] : p.choices) k.push_back(key);
    return k;
}

}  // namespace

namespace {
constexpr core::EnumName<Relation> relation_names[] = {{Relation::AtMost, "<="}, {Relation::AtLeast, ">="}, {Relation::Equal, "=="}};
}  // namespace

std::string to_string(Relation r) { return std::string(core::enum_name(relation_names, r)); }

// ---- Constraint, Objective ----

namespace {
Constraint make_constraint(std::string response, Relation rel, double limit) {
    Constraint c;
    c.response = std::move(response);
    c.relation = rel;
    c.limit = limit;
    return c;
}
}  // namespace

Constraint Constraint::at_most(std::string response, double limit) { return make_constraint(std::move(response), Relation::AtMost, limit); }
Constraint Constraint::at_least(std::string response, double limit) { return make_constraint(std::move(response), Relation::AtLeast, limit); }
Constraint Constraint::equal(std::string response, double limit) { return make_constraint(std::move(response), Relation::Equal, limit); }

Constraint Constraint::injury(const std::string& criterion, core::Occupant occupant) {
    Constraint c;
    c.criterion = criterion;
    c.occupant = occupant;
    c.relation = Relation::AtMost;
    if (criterion == "hic") c.response = "hic";
    else if (criterion == "lumbar") c.response = "lumbar_lb";
    else if (criterion == "femur") c.response = "femur_lb";
    else
        throw Error("optimize: unknown injury criterion '" + criterion + "'; use hic, lumbar or femur" +
                    (core::nearest(criterion, {"hic", "lumbar", "femur"}).empty()
                         ? std::string()
                         : " (did you mean '" + core::nearest(criterion, {"hic", "lumbar", "femur"}) + "'?)"));
    return c;
}

Objective Objective::minimize(std::string response, Aggregation a) {
    Objective o;
    o.name = std::move(response);
    o.aggregation = a;
    return o;
}
Objective Objective::maximize_response(std::string response, Aggregation a) {
    Objective o = minimize(std::move(response), a);
    o.maximize = true;
    return o;
}
Objective Objective::minimize_variable(std::string variable) {
    Objective o;
    o.name = std::move(variable);
    o.of_variable = true;
    return o;
}

// ---- Problem ----

Problem::Problem(std::shared_ptr<const core::Model> model, std::string name) : model_(std::move(model)), name_(std::move(name)) {
    if (!model_) throw Error("optimize: a problem needs a model");
    if (name_.empty()) name_ = model_->label();
    default_case_.push_back(LoadCase{"base", {}, nullptr});
}

Problem::Problem(const core::Model& model, std::string name)
    : Problem(std::shared_ptr<const core::Model>(&model, NonOwning{}), std::move(name)) {}

void Problem::resolve_variable(Variable& v) const {
    if (v.name.empty()) v.name = v.key;
    if (v.kind == VariableKind::Categorical || v.key.empty()) return;
    try {
        const core::ParameterInfo info = model_->parameter(v.key);
        if (v.unit.empty() && info.type == core::ValueType::Quantity) v.unit = std::string(core::si_unit(info.dimension));
        if (v.scaling == Scaling::Auto) v.scaling = info.log_scale && v.kind == VariableKind::Continuous ? Scaling::Log : Scaling::Linear;
    } catch (const std::exception&) {
        // An unknown key: validate() reports it with the model's suggestion.
    }
}

Problem& Problem::add_variable(Variable v) {
    resolve_variable(v);
    log_.push_back(v.scaling == Scaling::Log);
    variables_.push_back(std::move(v));
    return *this;
}

Problem& Problem::add_load_case(LoadCase c) {
    cases_.push_back(std::move(c));
    return *this;
}

Problem& Problem::add_constraint(Constraint c) {
    constraints_.push_back(std::move(c));
    return *this;
}

Problem& Problem::set_objective(Objective o) {
    objective_ = std::move(o);
    return *this;
}

Problem& Problem::fix(std::string key, double value) {
    fixed_.numbers.emplace_back(std::move(key), value);
    return *this;
}

Problem& Problem::fix(std::string key, std::string choice) {
    fixed_.choices.emplace_back(std::move(key), std::move(choice));
    return *this;
}

Problem& Problem::invalid_when(std::string flag_response) {
    invalid_flags_.push_back(std::move(flag_response));
    return *this;
}

Problem& Problem::set_equality_tolerance(double t) {
    if (!(t > 0.0 && t < 1.0)) throw Error("optimize: the equality tolerance must be in (0, 1), got " + core::message_number(t));
    equality_tolerance_ = t;
    return *this;
}

const std::vector<LoadCase>& Problem::load_cases() const { return cases_.empty() ? default_case_ : cases_; }

const core::Model& Problem::model_of(std::size_t c) const {
    const LoadCase& lc = load_cases().at(c);
    return lc.model ? *lc.model : *model_;
}

std::vector<std::size_t> Problem::case_indices(const std::vector<std::string>& names) const {
    const auto& cases = load_cases();
    std::vector<std::size_t> out;
    if (names.empty()) {
        for (std::size_t i = 0; i < cases.size(); ++i) out.push_back(i);
        return out;
    }
    std::vector<std::string> known;
    for (const LoadCase& c : cases) known.push_back(c.name);
    for (const std::string& n : names) {
        const auto it = std::find(known.begin(), known.end(), n);
        if (it == known.end()) {
            throw Error("optimize: no load case '" + n + "'" + core::did_you_mean(n, known) + " (load cases: " + join(known) + ")");
        }
        out.push_back(static_cast<std::size_t>(it - known.begin()));
    }
    return out;
}

std::size_t Problem::variable_index(const std::string& name) const {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < variables_.size(); ++i) {
        if (variables_[i].name == name) return i;
        names.push_back(variables_[i].name);
    }
    throw Error("optimize: no variable '" + name + "'" + core::did_you_mean(name, names) + " (variables: " + join(names) + ")");
}

std::vector<std::size_t> Problem::continuous_variables() const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < variables_.size(); ++i)
        if (variables_[i].kind == VariableKind::Continuous) out.push_back(i);
    return out;
}

std::vector<std::size_t> Problem::discrete_variables() const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < variables_.size(); ++i)
        if (variables_[i].kind != VariableKind::Continuous) out.push_back(i);
    return out;
}

bool Problem::log_scaled(std::size_t i) const { return log_.at(i); }

double Problem::to_unit(std::size_t i, double x) const {
    const Variable& v = variables_[i];
    if (log_[i]) return std::log(x / v.lower) / std::log(v.upper / v.lower);
    return (x - v.lower) / (v.upper - v.lower);
}

double Problem::from_unit(std::size_t i, double z) const {
    const Variable& v = variables_[i];
    z = std::clamp(z, 0.0, 1.0);
    // Clamped: rounding must never carry a value past a bound the model checks.
    if (log_[i]) {
        if (z <= 0.0) return v.lower;
        if (z >= 1.0) return v.upper;
        return std::clamp(v.lower * std::pow(v.upper / v.lower, z), v.lower, v.upper);
    }
    return z >= 1.0 ? v.upper : std::clamp(v.lower + z * (v.upper - v.lower), v.lower, v.upper);
}

double Problem::unit_derivative(std::size_t i, double z) const {
    const Variable& v = variables_[i];
    if (log_[i]) return from_unit(i, z) * std::log(v.upper / v.lower);
    return v.upper - v.lower;
}

std::vector<double> Problem::start() const {
    std::vector<double> x(variables_.size(), 0.0);
    for (std::size_t i = 0; i < variables_.size(); ++i) {
        const Variable& v = variables_[i];
        if (v.kind == VariableKind::Categorical) {
            x[i] = v.start ? *v.start : 0.0;
        } else if (v.kind == VariableKind::Integer) {
            x[i] = v.start ? *v.start : std::ceil(v.lower);
        } else if (v.start) {
            x[i] = *v.start;
        } else {
            double base = std::nan("");
            try {
                base = model_->base_value(v.key);
            } catch (const std::exception&) {
            }
            x[i] = std::isfinite(base) && base >= v.lower && base <= v.upper ? base : from_unit(i, 0.5);
        }
    }
    return x;
}

core::ParameterPoint Problem::point(const std::vector<double>& values, std::size_t load_case) const {
    core::ParameterPoint p = fixed_;
    const LoadCase& lc = load_cases().at(load_case);
    p.numbers.insert(p.numbers.end(), lc.settings.numbers.begin(), lc.settings.numbers.end());
    p.choices.insert(p.choices.end(), lc.settings.choices.begin(), lc.settings.choices.end());
    for (std::size_t i = 0; i < variables_.size(); ++i) {
        const Variable& v = variables_[i];
        if (v.kind == VariableKind::Categorical) {
            const Option& o = v.options.at(static_cast<std::size_t>(values[i]));
            p.numbers.insert(p.numbers.end(), o.settings.numbers.begin(), o.settings.numbers.end());
            p.choices.insert(p.choices.end(), o.settings.choices.begin(), o.settings.choices.end());
        } else {
            p.numbers.emplace_back(v.key, values[i]);
        }
    }
    return p;
}

double Problem::constraint_scale(std::size_t i) const {
    const Constraint& c = constraints_.at(i);
    if (c.scale > 0.0) return c.scale;
    return c.limit != 0.0 ? std::abs(c.limit) : 1.0;
}

void Problem::validate() {
    if (variables_.empty())
        throw Error("optimize: the problem '" + name_ +
                    "' has no variables; add at least one (Variable::continuous over a model key, an integer or a categorical choice)");
    if (!objective_) throw Error("optimize: the problem '" + name_ + "' has no objective; set one with set_objective()");

    // Load cases.
    std::set<std::string> case_names;
    for (const LoadCase& c : cases_) {
        if (c.name.empty()) throw Error("optimize: a load case has no name; name each (\"FAR test 1\", \"36 ft/s\")");
        if (!case_names.insert(c.name).second) throw Error("optimize: two load cases are named '" + c.name + "'");
    }
    const auto& cases = load_cases();

    // Keys set by the fixed settings and the load cases: a variable must not set them too.
    std::set<std::string> outside_keys;
    for (const std::string& k : keys_of(fixed_)) outside_keys.insert(k);
    for (const LoadCase& c : cases)
        for (const std::string& k : keys_of(c.settings)) outside_keys.insert(k);

    // Variables.
    std::set<std::string> names, variable_keys;
    for (std::size_t i = 0; i < variables_.size(); ++i) {
        Variable& v = variables_[i];
        if (v.name.empty()) v.name = v.key;
        if (v.name.empty()) throw Error("optimize: variable " + std::to_string(i + 1) + " has neither a name nor a key");
        const std::string who = "variable '" + v.name + "'";
        if (!names.insert(v.name).second) throw Error("optimize: two variables are named '" + v.name + "'");
        std::vector<std::string> keys;
        if (v.kind == VariableKind::Categorical) {
            if (v.options.empty()) throw Error("optimize: " + who + " has no options");
            std::set<std::string> labels;
            for (const Option& o : v.options) {
                if (o.label.empty()) throw Error("optimize: " + who + " has an option without a label");
                if (!labels.insert(o.label).second) throw Error("optimize: " + who + " lists the option '" + o.label + "' twice");
                if (o.settings.numbers.empty() && o.settings.choices.empty())
                    throw Error("optimize: " + who + ", option '" + o.label + "' sets nothing");
                for (std::size_t c = 0; c < cases.size(); ++c) {
                    const std::string user = who + ", option '" + o.label + "'";
                    for (const auto& [key, value] : o.settings.numbers) check_number(model_of(c), key, value, user);
                    for (const auto& [key, choice] : o.settings.choices) check_choice(model_of(c), key, choice, user);
                }
            }
            for (const Option& o : v.options)
                for (const std::string& k : keys_of(o.settings))
                    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
            if (v.start && (*v.start < 0 || *v.start >= static_cast<double>(v.options.size()) || *v.start != std::floor(*v.start)))
                throw Error("optimize: " + who + ": the start of a categorical variable is an option index 0.." +
                            std::to_string(v.options.size() - 1));
        } else {
            if (v.key.empty()) throw Error("optimize: " + who + " sets no model key");
            keys.push_back(v.key);
            if (!std::isfinite(v.lower) || !std::isfinite(v.upper))
                throw Error("optimize: " + who + " needs finite bounds, got [" + core::message_number(v.lower) + ", " +
                            core::message_number(v.upper) + "]");
            if (v.kind == VariableKind::Continuous ? !(v.lower < v.upper) : !(v.lower <= v.upper))
                throw core::ParameterError(v.key, who + ": the lower bound " + core::message_number(v.lower) +
                                                      " must be below the upper bound " + core::message_number(v.upper));
            if (v.kind == VariableKind::Integer && (v.lower != std::floor(v.lower) || v.upper != std::floor(v.upper)))
                throw core::ParameterError(v.key, who + ": an integer variable needs whole-number bounds");
            if (v.scaling == Scaling::Log && !(v.lower > 0.0))
                throw core::ParameterError(v.key, who + ": a log-scaled variable needs a lower bound above 0, got " +
                                                      core::message_number(v.lower));
            for (std::size_t c = 0; c < cases.size(); ++c) {
                check_number(model_of(c), v.key, v.lower, who + " lower bound");
                check_number(model_of(c), v.key, v.upper, who + " upper bound");
            }
            if (v.start && !(*v.start >= v.lower && *v.start <= v.upper))
                throw core::ParameterError(v.key, who + ": the start " + core::message_number(*v.start) + " is outside the bounds [" +
                                                      core::message_number(v.lower) + ", " + core::message_number(v.upper) + "]");
        }
        for (const std::string& k : keys) {
            if (outside_keys.count(k))
                throw core::ParameterError(k, who + " sets this key, which a load case or a fixed setting sets too; set it in one place");
            if (!variable_keys.insert(k).second) throw core::ParameterError(k, who + " sets this key, which another variable sets too");
        }
    }

    // Objective.
    const Objective& o = *objective_;
    const std::vector<std::size_t> objective_cases = case_indices(o.load_cases);
    if (o.of_variable) {
        const std::size_t i = variable_index(o.name);
        if (variables_[i].kind == VariableKind::Categorical)
            throw Error("optimize: the objective is the categorical variable '" + o.name + "'; minimise a number");
    } else {
        for (std::size_t c : objective_cases) require_response(model_of(c), o.name, "the objective");
    }
    if (!(o.scale >= 0.0) || !std::isfinite(o.scale)) throw Error("optimize: the objective's scale must be >= 0 (0: automatic)");

    // Constraints.
    for (std::size_t i = 0; i < constraints_.size(); ++i) {
        Constraint& c = constraints_[i];
        const std::vector<std::size_t> idx = case_indices(c.load_cases);
        if (c.response.empty()) throw Error("optimize: constraint " + std::to_string(i + 1) + " names no response");
        if (c.occupant) {
            const core::InjuryLimits limits = core::injury_limits(*c.occupant);
            require_response(model_of(idx.front()), c.response, "the " + c.criterion + " limit");
            const std::optional<core::ResponseInfo> info = find_response(model_of(idx.front()), c.response);
            const std::string unit = info->unit;
            if (c.criterion == "hic") {
                c.limit = limits.hic;
            } else {
                const double newton = c.criterion == "lumbar" ? limits.lumbar_n : limits.femur_n;
                if (unit.empty())
                    throw Error("optimize: the " + c.criterion + " limit needs the unit of response '" + c.response +
                                "', which the model does not declare");
                c.limit = core::to_unit(newton, unit, core::Dimension::Force);
            }
            if (c.label.empty())
                c.label = (c.response == "hic" ? std::string("HIC") : c.response) + " <= " + core::message_number(c.limit) +
                          (unit.empty() ? "" : " " + unit) + " (" + limits.occupant + ")";
        }
        if (c.label.empty()) c.label = c.response + " " + to_string(c.relation) + " " + core::message_number(c.limit);
        const std::string who = "constraint '" + c.label + "'";
        for (std::size_t k : idx) require_response(model_of(k), c.response, who);
        if (!std::isfinite(c.limit)) throw Error("optimize: " + who + " has a non-finite limit");
        if (!(c.scale >= 0.0) || !std::isfinite(c.scale)) throw Error("optimize: " + who + ": the scale must be >= 0 (0: |limit|)");
    }
    for (const std::string& f : invalid_flags_)
        for (std::size_t k = 0; k < cases.size(); ++k) require_response(model_of(k), f, "invalid_when");

    // The start design of every load case, as the model checks a point (cheap: nothing runs).
    const std::vector<double> x0 = start();
    for (std::size_t k = 0; k < cases.size(); ++k) {
        try {
            model_of(k).check(point(x0, k));
        } catch (const core::ParameterError& e) {
            throw core::ParameterError(e.key(), "load case '" + cases[k].name + "', start design: " + e.problem());
        }
    }
}

}  // namespace crushpad::optimize
