#include "studies/runner/kinds/doe_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/criteria.hpp"
#include "studies/runner/results/summary.hpp"

namespace crushpad::studies {

const std::vector<std::string>& surface_model_names() {
    static const std::vector<std::string> names = {"linear",     "interaction",    "quadratic",
                                                   "cubic",      "rbf_cubic",      "rbf_thin_plate",
                                                   "kriging_gaussian", "kriging_matern52"};
    return names;
}

doe::SurrogateSpec surrogate_spec(const std::string& name, bool nugget) {
    using doe::PolynomialOrder;
    if (name == "linear") return doe::SurrogateSpec::polynomial(PolynomialOrder::Linear);
    if (name == "interaction") return doe::SurrogateSpec::polynomial(PolynomialOrder::Interaction);
    if (name == "quadratic") return doe::SurrogateSpec::polynomial(PolynomialOrder::Quadratic);
    if (name == "cubic") return doe::SurrogateSpec::polynomial(PolynomialOrder::Cubic);
    if (name == "rbf_cubic") return doe::SurrogateSpec::radial(doe::RbfKernel::Cubic);
    if (name == "rbf_thin_plate") return doe::SurrogateSpec::radial(doe::RbfKernel::ThinPlate);
    doe::KrigingOptions k;
    k.kernel = name == "kriging_gaussian" ? doe::KrigingKernel::Gaussian : doe::KrigingKernel::Matern52;
    k.estimate_nugget = nugget;
    return doe::SurrogateSpec::gaussian_process(k);
}

Schema doe_schema() {
    Schema s;
    s.string("model.study", "the model: a study file of a model kind (head_impact, sled), relative to this one, that "
                            "every case starts from");
    Schema factor;
    factor.string("name", "the factor's name: a column of cases.csv and an axis of the plots (e.g. E)").file_safe_name();
    factor.string("key",
                  "the model key it sets, as in the model's study file; items of a table array numbered from 1 "
                  "(head_impact: padding.layers[1].E, padding.layers[1].yield_stress, headform.velocity...; sled: "
                  "seat.cushion_stiffness_scale, pulse.peak, a model parameter such as lumbar.axial_stiffness)");
    factor.string("min", "lower bound, with a unit of the key's dimension (\"0.1 MPa\"); a plain number for a "
                         "dimensionless key");
    factor.string("max", "upper bound (above min), likewise");
    factor.string("scale", "linear, or log (the bounds span decades: E, yield stress)").default_text("linear").one_of({"linear", "log"});
    s.tables("factors", std::move(factor), "the inputs varied, one [[factors]] section each").items(1, 12);
    s.string("design.kind", "full_factorial, ccd_face, ccd_circumscribed, ccd_inscribed, box_behnken, lhs, "
                            "maximin_lhs, sobol, d_optimal or csv")
        .default_text("maximin_lhs")
        .one_of(doe::design_kinds());
    s.integer("design.points", "number of cases of lhs, maximin_lhs, sobol, d_optimal").default_value(0).at_least(0).at_most(100000);
    s.numbers("design.levels", "full_factorial levels, one per factor or one for all").default_texts({}).items(0, 12);
    s.integer("design.centre_points", "centre points of ccd_* and box_behnken").default_value(1).at_least(0).at_most(100);
    s.integer("design.seed", "seed of the random designs (same seed, same design)").default_value(1).at_least(0);
    s.string("design.file", "csv: the points, one column per factor named like it, SI values (relative to this study)")
        .default_text("");
    s.strings("responses.names", "the responses stored in cases.csv, among the model's (`crushpad schema` lists them "
                                 "for each model kind); absent: every one")
        .make_optional()
        .items(1, 64);
    s.strings("surfaces.responses", "the responses fitted (each among responses.names)").default_texts({"hic"}).items(0, 16);
    s.strings("surfaces.models", "the surfaces fitted to each: linear, interaction, quadratic, cubic (least squares), "
                                 "rbf_cubic, rbf_thin_plate, kriging_gaussian, kriging_matern52")
        .default_texts({"quadratic", "kriging_matern52"})
        .one_of(surface_model_names())
        .items(1, 8);
    s.boolean("surfaces.log_response",
              "fit log10 of the response (HIC spans decades between over-stiff and bottoming-out padding) and "
              "report predictions back in its units")
        .default_value(true);
    s.integer("surfaces.folds", "cross-validation, every fold refitting the surface's hyperparameters (kriging's theta "
                                "and nugget): 0 leave-one-out (closed form for polynomials and RBFs, n refits for "
                                "kriging), k >= 2 k-fold; a log10 fit's error is reported as a factor on the response")
        .default_value(0)
        .at_least(0)
        .at_most(1000);
    s.boolean("surfaces.kriging_nugget",
              "kriging surfaces fit a nugget (a noise variance, by maximum likelihood with theta) so they smooth "
              "through noisy cases (mesh or solver noise) instead of interpolating every wiggle")
        .default_value(false);
    s.boolean("surfaces.confirm", "run the model at each surface's minimum and refine until it agrees (see "
                                  "surfaces.confirm_budget); the report leads with the best confirmed value")
        .default_value(true);
    s.integer("surfaces.confirm_budget",
              "confirming runs in all: each round runs the model at the minimum of every surface not yet confirmed, "
              "adds the run to the cases and refits, until the run is valid and agrees with its surface within the "
              "surface's cross-validated error, or this many runs are spent")
        .default_value(6)
        .at_least(1)
        .at_most(1000);
    s.number("surfaces.cliff_distance",
             "the minimum is searched where the cases are valid: nearer a valid case than an invalid one (bottomed out, "
             "failed...) and at least this far from every invalid case, in unit coordinates of the factor box (log10 "
             "for log-scaled factors; 0.1 is a tenth of the box) - the distance kept from a bottoming-out cliff")
        .default_value(0.1)
        .at_least(0.0)
        .at_most(1.0);
    s.strings("mesh_check.keys", "model keys of the mesh to change at the reported minimum, e.g. [\"padding.element_size\", "
                                 "\"solver.mass_scaling_time_step\"] (a finer mesh needs a smaller step); empty: no mesh check")
        .default_texts({})
        .items(0, 8);
    s.number("mesh_check.factor", "each key's value at the reported minimum is multiplied by this (0.5 halves the element size)")
        .default_value(0.5)
        .above(0.0)
        .at_most(100.0);
    s.number("mesh_check.tolerance", "largest relative change of the fitted response's confirmed minimum on the changed "
                                     "mesh; beyond it the minimum is reported as not mesh-converged (a value set by the "
                                     "mesh is not a result)")
        .default_value(0.1)
        .above(0.0)
        .at_most(1.0);
    s.integer("run.threads", "cases run at once (OpenMP, each case single-threaded); 0: every core").default_value(0).at_least(0).at_most(1024);
    s.boolean("run.retry_failed", "rerun the cases stored as failed in cases.csv").default_value(false);
    return s;
}

DoeInputs doe_inputs(const StudyFile& study, const ModelStudy& model) {
    const Values& v = study.values;
    const std::filesystem::path here = std::filesystem::path(study.file).parent_path();
    DoeInputs in;
    in.model_file = here / v.string("model.study");
    std::set<std::string> names;
    for (const Values& f : v.tables("factors")) {
        FactorInput fi;
        try {
            fi.key = model.key(f.string("key"));
        } catch (const Error& e) {
            throw f.error("key", e.what());
        }
        const double lo = f.quantity_of("min", fi.key.dimension);
        const double hi = f.quantity_of("max", fi.key.dimension);
        if (!(hi > lo)) throw f.error("max", "must be above min (" + fmt("%g", lo) + " " + std::string(core::si_unit(fi.key.dimension)) + ")");
        const bool log = f.string("scale") == "log";
        if (log && lo <= 0.0) throw f.error("min", "a log-scaled factor needs min > 0");
        const std::string& name = f.string("name");
        if (!names.insert(name).second) throw f.error("name", "\"" + name + "\" names two factors; give each its own name");
        const std::string unit(core::si_unit(fi.key.dimension));
        fi.factor = fi.key.integer ? doe::Factor::integer(name, static_cast<int>(std::lround(lo)), static_cast<int>(std::lround(hi)), unit)
                                   : doe::Factor::continuous(name, lo, hi, unit, log ? doe::Scale::Log : doe::Scale::Linear);
        in.factors.push_back(std::move(fi));
    }
    doe::DesignSpec& d = in.design;
    d.kind = v.string("design.kind");
    d.points = static_cast<int>(v.integer("design.points"));
    for (double l : v.numbers("design.levels")) d.levels.push_back(static_cast<int>(std::lround(l)));
    d.centre_points = static_cast<int>(v.integer("design.centre_points"));
    d.seed = static_cast<std::uint64_t>(v.integer("design.seed"));
    if (!v.string("design.file").empty()) d.file = here / v.string("design.file");
    std::vector<std::string> known;
    for (const core::ResponseInfo& r : model.model->responses()) known.push_back(r.name);
    in.responses = v.has("responses.names") ? v.strings("responses.names") : known;
    for (const std::string& r : in.responses)
        if (std::find(known.begin(), known.end(), r) == known.end()) {
            const std::string near = core::nearest(r, known);
            std::string list;
            for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
            throw v.error("responses.names", "\"" + r + "\" is not a response of the " + model.model->kind() + " model" +
                                                 (near.empty() ? "" : "; did you mean \"" + near + "\"?") + " (valid: " + list + ")");
        }
    in.fit_responses = v.strings("surfaces.responses");
    for (const std::string& r : in.fit_responses)
        if (std::find(in.responses.begin(), in.responses.end(), r) == in.responses.end())
            throw v.error("surfaces.responses", "\"" + r + "\" is not among responses.names; add it there");
    in.models = v.strings("surfaces.models");
    in.log_response = v.boolean("surfaces.log_response");
    in.folds = static_cast<int>(v.integer("surfaces.folds"));
    in.kriging_nugget = v.boolean("surfaces.kriging_nugget");
    in.confirm = v.boolean("surfaces.confirm");
    in.confirm_budget = static_cast<int>(v.integer("surfaces.confirm_budget"));
    in.cliff_distance = v.number("surfaces.cliff_distance");
    const Values& mv = model.study.values;
    const bool child = mv.has("report.occupant") && mv.string("report.occupant") == "child";
    in.hic_limit = core::injury_limits(child ? core::Occupant::Child3yo : core::Occupant::Adult50th).hic;
    in.mesh_factor = v.number("mesh_check.factor");
    in.mesh_tolerance = v.number("mesh_check.tolerance");
    for (const std::string& k : v.strings("mesh_check.keys")) {
        try {
            in.mesh_keys.push_back(model.key(k));
            if (!(model.model->base_value(k) > 0.0))
                throw Error("'" + k + "' is 0 in the model; the mesh check scales a positive value");
        } catch (const Error& e) {
            throw v.error("mesh_check.keys", e.what());
        }
    }
    in.threads = static_cast<int>(v.integer("run.threads"));
    in.retry_failed = v.boolean("run.retry_failed");
    return in;
}

ModelStudy load_model(const StudyFile& study) {
    const std::filesystem::path file = std::filesystem::path(study.file).parent_path() / study.values.string("model.study");
    try {
        return load_model_study(file);
    } catch (const Error& e) {
        throw study.values.error("model.study", e.what());
    }
}

doe::Design make_checked_design(const StudyFile& study, const DoeInputs& in) {
    std::vector<doe::Factor> factors;
    for (const auto& f : in.factors) factors.push_back(f.factor);
    try {
        return doe::make_design(factors, in.design);
    } catch (const Error& e) {
        throw study.values.error("design.kind", e.what());
    }
}

doe::Model case_model(const ModelStudy& model, const DoeInputs& in, std::string study_name,
                      std::vector<std::pair<std::string, double>> extra) {
    return [&model, &in, study_name, extra](const doe::Case& c) {
        core::ParameterPoint point;
        point.numbers = extra;
        for (const auto& f : in.factors) point.numbers.emplace_back(f.key.path, c.value(f.factor.name));
        try {
            return model.model->evaluate(point);
        } catch (const core::ParameterError& e) {
            throw case_error(model.file.string() + " (case " + std::to_string(c.index + 1) + " of " + study_name + ")", e);
        }
    };
}

std::string point_text(const std::vector<FactorInput>& factors, const Eigen::VectorXd& x) {
    std::string s;
    for (std::size_t i = 0; i < factors.size(); ++i)
        s += (i ? ", " : "") + factors[i].factor.name + " " + fmt("%.4g", x(static_cast<Eigen::Index>(i))) + " " +
             factors[i].factor.unit;
    return s;
}

}  // namespace crushpad::studies
