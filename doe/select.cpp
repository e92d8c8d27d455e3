#include "doe/select.hpp"

#include "core/error.hpp"

namespace crushpad::doe {

SurrogateSpec SurrogateSpec::polynomial(PolynomialOrder order) {
    SurrogateSpec s;
    s.type = Type::Polynomial;
    s.order = order;
    return s;
}

SurrogateSpec SurrogateSpec::radial(RbfKernel kernel) {
    SurrogateSpec s;
    s.type = Type::Rbf;
    s.rbf = kernel;
    return s;
}

SurrogateSpec SurrogateSpec::gaussian_process(KrigingOptions options) {
    SurrogateSpec s;
    s.type = Type::Kriging;
    s.kriging = options;
    return s;
}

std::unique_ptr<Surrogate> fit_surrogate(const TrainingData& data, const SurrogateSpec& spec) {
    switch (spec.type) {
        case SurrogateSpec::Type::Polynomial: return std::make_unique<PolynomialSurface>(data, spec.order);
        case SurrogateSpec::Type::Rbf: return std::make_unique<RbfSurface>(data, spec.rbf);
        case SurrogateSpec::Type::Kriging: return std::make_unique<KrigingSurface>(data, spec.kriging);
    }
    throw Error("unknown surrogate type");
}

std::vector<SurrogateSpec> default_surrogates() {
    KrigingOptions matern;
    matern.kernel = KrigingKernel::Matern52;
    return {SurrogateSpec::polynomial(PolynomialOrder::Linear),
            SurrogateSpec::polynomial(PolynomialOrder::Quadratic),
            SurrogateSpec::polynomial(PolynomialOrder::Cubic),
            SurrogateSpec::radial(RbfKernel::Cubic),
            SurrogateSpec::radial(RbfKernel::ThinPlate),
            SurrogateSpec::gaussian_process(),
            SurrogateSpec::gaussian_process(matern)};
}

SurrogateSelection select_surrogate(const TrainingData& data, const std::vector<SurrogateSpec>& candidates,
                                    const SelectionOptions& options) {
    const bool k_fold = options.folds != 0;
    if (k_fold) assign_folds(static_cast<int>(data.x.rows()), options.folds, options.seed);  // checks folds
    SurrogateSelection selection;
    for (const auto& spec : candidates) {
        try {
            auto fit = fit_surrogate(data, spec);
            CrossValidation score = k_fold ? k_fold_cross_validation(data, spec, options.folds, options.seed)
                                           : fit->cross_validation();
            selection.fitted.push_back(std::move(fit));
            selection.scores.push_back(std::move(score));
        } catch (const Error& e) {
            selection.skipped.emplace_back(e.what());
        }
    }
    if (selection.fitted.empty())
        throw Error("no surrogate could be fitted to '" + data.response +
                    "': " + (selection.skipped.empty() ? std::string("no candidates") : selection.skipped.front()));
    for (std::size_t k = 1; k < selection.fitted.size(); ++k)
        if (selection.scores[k].rmse < selection.scores[selection.best].rmse) selection.best = k;
    return selection;
}

Eigen::VectorXd centre(const InputSpace& space) {
    return space.from_unit(Eigen::VectorXd::Constant(space.size(), 0.5));
}

SurfaceGrid evaluate_grid(const Surrogate& surrogate, int ix, int iy, int nx, int ny,
                          const Eigen::VectorXd& fixed) {
    const InputSpace& space = surrogate.space();
    const int d = space.size();
    if (ix < 0 || ix >= d || iy < 0 || iy >= d || ix == iy)
        throw Error("evaluate_grid: inputs " + std::to_string(ix) + " and " + std::to_string(iy) +
                    " must be two different inputs in 0.." + std::to_string(d - 1));
    if (nx < 2 || ny < 2) throw Error("evaluate_grid: at least 2 x 2 grid points");
    if (fixed.size() != d) throw Error("evaluate_grid: fixed values need " + std::to_string(d) + " entries");
    SurfaceGrid grid;
    Eigen::VectorXd s = space.to_unit(fixed);
    auto axis = [&](int k, int count) {
        std::vector<double> values;
        for (int i = 0; i < count; ++i) {
            Eigen::VectorXd u = s;
            u(k) = static_cast<double>(i) / (count - 1);
            values.push_back(space.from_unit(u)(k));
        }
        return values;
    };
    grid.x = axis(ix, nx);
    grid.y = axis(iy, ny);
    grid.z.resize(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
#pragma omp parallel for schedule(static)
    for (int i = 0; i < nx; ++i) {
        Eigen::VectorXd x = fixed;
        x(ix) = grid.x[static_cast<std::size_t>(i)];
        for (int j = 0; j < ny; ++j) {
            x(iy) = grid.y[static_cast<std::size_t>(j)];
            grid.z[static_cast<std::size_t>(i) * static_cast<std::size_t>(ny) + static_cast<std::size_t>(j)] =
                surrogate.predict(x);
        }
    }
    return grid;
}

}  // namespace crushpad::doe
