#pragma once
// The US customary units the kinds write their defaults, reports and charts in, as SI factors
// (a value in inches is metres / in): one definition for every kind, brought in with
// `using namespace us_units;` where the short names read better than core's.
#include "core/units.hpp"

namespace crushpad::studies::us_units {

inline constexpr double ft = core::foot_in_metre;
inline constexpr double in = core::inch_in_metre;
inline constexpr double lbf = core::lbf_in_newton;

}  // namespace crushpad::studies::us_units
