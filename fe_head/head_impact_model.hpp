#pragma once
// The head impact as a core::Model: a base spec (a study file's, or one built in code) whose
// numeric and categorical inputs a point sets by key, in SI, through head_impact_parameters();
// the responses of head_impact_responses() and the histories head_a, contact_force and crush out.
//
//   HeadImpactModel model(spec, "padding.toml");
//   core::ModelOutput out = model.evaluate({{{"padding.layers[1].E", 2e6}}, {}});
#include <string>

#include "core/table_model.hpp"
#include "fe_head/head_impact.hpp"

namespace crushpad::fe {

class HeadImpactModel : public core::TableModel<HeadImpactSpec> {
public:
    /// `base` must pass validate() (ParameterError otherwise); `label` names it in messages.
    HeadImpactModel(HeadImpactSpec base, std::string label);

    std::vector<core::ResponseInfo> responses() const override;
    core::ModelOutput evaluate(const core::ParameterPoint& point) const override;

    /// The full result at a point (for reports that need more than the responses).
    HeadImpactResult run(const core::ParameterPoint& point) const;

private:
    /// The spec, validate()d: spec_at(point) is the base spec with the point's values set, validated.
    HeadImpactSpec make_spec(HeadImpactSpec spec) const override;
};

/// The model output of a finished run: its responses, case histories and warnings.
core::ModelOutput model_output(const HeadImpactResult& result);

}  // namespace crushpad::fe
