#include "doe/plots.hpp"

#include <cstdio>

#include "core/error.hpp"
#include "doe/select.hpp"

namespace crushpad::doe {

namespace {
std::string label(const InputVariable& v) { return v.unit.empty() ? v.name : v.name + " (" + v.unit + ")"; }
std::string with_unit(const std::string& name, const std::string& unit) {
    return unit.empty() ? name : name + " (" + unit + ")";
}
}  // namespace

core::ContourChart contour_chart(const Surrogate& surrogate, int ix, int iy, const ContourOptions& options) {
    const InputSpace& space = surrogate.space();
    const Eigen::VectorXd fixed = options.fixed.size() == 0 ? centre(space) : options.fixed;
    const SurfaceGrid grid = evaluate_grid(surrogate, ix, iy, options.nx, options.ny, fixed);
    core::ContourChart chart;
    const auto& vx = space.variables[static_cast<std::size_t>(ix)];
    const auto& vy = space.variables[static_cast<std::size_t>(iy)];
    const std::string& response = surrogate.data().response;
    chart.title = options.title.empty() ? response + ": " + surrogate.name() : options.title;
    chart.x_label = label(vx);
    chart.y_label = label(vy);
    chart.z_label = options.response_label.empty() ? response : options.response_label;
    chart.x = grid.x;
    chart.y = grid.y;
    chart.z = grid.z;
    chart.levels = options.levels;
    chart.log_x = vx.log;
    chart.log_y = vy.log;
    core::Series points;
    points.label = "design points";
    points.style = core::LineStyle::Points;
    for (Eigen::Index i = 0; i < surrogate.data().x.rows(); ++i) {
        points.x.push_back(surrogate.data().x(i, ix));
        points.y.push_back(surrogate.data().x(i, iy));
    }
    chart.points.push_back(points);
    for (const auto& p : options.extra_points) chart.points.push_back(p);
    return chart;
}

void write_contour(const Surrogate& surrogate, int ix, int iy, const std::filesystem::path& file,
                   const ContourOptions& options) {
    core::write_chart(contour_chart(surrogate, ix, iy, options), file);
}

core::SurfaceChart surface_chart(const Surrogate& surrogate, int ix, int iy, const SurfaceOptions& options) {
    const InputSpace& space = surrogate.space();
    const Eigen::VectorXd fixed = options.fixed.size() == 0 ? centre(space) : options.fixed;
    const SurfaceGrid grid = evaluate_grid(surrogate, ix, iy, options.nx, options.ny, fixed);
    core::SurfaceChart chart;
    const auto& vx = space.variables[static_cast<std::size_t>(ix)];
    const auto& vy = space.variables[static_cast<std::size_t>(iy)];
    const TrainingData& data = surrogate.data();
    chart.title = options.title.empty() ? data.response + ": " + surrogate.name() : options.title;
    chart.x_label = label(vx);
    chart.y_label = label(vy);
    chart.z_label = options.response_label.empty() ? data.response : options.response_label;
    chart.x = grid.x;
    chart.y = grid.y;
    chart.z = grid.z;
    chart.log_x = vx.log;
    chart.log_y = vy.log;
    chart.altitude = options.altitude;
    chart.azimuth = options.azimuth;
    core::Points3 points;
    points.label = "design points (computed)";
    points.color = 1;  // red: stands out on the blue-green-yellow surface
    for (Eigen::Index i = 0; i < data.x.rows(); ++i) {
        points.x.push_back(data.x(i, ix));
        points.y.push_back(data.x(i, iy));
        points.z.push_back(data.y(i));
    }
    chart.points.push_back(points);
    for (const auto& p : options.extra_points) chart.points.push_back(p);
    return chart;
}

void write_surface(const Surrogate& surrogate, int ix, int iy, const std::filesystem::path& file,
                   const SurfaceOptions& options) {
    core::write_chart(surface_chart(surrogate, ix, iy, options), file);
}

core::LineChart loo_chart(const Surrogate& surrogate, const std::string& unit) {
    return cross_validation_chart(surrogate, surrogate.cross_validation(), unit);
}

core::LineChart cross_validation_chart(const Surrogate& surrogate, const CrossValidation& cv,
                                       const std::string& unit) {
    if (cv.predicted.size() != surrogate.data().y.size())
        throw Error("cross_validation_chart: " + std::to_string(cv.predicted.size()) + " predictions for " +
                    std::to_string(surrogate.data().y.size()) + " training points of " + surrogate.name());
    const Eigen::VectorXd& y = surrogate.data().y;
    const std::string& response = surrogate.data().response;
    core::LineChart chart;
    chart.title = response + ": " + surrogate.name();
    chart.x_label = "computed " + with_unit(response, unit);
    chart.y_label = "predicted " + with_unit(response, unit) + ", " + cv.method;
    core::Series points;
    char legend[160];
    std::snprintf(legend, sizeof legend, "cases: RMSE %.4g (%.3g%% of range)", cv.rmse,
                  100.0 * cv.relative_rmse);
    points.label = legend;
    points.style = core::LineStyle::Points;
    points.x.assign(y.data(), y.data() + y.size());
    points.y.assign(cv.predicted.data(), cv.predicted.data() + cv.predicted.size());
    const double lo = std::min(y.minCoeff(), cv.predicted.minCoeff());
    const double hi = std::max(y.maxCoeff(), cv.predicted.maxCoeff());
    core::Series diagonal;
    diagonal.label = "predicted = computed";
    diagonal.style = core::LineStyle::Dashed;
    diagonal.x = {lo, hi};
    diagonal.y = {lo, hi};
    chart.series = {points, diagonal};
    const double pad = 0.05 * (hi > lo ? hi - lo : 1.0);
    chart.x_range = chart.y_range = std::make_pair(lo - pad, hi + pad);
    return chart;
}

void write_loo_chart(const Surrogate& surrogate, const std::filesystem::path& file, const std::string& unit) {
    core::write_chart(loo_chart(surrogate, unit), file);
}

}  // namespace crushpad::doe
