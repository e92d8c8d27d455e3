#pragma once
// The sled test as a core::Model: a base SledSetup (a study's, or one built in code) whose inputs a
// point sets by key, in SI: the setup's keys (sled_parameters(): pulse.peak, seat.cushion_thickness,
// bulkhead.distance, restraint.kind, seat.cushion...) and every named model parameter of the
// occupant ("lumbar.axial_stiffness", "seat_pan.stiffness_scale", "lap_belt.slack": the list of
// parameter_set() for the base's seat and restraint). Out: the responses of sled_responses() and
// every channel of SledResult as a history.
//
// Derivatives: exact, with respect to any named model parameter, from the occupant's templated
// dynamics run with ceres::Jet (forward mode, four parameters per run), then through the same
// (linear) filters and unit conversions; a peak's derivative is the channel's at the peak sample,
// HIC's the one of its window held fixed (HIC is a maximum over windows).
#include <string>
#include <vector>

#include "core/table_model.hpp"
#include "occupant/sled.hpp"
#include "occupant/sled_setup.hpp"

namespace crushpad::occupant {

class SledModel : public core::TableModel<SledSetup, SledSpec> {
public:
    /// `base` must make a valid spec (core::ParameterError otherwise); `label` names it in messages.
    SledModel(SledSetup base, std::string label);

    // The table's keys and, after them, the named model parameters of the base.
    std::vector<std::pair<std::string, core::ParameterInfo>> parameters() const override;
    core::ParameterInfo parameter(const std::string& key) const override;
    double base_value(const std::string& key) const override;
    /// The base setup with the point's values set (each checked where it is set): a named model
    /// parameter goes into the setup's parameters.
    SledSetup input_at(const core::ParameterPoint& point) const override;

    std::vector<core::ResponseInfo> responses() const override;
    core::ModelOutput evaluate(const core::ParameterPoint& point) const override;
    std::vector<std::string> differentiable_parameters() const override;
    core::ModelOutput evaluate_with_derivatives(const core::ParameterPoint& point,
                                                const std::vector<std::string>& wrt) const override;

    /// The full result at a point.
    SledResult run(const core::ParameterPoint& point) const;

private:
    /// sled_spec(setup): the spec checks the whole setup.
    SledSpec make_spec(SledSetup setup) const override;
    ParameterSet named_;  ///< the named model parameters of the base (values with its overrides)
};

/// The model output of a finished sled run: its responses and every channel.
core::ModelOutput model_output(const SledResult& result);

/// The run of a spec with exact derivatives of its responses and channels with respect to the
/// named model parameters `wrt` (each in parameter_set(spec)); ParameterError for another name.
core::ModelOutput sled_with_derivatives(const SledSpec& spec, const std::vector<std::string>& wrt);

}  // namespace crushpad::occupant
