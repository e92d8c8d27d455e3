#include "studies/runner/kinds/fe_crush_curves.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "core/crush.hpp"
#include "core/error.hpp"
#include "doe/case_table.hpp"
#include "studies/runner/kinds/model_study.hpp"

namespace crushpad::studies {
namespace {

constexpr double failed_run_hic = 1e7;

std::vector<ModelStudy> load_models(const FeCrushSpec& spec) {
    std::vector<ModelStudy> models;
    for (const auto& m : spec.materials) {
        models.push_back(load_model_study(m.model));
        const ModelStudy& t = models.back();
        if (t.model->kind() != "head_impact")
            throw Error(m.model.string() + " (material \"" + m.name + "\") is not a head_impact study");
        t.key(spec.thickness_key);
        t.key(spec.velocity_key);
        bool known = false;
        for (const core::ResponseInfo& r : t.model->responses()) known = known || r.name == spec.response;
        if (!known) throw Error(m.model.string() + " gives no response '" + spec.response + "'");
    }
    return models;
}

// The runs already made, and the table new ones are appended to (crash-safe, one line each).
class RunCache {
public:
    RunCache(const FeCrushSpec& spec) : response_(spec.response) {
        if (spec.cache.empty()) return;
        std::vector<std::string> names;
        for (const auto& m : spec.materials) names.push_back(m.name);
        factors_ = {doe::Factor::categorical("material", names), doe::Factor::continuous("velocity", 0.0, 1e3, "m/s"),
                    doe::Factor::continuous("thickness", 0.0, 1e3, "m")};
        for (const doe::CaseRecord& r : doe::read_case_table(spec.cache, factors_, {response_, bottomed})) {
            stored_[key(r.input.choice("material"), r.input.value("velocity"), r.input.value("thickness"))] = r;
            next_index_ = std::max(next_index_, r.input.index + 1);
        }
        writer_ = std::make_unique<doe::CaseTableWriter>(spec.cache, factors_, std::vector<std::string>{response_, bottomed});
    }

    // The response of a run, from the table or by running it. A run that bottomed out counts as
    // too thin whatever its HIC (set by the backing's penalty, not by the padding).
    double get(const std::string& material, double velocity, double thickness,
               const std::function<core::ModelOutput()>& run) {
        const std::string k = key(material, velocity, thickness);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            const auto it = stored_.find(k);
            if (it != stored_.end()) {
                ++reused_;
                if (it->second.status != doe::CaseStatus::Ok) throw Error(it->second.error);
                return response_of(it->second);
            }
        }
        doe::CaseRecord rec;
        rec.input.values = {{"velocity", velocity}, {"thickness", thickness}};
        rec.input.choices = {{"material", material}};
        const auto start = std::chrono::steady_clock::now();
        std::string error;
        try {
            const core::ModelOutput out = run();
            rec.responses.scalars[response_] = out.scalars.at(response_);
            rec.responses.scalars[bottomed] = out.scalars.count(bottomed) ? out.scalars.at(bottomed) : 0.0;
            rec.responses.quality = out.quality;
        } catch (const std::exception& e) {
            error = e.what();
            rec.status = doe::CaseStatus::Failed;
            rec.error = error;
        }
        rec.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        {
            std::lock_guard<std::mutex> lock(mutex_);
            ++runs_;
            rec.input.index = next_index_++;
            if (writer_) writer_->append(rec);
            stored_[k] = rec;
        }
        if (!error.empty()) throw Error(error);
        return response_of(rec);
    }

    // The quality of the run at that point (valid when it was never run: the search's own result).
    core::Quality quality(const std::string& material, double velocity, double thickness) {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = stored_.find(key(material, velocity, thickness));
        return it == stored_.end() ? core::Quality{} : it->second.responses.quality;
    }

    // As get(), but a run that fails (the padding crushed flat: an inverted element) counts as
    // a HIC far above any limit, so that the search moves on to thicker padding.
    double get_or_failed(const std::string& material, double velocity, double thickness,
                         const std::function<core::ModelOutput()>& run) {
        try {
            return get(material, velocity, thickness, run);
        } catch (const Error&) {
            std::lock_guard<std::mutex> lock(mutex_);
            ++failed_;
            return failed_run_hic;
        }
    }

    int runs() const { return runs_; }
    int failed() const { return failed_; }
    int reused() const { return reused_; }

private:
    static constexpr const char* bottomed = "bottomed_out";
    double response_of(const doe::CaseRecord& r) const {
        const auto b = r.responses.scalars.find(bottomed);
        if (b != r.responses.scalars.end() && b->second > 0.5) return failed_run_hic;
        return r.responses.scalars.at(response_);
    }
    static std::string key(const std::string& material, double velocity, double thickness) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "|%a|%a", velocity, thickness);
        return material + buf;
    }
    std::string response_;
    std::vector<doe::Factor> factors_;
    std::map<std::string, doe::CaseRecord> stored_;
    std::unique_ptr<doe::CaseTableWriter> writer_;
    std::mutex mutex_;
    int next_index_ = 0, runs_ = 0, reused_ = 0, failed_ = 0;
};

// Brent ends at HIC within the tolerance of the limit, or inside a bracket narrower than the
// thickness tolerance at either end. In the second case a padding must pass: report the thinnest
// evaluated thickness at or above which every evaluated one passes. On the
// cliff of a padding that bottoms out (HIC from thousands to tens within a millimetre) the two
// ends differ much in HIC and little in thickness.
doe::RootResult passing_side(doe::RootResult r, double limit, double tolerance) {
    if (!r.converged || std::abs(r.value - limit) <= tolerance * limit) return r;
    std::vector<std::pair<double, double>> h = r.history;
    std::sort(h.begin(), h.end());
    std::optional<std::size_t> first_pass;
    for (std::size_t i = h.size(); i-- > 0;) {
        if (h[i].second > limit) break;
        first_pass = i;
    }
    if (first_pass) {
        r.x = h[*first_pass].first;
        r.value = h[*first_pass].second;
    }
    return r;
}

}  // namespace

void check_fe_crush(const FeCrushSpec& spec) { load_models(spec); }

FeCrushResult compute_fe_crush_curves(const FeCrushSpec& spec) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<ModelStudy> models = load_models(spec);
    if (!spec.cache.empty()) {
        std::vector<std::pair<std::string, std::string>> prints;
        for (std::size_t i = 0; i < models.size(); ++i) prints.emplace_back(spec.materials[i].name, models[i].fingerprint);
        prints.emplace_back("keys", spec.thickness_key + "|" + spec.velocity_key + "|" + spec.response);
        check_model_fingerprints(spec.cache.parent_path() / "fe_models.fingerprint", prints);
    }
    RunCache cache(spec);
    FeCrushResult result;
    std::vector<doe::RootProblem> problems;
    for (std::size_t mi = 0; mi < models.size(); ++mi)
        for (const auto& limit : spec.limits) {
            FeCrushCurve curve;
            curve.material = spec.materials[mi].name;
            curve.limit = limit.name;
            curve.hic = limit.hic;
            for (double v : spec.velocities) {
                curve.velocity.push_back(v);
                const double ideal = core::min_crush_ideal(v, limit.hic, spec.gravity);
                curve.ideal_crush.push_back(ideal);
                const core::Model* model = models[mi].model.get();
                const std::string material = curve.material;
                doe::RootProblem p;
                p.target = limit.hic;
                p.response = [&spec, &cache, model, material, v](double thickness) {
                    return cache.get_or_failed(material, v, thickness, [&] {
                        core::ParameterPoint point;
                        point.numbers = {{spec.thickness_key, thickness}, {spec.velocity_key, v}};
                        try {
                            return model->evaluate(point);
                        } catch (const core::ParameterError& e) {
                            char label[160];
                            std::snprintf(label, sizeof label, "%s (%.4g m at %.4g m/s)", model->label().c_str(), thickness, v);
                            throw case_error(label, e);
                        }
                    });
                };
                // A real padding needs more than the ideal crush: start the bracket there.
                p.options.lo = std::clamp(ideal, spec.thickness_min, spec.thickness_max);
                p.options.hi = std::clamp(2.0 * ideal + 0.01, spec.thickness_min, spec.thickness_max);
                if (!(p.options.hi > p.options.lo)) p.options.lo = 0.5 * p.options.hi;
                p.options.min_x = spec.thickness_min;
                p.options.max_x = spec.thickness_max;
                p.options.x_tolerance = spec.thickness_tolerance;
                p.options.f_tolerance = spec.hic_tolerance * limit.hic;
                p.options.max_evaluations = 16;
                problems.push_back(std::move(p));
            }
            result.curves.push_back(std::move(curve));
        }
    const std::vector<doe::RootResult> roots = doe::find_roots(problems, spec.threads);
    std::size_t k = 0;
    for (auto& c : result.curves)
        for (std::size_t i = 0; i < c.velocity.size(); ++i) {
            doe::RootResult p = passing_side(roots[k++], c.hic, spec.hic_tolerance);
            // The thickness found is a result only when its own run is (a verdict is only as good
            // as its run): an invalid run's HIC is set by a numerical parameter.
            const core::Quality q = cache.quality(c.material, c.velocity[i], p.x);
            if (p.converged && !q.valid) {
                p.converged = false;
                p.message = "the run at " + std::to_string(p.x) + " m is INVALID, not a result: " + q.text();
                ++result.invalid;
            }
            c.points.push_back(std::move(p));
        }
    result.runs = cache.runs();
    result.failed = cache.failed();
    result.reused = cache.reused();
    result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace crushpad::studies
