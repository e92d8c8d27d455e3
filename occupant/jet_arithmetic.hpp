#pragma once
// Arithmetic written the way ceres::Jet computes it, so that a Jet run's value parts are the
// double run's bit for bit: ceres divides by multiplying with the reciprocal (a / b is
// a * (1 / b), also for a Jet divided by a double), where double division rounds once. Every
// division in code templated on the scalar (the sled model's dynamics, force laws, column) goes
// through quotient(); Eigen's normalized() divides, so unit() replaces it. No ceres header here.
#include <cmath>

#include <Eigen/Core>

namespace crushpad::occupant {

/// The value part of a double (itself) or of a ceres::Jet.
inline double value_of(double x) { return x; }
template <class J>
auto value_of(const J& j) -> decltype(double(j.a)) { return j.a; }

/// a / b as ceres::Jet computes it (a times the reciprocal of b); b may be a double.
template <class S, class D>
S quotient(const S& a, const D& b) { return a * (D(1.0) / b); }

/// v / |v| as quotient() divides (v must not be zero).
template <class T>
Eigen::Matrix<T, 2, 1> unit(const Eigen::Matrix<T, 2, 1>& v) {
    using std::sqrt;
    const T inverse = T(1.0) / sqrt(v.squaredNorm());
    return Eigen::Matrix<T, 2, 1>(v.x() * inverse, v.y() * inverse);
}

}  // namespace crushpad::occupant
