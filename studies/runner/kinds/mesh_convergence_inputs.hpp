#pragma once
// The inputs of a `mesh_convergence` study: a model study, the variants run on it (an element
// formulation, a hourglass setting...), the refinement series of one mesh key, the responses
// followed and the tolerance that calls a series converged. Read and checked against the model at
// load time, each error at the study file's line.
#include <filesystem>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "studies/runner/kinds/model_study.hpp"
#include "studies/runner/schema/schema.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies {

struct ConvergenceVariant {
    std::string name;   ///< file-safe, a value of cases.csv's variant column
    std::string label;  ///< for the report and the chart legend
    core::ParameterPoint set;  ///< its keys (numbers in SI, choices)
    std::vector<std::string> set_text;  ///< as written, for the report
};

struct ConvergenceInputs {
    std::filesystem::path model_file;
    ModelKey key;                      ///< the refined key (e.g. padding.element_size)
    std::vector<double> sizes;         ///< SI, coarsest first
    std::vector<ModelKey> scaled_keys; ///< scaled with the size (a mass-scaling step)
    std::vector<ConvergenceVariant> variants;
    std::vector<std::string> responses;  ///< followed; the first leads
    double tolerance = 0.05;
    std::string reference_label;   ///< "" : none
    double reference_value = 0.0;  ///< of the lead response, in its unit
    int threads = 0;
    bool retry_failed = false;

    /// The point of one run: the variant's keys, the refined key and the scaled ones.
    core::ParameterPoint point(const ModelStudy& model, std::size_t variant, std::size_t level) const;
    /// A value of the refined key as a user reads it: a length in mm, anything else in SI.
    std::string value_text(double x) const;
};

Schema mesh_convergence_schema();
/// The inputs, every key and every run's point checked against the model (Error at the key).
ConvergenceInputs mesh_convergence_inputs(const StudyFile& study, const ModelStudy& model);

}  // namespace crushpad::studies
