#include "occupant/sled_model.hpp"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/hic.hpp"
#include "core/units.hpp"
#include "occupant/definition.hpp"
#include "occupant/simulate.hpp"

namespace crushpad::occupant {

SledModel::SledModel(SledSetup base, std::string label)
    : TableModel("sled", sled_parameters(), std::move(base), std::move(label)) {
    named_ = parameter_set(sled_spec(this->base()));
    for (const core::NamedParameter& p : named_.entries())
        if (table().list().find(p.info.path))
            throw Error("internal: the model parameter '" + p.info.path + "' has the name of a sled setup key");
}

std::vector<std::pair<std::string, core::ParameterInfo>> SledModel::parameters() const {
    std::vector<std::pair<std::string, core::ParameterInfo>> out = TableModel::parameters();
    for (const core::NamedParameter& p : named_.entries()) out.emplace_back(p.info.path, p.info);
    return out;
}

core::ParameterInfo SledModel::parameter(const std::string& key) const {
    if (named_.contains(key)) return named_.entries()[named_.index(key)].info;
    if (table().list().find(key)) return table().info(key);
    // Neither: the nearest of both lists in the message.
    std::vector<std::string> known;
    for (const core::ParameterInfo& k : table().list().keys()) known.push_back(k.path);
    for (const core::NamedParameter& p : named_.entries()) known.push_back(p.info.path);
    throw core::unknown_key(key, known);
}

double SledModel::base_value(const std::string& key) const {
    if (named_.contains(key)) return named_.get(key);
    return TableModel::base_value(key);
}

std::vector<core::ResponseInfo> SledModel::responses() const { return sled_responses(sled_spec(base())); }

SledSetup SledModel::input_at(const core::ParameterPoint& point) const {
    SledSetup s = base();
    for (const auto& [key, value] : point.numbers) {
        if (table().list().find(key)) {
            table().set(s, key, value);
        } else {
            parameter(key);  // unknown: ParameterError naming the nearest key
            s.parameters[key] = value;
        }
    }
    for (const auto& [key, choice] : point.choices) table().set(s, key, choice);
    return s;
}

SledSpec SledModel::make_spec(SledSetup setup) const { return sled_spec(setup); }

SledResult SledModel::run(const core::ParameterPoint& point) const { return run_sled_test(spec_at(point)); }

core::ModelOutput SledModel::evaluate(const core::ParameterPoint& point) const { return model_output(run(point)); }

std::vector<std::string> SledModel::differentiable_parameters() const {
    std::vector<std::string> names;
    for (const core::NamedParameter& p : named_.entries()) names.push_back(p.info.path);
    return names;
}

core::ModelOutput SledModel::evaluate_with_derivatives(const core::ParameterPoint& point,
                                                       const std::vector<std::string>& wrt) const {
    return sled_with_derivatives(spec_at(point), wrt);
}

core::ModelOutput model_output(const SledResult& result) {
    core::ModelOutput out;
    out.scalars = result.responses();
    out.histories = result.channels;
    out.quality = result.quality;
    return out;
}

namespace {

constexpr int chunk = 4;  // parameters per Jet run
using Jet = ceres::Jet<double, chunk>;

// The value part (k < 0) or the k-th derivative part of a Jet run's samples, as double samples:
// the linear channel code then gives the channel's value or its derivative.
double part(const Jet& x, int k) { return k < 0 ? x.a : x.v[k]; }

RawSample<double> project(const RawSample<Jet>& s, int k) {
    RawSample<double> out;
    out.t = s.t;
    auto vec = [k](const Vec2<Jet>& v) { return Vec2<double>(part(v.x(), k), part(v.y(), k)); };
    out.head_acc = vec(s.head_acc);
    out.chest_acc = vec(s.chest_acc);
    out.pelvis_acc = vec(s.pelvis_acc);
    out.head_acc_local = vec(s.head_acc_local);
    out.lumbar_compression = part(s.lumbar_compression, k);
    out.lumbar_shear = part(s.lumbar_shear, k);
    out.lumbar_moment = part(s.lumbar_moment, k);
    out.femur = part(s.femur, k);
    out.head_position = vec(s.head_position);
    out.head_neck_angle = part(s.head_neck_angle, k);
    for (const Jet& b : s.belt) out.belt.push_back(part(b, k));
    for (const Jet& c : s.contact) out.contact.push_back(part(c, k));
    for (const Jet& h : s.head_leg) out.head_leg.push_back(part(h, k));
    for (std::size_t i = 0; i < s.q.size(); ++i) out.q[i] = part(s.q[i], k);
    return out;
}

// d|r| of a resultant of two components, from their values and derivatives.
std::vector<double> resultant_derivative(const core::TimeSeries& x, const core::TimeSeries& z, const std::vector<double>& dx,
                                         const std::vector<double>& dz) {
    std::vector<double> d(x.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
        const double r = std::hypot(x.y[i], z.y[i]);
        d[i] = r > 0.0 ? (x.y[i] * dx[i] + z.y[i] * dz[i]) / r : 0.0;
    }
    return d;
}

// The sample a peak response is read at: the largest value (or largest |value|).
std::size_t peak_index(const core::TimeSeries& s, bool absolute) {
    std::size_t at = 0;
    for (std::size_t i = 1; i < s.size(); ++i)
        if ((absolute ? std::abs(s.y[i]) > std::abs(s.y[at]) : s.y[i] > s.y[at])) at = i;
    return at;
}

}  // namespace

core::ModelOutput sled_with_derivatives(const SledSpec& spec, const std::vector<std::string>& wrt) {
    const SledResult result = run_sled_test(spec);
    core::ModelOutput out = model_output(result);
    out.wrt = wrt;
    const ParameterSet set = parameter_set(spec);
    std::vector<std::size_t> index;
    for (const std::string& name : wrt) index.push_back(set.index(name));  // ParameterError for an unknown one

    const ModelDefinition& m = result.model;
    const Integration run{spec.step, spec.output_interval, spec.duration, spec.settle_time};
    const double dt = spec.output_interval;
    const std::size_t n = result.channels.front().size();
    for (const core::TimeSeries& c : result.channels) out.history_derivatives[c.name].assign(wrt.size(), std::vector<double>(n, 0.0));
    for (const auto& [name, v] : out.scalars) out.scalar_derivatives[name].assign(wrt.size(), 0.0);

    // The value channels (the double run's, bit for bit: the Jet run's value parts are the same
    // arithmetic) for the peaks' positions.
    auto channel = [&](const std::string& name) -> const core::TimeSeries& { return result.channel(name); };
    const core::TimeSeries& head = channel("head_ar_g");
    const core::HicResult h = core::hic(head);
    const core::HicResult h36 = core::hic(head, 0.036);
    core::HicResult strike;  // the head-strike HIC's window, held fixed like the others
    strike.hic = result.head_strike.hic;
    strike.t1 = result.head_strike.hic_t1;
    strike.t2 = result.head_strike.hic_t2;

    for (std::size_t first = 0; first < wrt.size(); first += chunk) {
        std::vector<Jet> p;
        for (double v : set.values()) p.emplace_back(v);
        const std::size_t count = std::min<std::size_t>(chunk, wrt.size() - first);
        for (std::size_t k = 0; k < count; ++k) p[index[first + k]].v[static_cast<int>(k)] = 1.0;
        const std::vector<RawSample<Jet>> raw = simulate<Jet>(m, run, p);
        // The components' values (the chest and pelvis resultants need them): the Jet run's value
        // parts, which are the double run's arithmetic.
        std::vector<RawSample<double>> values;
        values.reserve(raw.size());
        for (const auto& s : raw) values.push_back(project(s, -1));
        const SledChannels v = sled_channels(m, values, dt);
        for (std::size_t k = 0; k < count; ++k) {
            const std::size_t j = first + k;
            std::vector<RawSample<double>> tangent;
            tangent.reserve(raw.size());
            for (const auto& s : raw) tangent.push_back(project(s, static_cast<int>(k)));
            SledChannels d = sled_channels(m, tangent, dt);
            d.sled.y.assign(d.sled.size(), 0.0);  // the pulse does not depend on a parameter
            // Channel derivatives, by name as run_sled_test lists them.
            auto& hd = out.history_derivatives;
            const std::vector<double> dhead =
                resultant_derivative(channel("head_ax_g"), channel("head_az_g"), d.head_x.y, d.head_z.y);
            hd["head_ax_g"][j] = d.head_x.y;
            hd["head_az_g"][j] = d.head_z.y;
            hd["head_ar_g"][j] = dhead;
            hd["lumbar_compression_lbf"][j] = d.lumbar.y;
            hd["lumbar_shear_lbf"][j] = d.shear.y;
            hd["lumbar_moment_nm"][j] = d.moment.y;
            hd["femur_lbf"][j] = d.femur.y;
            hd["head_x_in"][j] = d.excursion_x.y;
            hd["head_z_in"][j] = d.excursion_z.y;
            hd["head_neck_angle_deg"][j] = d.angle.y;
            hd["sled_g"][j] = d.sled.y;
            for (std::size_t b = 0; b < m.belts.size(); ++b) hd[m.belts[b].name + "_lbf"][j] = d.belts[b].y;
            for (std::size_t c = 0; c < d.contacts.size(); ++c) hd[d.contacts[c].name][j] = d.contacts[c].y;
            hd["head_legs_lbf"][j] = d.head_legs.y;
            hd["chest_ar_g"][j] = resultant_derivative(v.chest[0], v.chest[1], d.chest[0].y, d.chest[1].y);
            hd["pelvis_ar_g"][j] = resultant_derivative(v.pelvis[0], v.pelvis[1], d.pelvis[0].y, d.pelvis[1].y);

            // Responses: a peak's derivative at its sample; HIC's for its window held fixed.
            auto& sd = out.scalar_derivatives;
            auto at_peak = [&](const char* response, const char* name, bool absolute, bool clamp_zero) {
                const core::TimeSeries& s = channel(name);
                const std::size_t i = peak_index(s, absolute);
                double dv = hd[name][j][i];
                if (absolute && s.y[i] < 0.0) dv = -dv;
                if (clamp_zero && !(s.y[i] > 0.0)) dv = 0.0;
                sd[response][j] = dv;
            };
            at_peak("head_g", "head_ar_g", false, false);
            at_peak("chest_g", "chest_ar_g", false, false);
            at_peak("pelvis_g", "pelvis_ar_g", false, false);
            at_peak("lumbar_lb", "lumbar_compression_lbf", false, true);
            at_peak("lumbar_shear_lb", "lumbar_shear_lbf", true, false);
            at_peak("femur_lb", "femur_lbf", false, true);
            at_peak("head_excursion_in", "head_x_in", false, true);
            at_peak("head_neck_angle_deg", "head_neck_angle_deg", true, false);
            for (const BeltElement& b : m.belts) {
                const std::string name = b.name + "_lbf";
                sd[b.name + "_lb"][j] = hd[name][j][peak_index(channel(name), false)];
            }
            sd["hic"][j] = core::hic_derivative(head, dhead, h);
            sd["hic36"][j] = core::hic_derivative(head, dhead, h36);
            if (strike.hic > 0.0) sd["head_strike_hic"][j] = core::hic_derivative(head, dhead, strike);
        }
    }
    return out;
}

}  // namespace crushpad::occupant
