#include "fe_head/head_impact_model.hpp"

#include "fe_head/head_impact_parameters.hpp"

namespace crushpad::fe {

HeadImpactModel::HeadImpactModel(HeadImpactSpec base, std::string label)
    : TableModel("head_impact", head_impact_parameters(), std::move(base), std::move(label)) {
    validate(this->base());
}

std::vector<core::ResponseInfo> HeadImpactModel::responses() const { return head_impact_responses(); }

HeadImpactSpec HeadImpactModel::make_spec(HeadImpactSpec spec) const {
    validate(spec);
    return spec;
}

HeadImpactResult HeadImpactModel::run(const core::ParameterPoint& point) const {
    return run_validated_head_impact(spec_at(point));
}

core::ModelOutput HeadImpactModel::evaluate(const core::ParameterPoint& point) const { return model_output(run(point)); }

core::ModelOutput model_output(const HeadImpactResult& result) {
    core::ModelOutput out;
    out.scalars = result.responses();
    out.histories = head_impact_case_histories(result);
    out.warnings = result.warnings;
    out.quality = result.quality;
    return out;
}

}  // namespace crushpad::fe
