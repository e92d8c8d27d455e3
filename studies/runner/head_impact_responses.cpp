#include "studies/runner/head_impact_responses.hpp"

#include <functional>
#include <utility>

#include "core/units.hpp"

namespace crushpad::studies {
namespace {

struct Response {
    const char* name;
    const char* doc;
    std::function<double(const fe::HeadImpactResult&)> value;
};

const std::vector<Response>& responses() {
    static const std::vector<Response> list = {
        {"hic", "HIC, unlimited window, of the CFC-filtered head resultant", [](const auto& r) { return r.hic.hic; }},
        {"hic36", "HIC with a 36 ms window", [](const auto& r) { return r.hic36.hic; }},
        {"hic15", "HIC with a 15 ms window", [](const auto& r) { return r.hic15.hic; }},
        {"peak_g", "peak head resultant acceleration, g", [](const auto& r) { return r.peak_g; }},
        {"max_crush_m", "largest head depth below the undeformed face, m", [](const auto& r) { return r.max_crush; }},
        {"rebound_velocity_m_s", "final head velocity away from the padding, m/s",
         [](const auto& r) { return r.rebound_velocity; }},
        {"velocity_change_m_s", "head velocity change, m/s", [](const auto& r) { return r.velocity_change; }},
        {"permanent_set_m", "permanent depth of the face at the impact point, m",
         [](const auto& r) { return r.permanent_set; }},
        {"peak_force_n", "peak contact force on the head, N", [](const auto& r) { return r.contact_force.max(); }},
        {"peak_force_lbf", "peak contact force on the head, lbf",
         [](const auto& r) { return r.contact_force.max() / core::lbf_in_newton; }},
        {"bottomed_out", "1 when the head crushed 90% or more of the padding, else 0",
         [](const auto& r) {
             for (const auto& w : r.warnings)
                 if (w.find("bottoms out") != std::string::npos) return 1.0;
             return 0.0;
         }},
        {"energy_error", "largest energy-balance error, fraction", [](const auto& r) { return r.max_energy_error; }},
        {"hourglass_share", "hourglass over internal energy at the end, fraction",
         [](const auto& r) { return r.hourglass_share; }},
        {"added_mass_kg", "mass added by mass scaling, kg", [](const auto& r) { return r.added_mass; }},
        {"cycles", "solver cycles", [](const auto& r) { return static_cast<double>(r.cycles); }},
        {"fe_wall_time_s", "wall time of the FE run, s", [](const auto& r) { return r.wall_time; }},
    };
    return list;
}

}  // namespace

const std::vector<std::string>& head_impact_response_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& r : responses()) n.emplace_back(r.name);
        return n;
    }();
    return names;
}

std::string head_impact_response_docs() {
    std::string out;
    for (const auto& r : responses()) out += std::string(out.empty() ? "" : "; ") + r.name + " (" + r.doc + ")";
    return out;
}

std::map<std::string, double> head_impact_responses(const fe::HeadImpactResult& result) {
    std::map<std::string, double> out;
    for (const auto& r : responses()) out[r.name] = r.value(result);
    return out;
}

std::vector<core::TimeSeries> head_impact_case_histories(const fe::HeadImpactResult& result) {
    return {result.head_a, result.contact_force, result.crush};
}

}  // namespace crushpad::studies
