#pragma once
// A sampled signal with a name and a unit: the currency between simulators, filters, criteria,
// files and charts. Samples may be uniform or not; operations that need uniform sampling say so.
#include <cstddef>
#include <string>
#include <vector>

namespace crushpad::core {

class TimeSeries {
public:
    std::string name;  ///< channel name, e.g. "head_ax"
    std::string unit;  ///< unit of the values, e.g. "g", "m/s^2", "N"
    std::vector<double> t;  ///< sample times, s, strictly increasing
    std::vector<double> y;  ///< values, same length as t

    TimeSeries() = default;
    /// Non-uniform samples; throws Error when lengths differ or times do not increase.
    TimeSeries(std::string name, std::string unit, std::vector<double> t, std::vector<double> y);
    /// Uniform samples y[i] at t0 + i*dt; throws Error when dt <= 0.
    static TimeSeries uniform(std::string name, std::string unit, double t0, double dt,
                              std::vector<double> y);

    std::size_t size() const { return y.size(); }
    bool empty() const { return y.empty(); }
    /// True when all steps equal the first within rel_tol.
    bool is_uniform(double rel_tol = 1e-6) const;
    /// The sample interval; throws Error when not uniform.
    double dt() const;
    /// Linear interpolation at time; clamps outside the record.
    double at(double time) const;

    /// Linear-interpolated copy on a uniform grid of step dt over the same span.
    TimeSeries resampled(double dt) const;
    /// Cumulative trapezoidal integral, starting at initial (unit given by the caller).
    TimeSeries integrated(std::string unit, double initial = 0.0) const;
    /// Derivative by central differences (one-sided at the ends).
    TimeSeries differentiated(std::string unit) const;
    /// Samples with t0 <= t <= t1.
    TimeSeries cropped(double t0, double t1) const;
    /// Values multiplied by factor, with a new unit.
    TimeSeries scaled(double factor, std::string unit) const;
    /// Largest |y|; max() and min() the extreme values. NaN samples (missing values) are skipped;
    /// all three throw Error for an empty series.
    double peak_abs() const;
    double max() const;
    double min() const;
};

/// The input check of a criterion computed on a channel: Error "<who>: channel '<name>' needs at
/// least 2 samples with one time each" unless it has two samples or more and a time for each.
void require_channel_samples(const TimeSeries& channel, const std::string& who);

/// sqrt(x^2 + y^2 + z^2) sample by sample; the three must share their time base and unit (Error
/// otherwise). The result takes the unit of the components.
TimeSeries resultant(const TimeSeries& x, const TimeSeries& y, const TimeSeries& z,
                     std::string name = "resultant");
/// Resultant of any number of components on one time base.
TimeSeries resultant(const std::vector<TimeSeries>& components, std::string name = "resultant");

}  // namespace crushpad::core
