#include "core/quality.hpp"

#include <cmath>
#include <cstdio>

#include "core/enum_names.hpp"

namespace crushpad::core {

void Quality::invalidate(std::string reason) {
    valid = false;
    reasons.push_back(std::move(reason));
}

std::string Quality::text() const {
    if (valid) return "valid";
    std::string out = "invalid: ";
    for (std::size_t i = 0; i < reasons.size(); ++i) out += (i ? "; " : "") + reasons[i];
    return out;
}

namespace {
constexpr EnumName<Verdict> verdict_names[] = {{Verdict::Pass, "PASS"}, {Verdict::Fail, "FAIL"}, {Verdict::Invalid, "INVALID"}};
}  // namespace

std::string to_string(Verdict v) { return std::string(enum_name(verdict_names, v)); }

Verdict verdict(const std::vector<CriterionCheck>& checks, const Quality& quality) {
    if (!quality.valid) return Verdict::Invalid;
    return all_pass(checks) ? Verdict::Pass : Verdict::Fail;
}

std::string failed_checks_text(const std::vector<CriterionCheck>& checks) {
    std::string out;
    char buf[160];
    for (const CriterionCheck& c : checks) {
        if (c.pass) continue;
        const std::string unit = c.unit.empty() ? "" : " " + c.unit;
        std::snprintf(buf, sizeof buf, "%s %.0f%s > %.0f%s", c.criterion.c_str(), c.value, unit.c_str(), c.limit, unit.c_str());
        out += (out.empty() ? "" : ", ") + std::string(buf);
    }
    return out;
}

std::string verdict_line(const std::vector<CriterionCheck>& checks, const Quality& quality) {
    const Verdict v = verdict(checks, quality);
    if (v == Verdict::Invalid) return "INVALID: " + quality.text().substr(9);
    if (v == Verdict::Fail) return "FAIL: " + failed_checks_text(checks);
    return "PASS";
}

}  // namespace crushpad::core
