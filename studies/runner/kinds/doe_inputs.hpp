#pragma once
// The inputs of a `doe` study: its schema, the factors (each a numeric key of the model study),
// the design, the responses kept and fitted, the mesh check; and the model evaluated for a case.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "doe/design_spec.hpp"
#include "doe/factor.hpp"
#include "doe/model.hpp"
#include "doe/select.hpp"
#include "doe/surrogate.hpp"
#include "studies/runner/kinds/model_study.hpp"
#include "studies/runner/schema/schema.hpp"

namespace crushpad::studies {

struct FactorInput {
    doe::Factor factor;
    ModelKey key;
};

struct DoeInputs {
    std::filesystem::path model_file;
    std::vector<FactorInput> factors;
    doe::DesignSpec design;
    std::vector<std::string> responses;
    std::vector<std::string> fit_responses;
    std::vector<std::string> models;
    bool log_response = true;
    int folds = 0;
    bool kriging_nugget = false;  ///< kriging surfaces fit a nugget (noisy responses)
    bool confirm = true;
    int confirm_budget = 6;       ///< confirming runs in all
    double cliff_distance = 0.1;  ///< least unit distance of a minimum from an invalid case
    double hic_limit = 1000.0;    ///< the model's occupant's HIC limit (1200 for report.occupant = child)
    std::vector<ModelKey> mesh_keys;
    double mesh_factor = 0.5;
    double mesh_tolerance = 0.1;  ///< largest relative change of the lead response on the changed mesh
    int threads = 0;
    bool retry_failed = false;
};

/// The doe kind's keys.
Schema doe_schema();
/// The surfaces a study may name, and the spec of each (`nugget`: a kriging surface fits one).
const std::vector<std::string>& surface_model_names();
doe::SurrogateSpec surrogate_spec(const std::string& name, bool nugget = false);

/// The model study the doe study names (Error located at model.study).
ModelStudy load_model(const StudyFile& study);
/// The study's inputs, each checked against the model (Error located at the key).
DoeInputs doe_inputs(const StudyFile& study, const ModelStudy& model);
/// The design, checked at load time so a bad one writes nothing.
doe::Design make_checked_design(const StudyFile& study, const DoeInputs& in);
/// The model for a case: its factors set, plus `extra` keys (the mesh check); an error names the case.
doe::Model case_model(const ModelStudy& model, const DoeInputs& in, std::string study_name,
                      std::vector<std::pair<std::string, double>> extra = {});
/// "E 1.2e+06 Pa, Sy 2e+04 Pa": a point of the factors in words.
std::string point_text(const std::vector<FactorInput>& factors, const Eigen::VectorXd& x);

}  // namespace crushpad::studies
