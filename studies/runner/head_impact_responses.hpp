#pragma once
// The scalars of a head-impact run under the names a sweep, a root search or an optimizer asks
// for ("hic", "peak_g", "max_crush_m", ...), SI unless the name says otherwise.
#include <map>
#include <string>
#include <vector>

#include "core/time_series.hpp"
#include "fe_head/head_impact.hpp"

namespace crushpad::studies {

/// Every response name, in documentation order.
const std::vector<std::string>& head_impact_response_names();

/// One line each, for the documentation: "hic: HIC (unlimited window) of the CFC-filtered head
/// resultant".
std::string head_impact_response_docs();

/// The responses of a run, every name of head_impact_response_names().
std::map<std::string, double> head_impact_responses(const fe::HeadImpactResult& result);

/// The histories a sweep keeps per case (head resultant acceleration, contact force, crush).
std::vector<core::TimeSeries> head_impact_case_histories(const fe::HeadImpactResult& result);

}  // namespace crushpad::studies
