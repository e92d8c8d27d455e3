#pragma once
// Design checks of the structures kinds (seat_structure, pendulum_rig): each a value against a
// limit in reporting units (in, MPa, g), in the shape every kind writes to summary.json
// ({criterion, value, unit, limit, margin, pass}, as head_impact and sled write their injury
// checks), with the words of a failed check naming the criterion and by how much it fails.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/criteria.hpp"
#include "core/quality.hpp"

namespace crushpad::studies {

/// A check of value <= limit (both in `unit`); margin 1 - value / limit.
core::CriterionCheck limit_check(std::string criterion, double value, double limit, std::string unit);

/// "shock stroke 8.81 in > 8 in (10.1% over)" for each failed check, joined by ", " ("" when none).
std::string failed_limits_text(const std::vector<core::CriterionCheck>& checks);

/// The console line of a verdict: "PASS", "FAIL: <failed checks>", "INVALID: <reasons>".
std::string limits_verdict_line(const std::vector<core::CriterionCheck>& checks, const core::Quality& quality);

/// [{criterion, value, unit, limit, margin, pass}] with `run` added to each when not empty.
nlohmann::json limit_checks_json(const std::vector<core::CriterionCheck>& checks, const std::string& run = "");

}  // namespace crushpad::studies
