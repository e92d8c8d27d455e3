#include "doe/polynomial_basis.hpp"

#include <algorithm>
#include <numeric>
#include <optional>

#include "core/enum_names.hpp"
#include "core/error.hpp"

namespace crushpad::doe {

namespace {
constexpr core::EnumName<PolynomialOrder> order_names[] = {{PolynomialOrder::Linear, "linear"},
                                                           {PolynomialOrder::Interaction, "interaction"},
                                                           {PolynomialOrder::Quadratic, "quadratic"},
                                                           {PolynomialOrder::Cubic, "cubic"}};
}  // namespace

PolynomialOrder polynomial_order(const std::string& name) {
    if (const std::optional<PolynomialOrder> order = core::enum_value(order_names, name)) return *order;
    throw Error("polynomial order '" + name +
                "' is unknown; use linear, interaction, quadratic or cubic");
}

std::string to_string(PolynomialOrder order) { return std::string(core::enum_name(order_names, order, "")); }

namespace {
// All exponent vectors of total degree exactly `degree`, in graded lexicographic order.
void monomials(int d, int degree, int var, std::vector<int>& current,
               std::vector<std::vector<int>>& out) {
    if (var == d - 1) {
        current[static_cast<std::size_t>(var)] = degree;
        out.push_back(current);
        current[static_cast<std::size_t>(var)] = 0;
        return;
    }
    for (int e = degree; e >= 0; --e) {
        current[static_cast<std::size_t>(var)] = e;
        monomials(d, degree - e, var + 1, current, out);
    }
    current[static_cast<std::size_t>(var)] = 0;
}
}  // namespace

PolynomialBasis::PolynomialBasis(int d, PolynomialOrder order) {
    if (d < 1) throw Error("a polynomial needs at least one variable");
    const int max_degree = order == PolynomialOrder::Linear      ? 1
                           : order == PolynomialOrder::Cubic     ? 3
                                                                 : 2;
    std::vector<int> current(static_cast<std::size_t>(d), 0);
    for (int degree = 0; degree <= max_degree; ++degree) {
        std::vector<std::vector<int>> level;
        monomials(d, degree, 0, current, level);
        for (auto& t : level) {
            const bool squares = std::any_of(t.begin(), t.end(), [](int e) { return e > 1; });
            if (order == PolynomialOrder::Interaction && squares) continue;
            terms.push_back(std::move(t));
        }
    }
}

Eigen::RowVectorXd PolynomialBasis::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x) const {
    Eigen::RowVectorXd row(size());
    for (int k = 0; k < size(); ++k) {
        double v = 1.0;
        const auto& t = terms[static_cast<std::size_t>(k)];
        for (std::size_t i = 0; i < t.size(); ++i)
            for (int e = 0; e < t[i]; ++e) v *= x(static_cast<Eigen::Index>(i));
        row(k) = v;
    }
    return row;
}

Eigen::MatrixXd PolynomialBasis::derivatives(const Eigen::Ref<const Eigen::VectorXd>& x) const {
    const int d = variables();
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(size(), d);
    for (int k = 0; k < size(); ++k) {
        const auto& t = terms[static_cast<std::size_t>(k)];
        for (int j = 0; j < d; ++j) {
            if (t[static_cast<std::size_t>(j)] == 0) continue;
            double v = t[static_cast<std::size_t>(j)];
            for (int i = 0; i < d; ++i) {
                const int e = t[static_cast<std::size_t>(i)] - (i == j ? 1 : 0);
                for (int r = 0; r < e; ++r) v *= x(i);
            }
            D(k, j) = v;
        }
    }
    return D;
}

Eigen::MatrixXd PolynomialBasis::model_matrix(const Eigen::MatrixXd& X) const {
    if (X.cols() != variables())
        throw Error("model matrix: points have " + std::to_string(X.cols()) +
                    " coordinates, the polynomial has " + std::to_string(variables()) +
                    " variables");
    Eigen::MatrixXd F(X.rows(), size());
    for (Eigen::Index i = 0; i < X.rows(); ++i) F.row(i) = evaluate(X.row(i).transpose());
    return F;
}

}  // namespace crushpad::doe
