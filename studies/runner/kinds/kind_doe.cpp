// Study kind `doe`: a design of experiments over any numeric inputs of a model study (any kind
// that is a core::Model: a head_impact study's E, yield stress, thickness, velocity; a sled study's
// cushion stiffness, joint damping, pulse peak...), run in parallel and resumably into cases.csv
// (doe::run_sweep), response surfaces fitted to the chosen responses with their error measures,
// fitted to the valid cases only, each surface's minimum inside the region where cases are valid,
// confirmed and refined by confirm-and-refit rounds (doe_refine.cpp), and a mesh check (the
// reported minimum rerun with the element size changed). The inputs are in doe_inputs.cpp, the
// report in doe_report.cpp.
#include <algorithm>
#include <cmath>

#include "doe/progress.hpp"
#include "doe/select.hpp"
#include "doe/valid_region.hpp"
#include "studies/runner/kinds/doe_steps.hpp"
#include "studies/runner/kinds/kinds.hpp"
#include "studies/runner/results/summary.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies {

doe::SweepOptions sweep_options(const std::filesystem::path& directory, std::vector<std::string> responses, int threads,
                                bool retry_failed) {
    doe::SweepOptions opt;
    opt.directory = directory;
    opt.responses = std::move(responses);
    opt.threads = threads;
    opt.retry_failed = retry_failed;
    opt.progress = doe::progress_printer(stderr);
    return opt;
}

doe::SweepOptions sweep_options(const DoeInputs& in, const ResultDir& results) {
    return sweep_options(results.directory(), in.responses, in.threads, in.retry_failed);
}

std::vector<doe::Factor> factors_of(const DoeInputs& in) {
    std::vector<doe::Factor> factors;
    for (const auto& f : in.factors) factors.push_back(f.factor);
    return factors;
}

doe::SweepResult run_cases(const StudyFile& study, const ModelStudy& model, const DoeInputs& in, const doe::Design& design,
                           const ResultDir& results) {
    check_model_fingerprints(results.directory() / "model.fingerprint", {{in.model_file.string(), model.fingerprint}});
    return doe::run_sweep(design, case_model(model, in, study.name), sweep_options(in, results));

}

std::vector<FittedSurface> fit_surfaces(const DoeInputs& in, const std::vector<doe::CaseRecord>& cases,
                                        std::vector<std::string>& problems) {
    const std::vector<doe::Factor> factors = factors_of(in);
    const doe::InputSpace space = doe::input_space(factors, true);
    const ResponseTerms terms{in.log_response};
    std::vector<FittedSurface> fits;
    for (const std::string& response : in.fit_responses) {
        doe::TrainingData data;
        try {
            data = doe::training_data(cases, space, response);
        } catch (const Error& e) {
            problems.push_back(response + ": " + e.what());
            continue;
        }
        if (in.log_response) {
            if ((data.y.array() <= 0.0).any()) {
                problems.push_back(response + ": a value <= 0 cannot be fitted in log10; set surfaces.log_response = false");
                continue;
            }
            data.y = data.y.array().log10().matrix();
            for (Eigen::Index i = 0; i < data.excluded.size(); ++i) data.excluded.y(i) = terms.fitted(data.excluded.y(i));
            data.response = "log10(" + response + ")";
        }
        const doe::ValidRegion region = doe::valid_region(data, in.cliff_distance);
        doe::SurrogateOptimumOptions search;
        if (region.constrained()) search.feasible = [&region](const Eigen::VectorXd& x) { return region.contains(x); };
        for (const std::string& name : in.models) {
            FittedSurface f;
            f.response = response;
            f.model = name;
            try {
                const doe::SurrogateSpec spec = surrogate_spec(name, in.kriging_nugget);
                f.surrogate = doe::fit_surrogate(data, spec);
                f.cv = doe::cross_validate(data, spec, in.folds, 1);
                f.optimum = doe::optimize_surrogate(*f.surrogate, search);
                f.predicted = terms.back(f.optimum.value);
                fits.push_back(std::move(f));
            } catch (const Error& e) {
                problems.push_back(response + ", " + name + ": " + e.what());
            }
        }
    }
    return fits;
}

std::optional<MeshCheck> check_mesh(const StudyFile& study, const ModelStudy& model, const DoeInputs& in, const DoeRun& run,
                                    const ResultDir& results) {
    const std::vector<doe::Factor> factors = factors_of(in);
    const doe::InputSpace space = doe::input_space(factors, true);
    std::optional<MeshCheck> mesh;
    if (!in.mesh_keys.empty()) {
        MeshCheck m;
        for (const ModelKey& key : in.mesh_keys) {
            const double value = model.model->base_value(key.path);
            m.base.emplace_back(key.path, value);
            m.changed.emplace_back(key.path, value * in.mesh_factor);
        }
        // At the reported minimum: the mesh must resolve the design that is reported, not the
        // middle of the box.
        const FittedSurface* best = nullptr;
        if (!in.fit_responses.empty()) best = best_confirmed(run.fits, in.fit_responses.front());
        if (best) {
            m.at = best->optimum.x;
            m.where = "the best confirmed minimum of " + best->response + " (" + best->surrogate->name() + ")";
        } else if (!run.fits.empty()) {
            m.at = run.fits.front().optimum.x;
            m.where = "the predicted (not confirmed) minimum of " + run.fits.front().response + " (" +
                      run.fits.front().surrogate->name() + ")";
        } else {
            m.at = doe::centre(space);
            m.where = "the centre of the box (no surface was fitted)";
        }
        doe::Design point;
        point.factors = factors;
        point.factors.push_back(doe::Factor::categorical("mesh", {"model", "changed"}));
        point.unit.resize(2, static_cast<Eigen::Index>(point.factors.size()));
        for (std::size_t j = 0; j < factors.size(); ++j)
            point.unit.col(static_cast<Eigen::Index>(j))
                .setConstant(factors[j].unit_of(std::clamp(m.at(static_cast<Eigen::Index>(j)), factors[j].lo, factors[j].hi)));
        point.unit(0, static_cast<Eigen::Index>(factors.size())) = 0.25;
        point.unit(1, static_cast<Eigen::Index>(factors.size())) = 0.75;
        const doe::Model base_model = case_model(model, in, study.name + " mesh check");
        const doe::Model changed_model = case_model(model, in, study.name + " mesh check", m.changed);
        // One case at a time: the refined one is the long one, and alone it runs its element
        // loops on every core.
        doe::SweepOptions mo = sweep_options(in, results);
        mo.directory = results.directory() / "mesh_check";
        mo.progress = nullptr;
        mo.threads = 1;
        const doe::SweepResult mr = doe::run_sweep(
            point, [&](const doe::Case& cs) { return cs.choice("mesh") == "model" ? base_model(cs) : changed_model(cs); }, mo);
        for (int i = 0; i < 2; ++i) {
            const doe::CaseRecord& rec = mr.cases[static_cast<std::size_t>(i)];
            if (rec.status != doe::CaseStatus::Ok) {
                m.error += rec.error;
                continue;
            }
            (i == 0 ? m.on_base : m.on_changed) = rec.responses.scalars;
            (i == 0 ? m.base_quality : m.changed_quality) = rec.responses.quality;
        }
        if (m.error.empty() && !in.fit_responses.empty()) {
            m.response = in.fit_responses.front();
            m.tolerance = in.mesh_tolerance;
            const double a = m.on_base.at(m.response), b = m.on_changed.at(m.response);
            m.change = a != 0.0 ? (b - a) / std::abs(a) : (b == 0.0 ? 0.0 : INFINITY);
            m.converged = m.base_quality.valid && m.changed_quality.valid && std::abs(m.change) <= in.mesh_tolerance;
        }
        mesh = m;
    }
    return mesh;
}

namespace {

StudyOutcome run_doe(const StudyFile& study, ResultDir& results, const Progress& progress) {
    const ModelStudy model = load_model(study);
    const DoeInputs in = doe_inputs(study, model);
    const doe::Design design = make_checked_design(study, in);
    DoeRun run;
    run.study = &study;
    run.model = &model;
    run.inputs = &in;
    progress(0.0, "running " + std::to_string(design.size()) + " cases");
    run.sweep = run_cases(study, model, in, design, results);
    progress(0.75, "fitting surfaces");
    run.fits = fit_surfaces(in, run.sweep.cases, run.fit_problems);
    progress(0.8, "confirming runs at the minima");
    confirm_and_refit(study, model, in, run, results);
    progress(0.85, "mesh check");
    run.mesh = check_mesh(study, model, in, run, results);
    progress(0.9, "writing charts and the report");
    write_doe_charts(run, results);
    results.write_text("report.md", doe_report(run));
    write_summary(study, results, doe_summary_body(run));
    progress(1.0, "done");
    StudyOutcome outcome;
    outcome.lines = doe_console_lines(run);
    return outcome;
}

}  // namespace

StudyKind doe_kind() {
    return {"doe",
            "A design of experiments over numeric inputs of a model study (head_impact: E, yield stress, thickness, "
            "velocity...; sled: cushion, restraint, pulse and joint parameters), run in parallel and resumably into cases.csv "
            "(with each run's quality); response surfaces (polynomial, RBF, kriging, optionally with a fitted nugget) of the "
            "valid cases only, with cross-validated errors refitted in every fold; each surface's minimum searched where "
            "the cases are valid, confirmed by runs and refitted until a run agrees or the confirm budget is spent; a mesh "
            "check at the reported minimum. Writes cases.csv, histories/, confirm/, <response>_<surface>_contour/_surface/"
            "_cv .svg/.png, summary.json and report.md, leading with the best confirmed value.",
            doe_schema(),
            [](const StudyFile& study) {
                const ModelStudy model = load_model(study);
                make_checked_design(study, doe_inputs(study, model));
            },
            run_doe,
            nullptr};
}

}  // namespace crushpad::studies
