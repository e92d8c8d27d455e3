// The named responses of a head-impact run, declared once: the DOE's cases.csv columns, the
// optimizer's objectives and constraints and the study reports read them by these names.
#include <functional>
#include <utility>

#include "core/units.hpp"
#include "fe_head/head_impact.hpp"

namespace crushpad::fe {
namespace {

struct Response {
    core::ResponseInfo info;
    std::function<double(const HeadImpactResult&)> value;
};

const std::vector<Response>& table() {
    static const std::vector<Response> list = {
        {{"hic", "", "HIC, unlimited window, of the CFC-filtered head resultant"}, [](const auto& r) { return r.hic.hic; }},
        {{"hic36", "", "HIC with a 36 ms window"}, [](const auto& r) { return r.hic36.hic; }},
        {{"hic15", "", "HIC with a 15 ms window"}, [](const auto& r) { return r.hic15.hic; }},
        {{"peak_g", "g", "peak head resultant acceleration"}, [](const auto& r) { return r.peak_g; }},
        {{"max_crush_m", "m", "largest head depth below the undeformed face"}, [](const auto& r) { return r.max_crush; }},
        {{"rebound_velocity_m_s", "m/s", "final head velocity along the impact direction, reversed: positive away from the padding (the rebound; a tangential part of an oblique strike counts only as far as it lies along the impact direction)"},
         [](const auto& r) { return r.rebound_velocity; }},
        {{"velocity_change_m_s", "m/s", "head velocity change"}, [](const auto& r) { return r.velocity_change; }},
        {{"permanent_set_m", "m", "permanent depth of the face at the impact point"},
         [](const auto& r) { return r.permanent_set; }},
        {{"peak_force_n", "N", "peak contact force on the head"}, [](const auto& r) { return r.contact_force.max(); }},
        {{"peak_force_lbf", "lbf", "peak contact force on the head"},
         [](const auto& r) { return r.contact_force.max() / core::lbf_in_newton; }},
        {{"bottomed_out", "", "1 when the head crushed 90% or more of the padding, else 0", true},
         [](const auto& r) { return r.bottomed_out ? 1.0 : 0.0; }},
        {{"energy_error", "", "largest energy-balance error, fraction"}, [](const auto& r) { return r.max_energy_error; }},
        {{"hourglass_share", "", "hourglass over internal energy at the end, fraction"},
         [](const auto& r) { return r.hourglass_share; }},
        {{"added_mass_kg", "kg", "mass added by mass scaling"}, [](const auto& r) { return r.added_mass; }},
        {{"cycles", "", "solver cycles"}, [](const auto& r) { return static_cast<double>(r.cycles); }},
        {{"fe_wall_time_s", "s", "wall time of the FE run"}, [](const auto& r) { return r.wall_time; }},
    };
    return list;
}

}  // namespace

const std::vector<core::ResponseInfo>& head_impact_responses() {
    static const std::vector<core::ResponseInfo> infos = [] {
        std::vector<core::ResponseInfo> out;
        for (const Response& r : table()) out.push_back(r.info);
        return out;
    }();
    return infos;
}

std::map<std::string, double> HeadImpactResult::responses() const {
    std::map<std::string, double> out;
    for (const Response& r : table()) out[r.info.name] = r.value(*this);
    return out;
}

std::vector<core::TimeSeries> head_impact_case_histories(const HeadImpactResult& result) {
    return {result.head_a, result.contact_force, result.crush};
}

}  // namespace crushpad::fe
