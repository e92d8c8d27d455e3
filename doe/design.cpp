#include "doe/design.hpp"

#include <cmath>

#include "core/csv.hpp"
#include "core/error.hpp"

namespace crushpad::doe {

namespace {

// The value of factor `name` among a case's (name, value) pairs; Error naming the case and
// listing the names it has.
template <class V>
const V& factor_value(const std::vector<std::pair<std::string, V>>& list, const std::string& name, int index,
                      const char* what) {
    for (const auto& [n, v] : list)
        if (n == name) return v;
    std::string known;
    for (const auto& [n, v] : list) known += (known.empty() ? "" : ", ") + n;
    throw Error("case " + std::to_string(index) + " has no " + what + " factor '" + name + "' (it has: " + known + ")");
}

}  // namespace

double Case::value(const std::string& name) const { return factor_value(values, name, index, "numeric"); }

const std::string& Case::choice(const std::string& name) const { return factor_value(choices, name, index, "categorical"); }

Case Design::case_at(int row) const {
    Case c;
    c.index = row;
    for (std::size_t j = 0; j < factors.size(); ++j) {
        const Factor& f = factors[j];
        const double u = unit(row, static_cast<Eigen::Index>(j));
        if (f.kind == FactorKind::Categorical)
            c.choices.emplace_back(f.name, f.choices[static_cast<std::size_t>(f.index(u))]);
        else
            c.values.emplace_back(f.name, f.value(u));
    }
    return c;
}

std::vector<Case> Design::cases() const {
    validate_factors(factors);
    if (unit.cols() != static_cast<Eigen::Index>(factors.size()))
        throw Error("design has " + std::to_string(unit.cols()) + " columns for " +
                    std::to_string(factors.size()) + " factors");
    std::vector<Case> out;
    out.reserve(static_cast<std::size_t>(size()));
    for (int i = 0; i < size(); ++i) out.push_back(case_at(i));
    return out;
}

Design concatenate(const Design& a, const Design& b) {
    if (a.factors.size() != b.factors.size())
        throw Error("cannot concatenate designs with different factors");
    for (std::size_t j = 0; j < a.factors.size(); ++j)
        if (a.factors[j].name != b.factors[j].name)
            throw Error("cannot concatenate designs: factor " + std::to_string(j) + " is '" +
                        a.factors[j].name + "' in one and '" + b.factors[j].name + "' in the other");
    Design d{a.factors, Eigen::MatrixXd(a.unit.rows() + b.unit.rows(), a.unit.cols())};
    d.unit << a.unit, b.unit;
    return d;
}

Design design_from_csv(const std::vector<Factor>& factors, const std::filesystem::path& file) {
    validate_factors(factors);
    const core::CsvTable table = core::read_csv(file);
    Design d{factors, Eigen::MatrixXd(static_cast<Eigen::Index>(table.rows()),
                                      static_cast<Eigen::Index>(factors.size()))};
    for (std::size_t j = 0; j < factors.size(); ++j) {
        const auto& column = table.columns[table.column(factors[j].name)];
        for (std::size_t i = 0; i < table.rows(); ++i) {
            const std::string where = file.string() + ": data row " + std::to_string(i + 1) +
                                      ", factor '" + factors[j].name + "': ";
            if (std::isnan(column[i])) throw Error(where + "value is missing");
            try {
                d.unit(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
                    factors[j].unit_of(column[i]);
            } catch (const Error& e) {
                throw Error(where + e.what());
            }
        }
    }
    return d;
}

}  // namespace crushpad::doe

namespace crushpad::doe {

Model bind_model(const core::Model& model, std::vector<std::pair<std::string, std::string>> factor_to_key) {
    return [&model, factor_to_key = std::move(factor_to_key)](const Case& c) {
        core::ParameterPoint point;
        for (const auto& [factor, key] : factor_to_key) {
            bool categorical = false;
            for (const auto& [name, choice] : c.choices)
                if (name == factor) {
                    point.choices.emplace_back(key, choice);
                    categorical = true;
                }
            if (!categorical) point.numbers.emplace_back(key, c.value(factor));
        }
        return model.evaluate(point);
    };
}

}  // namespace crushpad::doe
