#include "studies/runner/kinds/limit_checks.hpp"

#include <cmath>

#include "studies/runner/results/summary.hpp"

namespace crushpad::studies {

core::CriterionCheck limit_check(std::string criterion, double value, double limit, std::string unit) {
    core::CriterionCheck c;
    c.criterion = std::move(criterion);
    c.value = value;
    c.limit = limit;
    c.unit = std::move(unit);
    c.pass = value <= limit;
    c.margin = 1.0 - value / limit;
    return c;
}

std::string failed_limits_text(const std::vector<core::CriterionCheck>& checks) {
    std::string out;
    for (const core::CriterionCheck& c : checks) {
        if (c.pass) continue;
        const std::string unit = c.unit.empty() ? "" : " " + c.unit;
        // Three figures, but whole numbers from 100 up (2717 lbf, not 2.72e+03 lbf).
        auto number = [](double x) { return std::abs(x) >= 100.0 ? fmt("%.0f", x) : fmt("%.3g", x); };
        out += (out.empty() ? "" : ", ") + c.criterion + " " + number(c.value) + unit + " > " + number(c.limit) + unit + " (" +
               fmt("%.1f", -100.0 * c.margin) + "% over)";
    }
    return out;
}

std::string limits_verdict_line(const std::vector<core::CriterionCheck>& checks, const core::Quality& quality) {
    const core::Verdict v = core::verdict(checks, quality);
    if (v == core::Verdict::Invalid) return "INVALID: " + quality.text().substr(9);
    if (v == core::Verdict::Fail) return "FAIL: " + failed_limits_text(checks);
    return "PASS";
}

nlohmann::json limit_checks_json(const std::vector<core::CriterionCheck>& checks, const std::string& run) {
    nlohmann::json out = nlohmann::json::array();
    for (const core::CriterionCheck& c : checks) {
        nlohmann::json j = {{"criterion", c.criterion}, {"value", c.value}, {"unit", c.unit},
                            {"limit", c.limit},         {"margin", c.margin}, {"pass", c.pass}};
        if (!run.empty()) j["run"] = run;
        out.push_back(j);
    }
    return out;
}

}  // namespace crushpad::studies
