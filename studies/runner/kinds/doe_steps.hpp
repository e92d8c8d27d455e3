#pragma once
// The steps of a `doe` study, in the order run_doe takes them: the sweep, the surfaces fitted to
// its valid cases, the confirm-and-refit rounds at their minima (inside the region where cases are
// valid), the mesh check at the reported minimum; then the charts, report and summary.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "doe/runner.hpp"
#include "doe/surrogate.hpp"
#include "doe/surrogate_optimum.hpp"
#include "studies/runner/kinds/doe_inputs.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/results/results.hpp"

namespace crushpad::studies {

struct FittedSurface {
    std::string response, model;
    std::unique_ptr<doe::Surrogate> surrogate;
    doe::CrossValidation cv;        ///< every fold refitted (doe::cross_validate), in the fitted terms
    doe::SurrogateOptimum optimum;  ///< inside the valid region
    double predicted = 0.0;         ///< at the optimum, in the response's units
    std::optional<double> confirmed;   ///< the confirming run's value there (none: not run, or failed)
    core::Quality confirmed_quality;   ///< of the confirming run
    std::string confirm_error;         ///< why there is no confirmed value
    bool agrees = false;  ///< the confirming run is valid and within the cross-validated error
    int round = 0;        ///< the confirm round of the run (0: none)
};

/// Where the mesh check ran and the point on the model's mesh and on the changed one.
struct MeshCheck {
    std::string where;     ///< "the best confirmed minimum of hic", "the box centre", ...
    Eigen::VectorXd at;    ///< the factors' values there
    std::vector<std::pair<std::string, double>> base, changed;  ///< key, value
    std::map<std::string, double> on_base, on_changed;
    core::Quality base_quality, changed_quality;
    std::string error;
    /// Relative change of `response` (the first fitted one) from the model's mesh to the changed
    /// one; converged when both runs are valid and it is within mesh_check.tolerance.
    std::string response;
    double change = 0.0;
    double tolerance = 0.1;  ///< mesh_check.tolerance
    bool converged = false;
    /// "" when converged, else why not, for the lead line ("+40.7% on padding.element_size x 0.5 > 10%").
    std::string verdict_text() const;
};

/// Everything a doe study computed, for its report.
struct DoeRun {
    const StudyFile* study = nullptr;
    const ModelStudy* model = nullptr;
    const DoeInputs* inputs = nullptr;
    doe::SweepResult sweep;
    std::vector<FittedSurface> fits;
    std::vector<std::string> fit_problems;
    std::vector<doe::CaseRecord> confirm_cases;  ///< every confirming run, in order (also fitted)
    int confirm_rounds = 0;
    std::optional<MeshCheck> mesh;
};

/// The fitted terms of a response: log10 of it when surfaces.log_response, else itself.
struct ResponseTerms {
    bool log = true;
    double fitted(double y) const;  ///< NaN for y <= 0 in log
    double back(double t) const;
    /// The cross-validated error in the response's own terms: "a factor 1.23" (log) or "123".
    std::string error_text(const doe::CrossValidation& cv) const;
};

/// The best confirmed minimum of a response: the lowest valid confirming run that agrees with its
/// surface, else the lowest valid one (nullptr: none was valid).
const FittedSurface* best_confirmed(const std::vector<FittedSurface>& fits, const std::string& response);

/// The options of a sweep into `directory` (its responses, threads, retries, a progress bar on stderr).
doe::SweepOptions sweep_options(const std::filesystem::path& directory, std::vector<std::string> responses, int threads,
                                bool retry_failed);
/// The options of every sweep of the study (threads, retries, its directory, a progress bar).
doe::SweepOptions sweep_options(const DoeInputs& in, const ResultDir& results);
/// The study's factors.
std::vector<doe::Factor> factors_of(const DoeInputs& in);

/// The sweep: resumable, crash-safe, in parallel over cases; never on cases of another model.
doe::SweepResult run_cases(const StudyFile& study, const ModelStudy& model, const DoeInputs& in, const doe::Design& design,
                           const ResultDir& results);
/// The surfaces of every fitted response on the valid cases, each with its refitted
/// cross-validation and its minimum inside the valid region (a response that cannot be fitted
/// goes to `problems`).
std::vector<FittedSurface> fit_surfaces(const DoeInputs& in, const std::vector<doe::CaseRecord>& cases,
                                        std::vector<std::string>& problems);
/// Confirm and refit (doe_refine.cpp): rounds of confirming runs at the minima of the surfaces not
/// yet confirmed, each round a resumable sweep in confirm/round_<k>/, its runs added to the cases
/// and the surfaces refitted, until each agrees or surfaces.confirm_budget runs are spent.
void confirm_and_refit(const StudyFile& study, const ModelStudy& model, const DoeInputs& in, DoeRun& run,
                       const ResultDir& results);
/// The mesh check in mesh_check/, when the study asks for one: at the best confirmed minimum of
/// the first fitted response (else its predicted minimum, else the box centre).
std::optional<MeshCheck> check_mesh(const StudyFile& study, const ModelStudy& model, const DoeInputs& in, const DoeRun& run,
                                    const ResultDir& results);

/// Contour, 3-D surface and cross-validation charts.
void write_doe_charts(const DoeRun& run, ResultDir& results);
std::string doe_report(const DoeRun& run);
nlohmann::json doe_summary_body(const DoeRun& run);
std::vector<std::string> doe_console_lines(const DoeRun& run);

}  // namespace crushpad::studies
