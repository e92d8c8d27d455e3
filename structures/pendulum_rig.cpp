// The pendulum head-strike rig (seed chapter 4): beam model, rigid-body check, Table 4.1 and the
// trial test of 4.7. See pendulum_rig.hpp.
#include "structures/pendulum_rig.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>

#include "core/crush.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "structures/checks.hpp"
#include "structures/explicit_solver.hpp"
#include "structures/frame.hpp"
#include "structures/model.hpp"

namespace crushpad::structures {

void validate(const PendulumRigInput& in) {
    if (!(in.length > 0.0 && in.length <= 20.0)) detail::refuse("rig.length", in.length, "m", "in (0, 20]");
    if (in.elements < 1 || in.elements > 2000) detail::refuse("rig.elements", in.elements, "", "in [1, 2000]");
    validate(in.section, "rig.section");
    validate(in.material, "rig.material");
    detail::require_non_negative("rig.plate_thickness", in.plate_thickness, "m");
    if (in.plate_thickness > 0.0) {
        detail::require_positive("rig.plate_width", in.plate_width, "m");
        if (!(in.plate_start >= 0.0 && in.plate_start < in.plate_end))
            detail::refuse("rig.plate_start", in.plate_start, "m", "in [0, plate_end)");
        if (!(in.plate_end <= in.length))
            detail::refuse("rig.plate_end", in.plate_end, "m", "<= length = " + std::to_string(in.length) + " m");
    }
    validate(in.damping, "rig.damping");
    if (!(in.damper_distance > 0.0 && in.damper_distance <= in.length))
        detail::refuse("rig.damper_distance", in.damper_distance, "m", "in (0, length = " + std::to_string(in.length) + "]");
    if (in.damper_count < 1 || in.damper_count > 100) detail::refuse("rig.damper_count", in.damper_count, "", "in [1, 100]");
    detail::require_positive("rig.stroke_limit", in.stroke_limit, "m");
    if (!(in.release_angle > 0.0 && in.release_angle <= core::pi)) detail::refuse("rig.release_angle", in.release_angle, "rad", "in (0, pi]");
    detail::require_non_negative("rig.impact_velocity", in.impact_velocity, "m/s");
    detail::require_non_negative("rig.end_mass", in.end_mass, "kg");
    detail::require_non_negative("rig.gravity", in.gravity, "m/s^2");
    if (!(in.max_duration > 0.0 && in.max_duration <= 60.0)) detail::refuse("rig.max_duration", in.max_duration, "s", "in (0, 60]");
    if (!(in.output_interval > 0.0 && in.output_interval <= 0.1)) detail::refuse("rig.output_interval", in.output_interval, "s", "in (0, 0.1]");
}

namespace {

// The beam hangs from the hinge at (0, 0) along -y; breakpoints at the plate zone and the damper.
Frame rig_frame(const PendulumRigInput& in, double omega0, int& damper_node, int& tip_node) {
    std::set<double> cuts{0.0, in.length, in.damper_distance};
    if (in.plate_thickness > 0.0) {
        cuts.insert(in.plate_start);
        cuts.insert(in.plate_end);
    }
    std::vector<double> s(cuts.begin(), cuts.end());
    Frame f;
    for (const double d : s) {
        std::ostringstream name;
        name << (d == 0.0 ? "hinge" : d == in.length ? "end" : d == in.damper_distance ? "shocks" : "at") << '_' << d << "m";
        f.add_node(0.0, -d, name.str());
    }
    const Section plated = in.plate_thickness > 0.0 ? with_cover_plates(in.section, in.plate_width, in.plate_thickness) : in.section;
    const double h = in.length / in.elements;
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
        const double a = s[k], b = s[k + 1];
        const bool in_plate = in.plate_thickness > 0.0 && a >= in.plate_start - 1e-12 && b <= in.plate_end + 1e-12;
        const int n = std::max(1, static_cast<int>(std::lround((b - a) / h)));
        Material mat = in.material;
        mat.elastic = in.elastic;
        f.add_member("segment " + std::to_string(k), static_cast<int>(k), static_cast<int>(k + 1), in_plate ? plated : in.section, mat, n);
        const double yc = 0.5 * (a + b);
        f.member_velocities.push_back({static_cast<int>(k), omega0 * yc, 0.0, omega0});
    }
    f.supports.push_back({0, true, true, false});
    damper_node = static_cast<int>(std::find(s.begin(), s.end(), in.damper_distance) - s.begin());
    tip_node = static_cast<int>(s.size()) - 1;
    Damper d;
    d.name = "arrestor shocks";
    d.node = damper_node;
    d.law = in.damping;
    d.count = in.damper_count;
    f.dampers.push_back(d);
    if (in.end_mass > 0.0) f.masses.push_back({tip_node, in.end_mass, 0.0});
    f.gravity_y = -in.gravity;
    return f;
}

// One classical RK4 step of a swing, theta' = w, w' = acc(theta, w): the angle and the angular
// velocity after dt.
struct SwingState {
    double theta, w;
};
template <class Acceleration>
SwingState rk4_step(const Acceleration& acc, double th, double w, double dt) {
    const double k1t = w, k1w = acc(th, w);
    const double k2t = w + 0.5 * dt * k1w, k2w = acc(th + 0.5 * dt * k1t, w + 0.5 * dt * k1w);
    const double k3t = w + 0.5 * dt * k2w, k3w = acc(th + 0.5 * dt * k2t, w + 0.5 * dt * k2w);
    const double k4t = w + dt * k3w, k4w = acc(th + dt * k3t, w + dt * k3w);
    return {th + dt / 6.0 * (k1t + 2 * k2t + 2 * k3t + k4t), w + dt / 6.0 * (k1w + 2 * k2w + 2 * k3w + k4w)};
}

// Rigid-body analysis: I theta'' = -c(v) v d cos(theta) - S g sin(theta), v = d cos(theta) theta'.
struct RigidSwing {
    double max_rotation = 0.0;
};
RigidSwing rigid_swing(double inertia, double static_moment, double g, const DampingLaw& law, int count,
                       double d, double omega0, double max_duration) {
    auto rate = [&](double th, double w) {
        const double v = d * std::cos(th) * w;
        const double torque = count * law.force(v) * d * std::cos(th) - static_moment * g * std::sin(th);
        return torque / inertia;
    };
    double th = 0.0, w = omega0;
    const double dt = 1e-5;
    // Until it stops, swings past the horizontal, or (no gravity, a constant damper: an
    // exponential approach) the speed is a billionth of the start or the time is up.
    const long steps = static_cast<long>(max_duration / dt) + 1;
    for (long k = 0; k < steps && w > 1e-9 * omega0; ++k) {
        const auto [th1, w1] = rk4_step(rate, th, w, dt);
        if (w1 <= 0.0) {  // stop within the step: interpolate the turning point
            th += (th1 - th) * w / (w - w1);
            w = 0.0;
            break;
        }
        th = th1;
        w = w1;
        if (th > 0.5 * core::pi) break;  // swung past the horizontal: the shocks are long gone
    }
    return {th};
}

}  // namespace

PendulumRigResult run_pendulum_rig(const PendulumRigInput& in) {
    validate(in);
    PendulumRigResult r;
    r.impact_velocity = in.impact_velocity > 0.0 ? in.impact_velocity : core::pendulum_velocity(in.length, in.release_angle, in.gravity > 0.0 ? in.gravity : core::standard_gravity);
    r.initial_angular_velocity = r.impact_velocity / in.length;
    r.yield_stress = in.material.yield_stress;
    r.stroke_limit = in.stroke_limit;
    int damper_node = -1, tip_node = -1;
    const Frame frame = rig_frame(in, r.initial_angular_velocity, damper_node, tip_node);
    const Model m = build_model(frame, {Formulation::BeamFE, false});

    // Mass distribution about the hinge (for the rigid-body analysis).
    double static_moment = 0.0;
    for (std::size_t e = 0; e < m.beams.size(); ++e) {
        const BeamGeometry& g = m.beams.geometry[e];
        const double a = -g.y1, b = -g.y2, me = m.beam_mass[e];
        r.beam_mass += me;
        static_moment += me * 0.5 * (a + b);
        r.inertia_about_hinge += me * (a * a + a * b + b * b) / 3.0;
    }
    static_moment += in.end_mass * in.length;
    r.inertia_about_hinge += in.end_mass * in.length * in.length;

    ExplicitOptions o;
    o.duration = in.max_duration;
    o.output_interval = in.output_interval;
    ExplicitSolver s(m, o);
    r.time_step = s.time_step();
    const long every = std::max<long>(1, std::lround(in.output_interval / s.time_step()));
    const double ke0 = s.energies().initial_kinetic;

    // Stress per element point; node envelope from the element ends.
    const std::size_t ne = m.beams.size();
    std::vector<double> point_max(3 * ne, 0.0);
    double current_max = 0.0;  // largest stress along the beam at the last evaluation
    std::vector<double> t, rot, stroke, force, along, ke;
    auto chord_rotation = [&]() {
        return std::atan2(s.node_ux(tip_node), in.length - s.node_uy(tip_node));
    };
    // The swing has stopped when the angular momentum about the hinge has reversed and the shocks
    // have given back 2% of their travel: the shocks' node alone (or the momentum alone) reverses
    // for a moment while the beam vibrates, before the largest stroke.
    auto angular_momentum = [&]() {
        const State& st = s.state();
        double h = 0.0;
        for (std::size_t n = 0; n < m.x0.size(); ++n) {
            const int dx = m.dof_x[n], dy = m.dof_y[n];
            if (dx < 0 || dy < 0) continue;
            const double x = m.x0[n] + st.q[dx], y = m.y0[n] + st.q[dy];
            h += m.mass_diagonal[dx] * x * st.v[dy] - m.mass_diagonal[dy] * y * st.v[dx];
        }
        for (std::size_t n = 0; n < m.x0.size(); ++n)  // one rotation per node along the single beam
            if (m.node_angle[n].kind == AngleRef::Kind::Rotation)
                h += m.mass_diagonal[m.node_angle[n].index] * st.v[m.node_angle[n].index];
        return h;
    };
    auto sample_stress = [&]() {
        const Evaluation& ev = s.evaluation();
        current_max = 0.0;
        for (std::size_t e = 0; e < ne; ++e) {
            const SectionData& sec = m.sections[m.beams.section[e]];
            for (int p = 0; p < 3; ++p) {
                const std::size_t i = 3 * e + p;
                const double bending = std::abs(ev.beam_moment[i]) / sec.elastic_modulus;
                const double combined = std::abs(ev.beam_axial[i]) / sec.area_total + bending;
                point_max[i] = std::max(point_max[i], combined);
                current_max = std::max(current_max, combined);
                r.max_combined_stress = std::max(r.max_combined_stress, combined);
                if (bending > r.max_bending_stress) {
                    r.max_bending_stress = bending;
                    r.max_stress_time = s.time();
                    const BeamGeometry& g = m.beams.geometry[e];
                    r.max_stress_position = -(g.y1 + beam_points[p] * (g.y2 - g.y1));
                }
            }
        }
    };
    auto record = [&]() {
        t.push_back(s.time());
        rot.push_back(chord_rotation());
        stroke.push_back(s.damper_stroke(0));
        force.push_back(s.damper_force(0));
        along.push_back(current_max);
        ke.push_back(s.energies().kinetic);
    };
    sample_stress();
    record();
    long k = 0;
    bool moving = true;
    while (s.time() < in.max_duration && moving) {
        s.step();
        ++k;
        sample_stress();
        r.max_stroke = std::max(r.max_stroke, s.damper_stroke(0));
        r.max_rotation = std::max(r.max_rotation, chord_rotation());
        r.max_damper_force = std::max(r.max_damper_force, s.damper_force(0));
        r.max_damper_rate = std::max(r.max_damper_rate, s.damper_rate(0));
        r.energy_error_ratio = std::max(r.energy_error_ratio, std::abs(s.energies().error()) / ke0);
        if (angular_momentum() <= 0.0 && s.damper_stroke(0) < 0.98 * r.max_stroke) {
            moving = false;
            r.stopped = true;
        }
        if (k % every == 0 || !moving) record();
    }
    r.stop_time = s.time();
    std::vector<std::pair<double, double>> env;
    for (std::size_t e = 0; e < ne; ++e) {
        const BeamGeometry& g = m.beams.geometry[e];
        env.emplace_back(-g.y1, point_max[3 * e]);
        env.emplace_back(-g.y2, point_max[3 * e + 2]);
    }
    std::sort(env.begin(), env.end());
    for (const auto& [pos, sig] : env) {
        if (!r.envelope_position.empty() && std::abs(r.envelope_position.back() - pos) < 1e-9) {
            r.envelope_stress.back() = std::max(r.envelope_stress.back(), sig);
        } else {
            r.envelope_position.push_back(pos);
            r.envelope_stress.push_back(sig);
        }
    }
    r.yields = r.max_combined_stress > r.yield_stress;
    r.shock_fails = r.max_stroke > r.stroke_limit;
    for (const auto& f : s.state().fibres) r.max_plastic_strain = std::max(r.max_plastic_strain, std::abs(f.plastic));
    // Non-uniform last sample (the stop) is allowed: histories are non-uniform series.
    r.rotation = core::TimeSeries("rotation", "rad", t, rot);
    r.stroke = core::TimeSeries("stroke", "m", t, stroke);
    r.damper_force = core::TimeSeries("damper_force", "N", t, force);
    r.max_stress_along_beam = core::TimeSeries("max_stress_along_beam", "Pa", t, along);
    r.kinetic_energy = core::TimeSeries("kinetic_energy", "J", t, ke);

    const RigidSwing rs = rigid_swing(r.inertia_about_hinge, static_moment, in.gravity, in.damping, in.damper_count,
                                      in.damper_distance, r.initial_angular_velocity, in.max_duration);
    r.rigid_max_rotation = rs.max_rotation;
    r.rigid_max_stroke = in.damper_distance * std::sin(rs.max_rotation);
    r.rigid_shock_fails = r.rigid_max_stroke > in.stroke_limit;
    return r;
}

std::map<std::string, double> PendulumRigResult::responses() const {
    return {{"impact_velocity", impact_velocity},
            {"max_bending_stress", max_bending_stress},
            {"max_combined_stress", max_combined_stress},
            {"yield_stress", yield_stress},
            {"stress_ratio", max_combined_stress / yield_stress},
            {"yields", yields ? 1.0 : 0.0},
            {"max_stroke", max_stroke},
            {"rigid_max_stroke", rigid_max_stroke},
            {"stroke_limit", stroke_limit},
            {"shock_fails", shock_fails ? 1.0 : 0.0},
            {"rigid_shock_fails", rigid_shock_fails ? 1.0 : 0.0},
            {"max_rotation", max_rotation},
            {"rigid_max_rotation", rigid_max_rotation},
            {"max_damper_force", max_damper_force},
            {"max_damper_rate", max_damper_rate},
            {"stop_time", stop_time},
            {"energy_error_ratio", energy_error_ratio}};
}

std::vector<Table41Row> seed_table_4_1(const Table41Assumptions& a) {
    const double in = core::inch_in_metre, ft = core::foot_in_metre;
    const Section rect3 = hollow_rectangle(2 * in, 3 * in, 0.25 * in);
    const Section rect4 = hollow_rectangle(2 * in, 4 * in, 0.25 * in);
    const Section channel = c_channel(3 * in, 1.75 * in, 0.25 * in, 0.25 * in);
    struct Spec {
        const char* material; const char* section; const char* reinforcement;
        bool steel; Section sec; double plate_end_ft; double c; double d_ft; bool yield, fail;
    };
    const Spec specs[6] = {
        {"Steel", "3x2x.25(Rect)", "none", true, rect3, 0.0, 10.0, 4.0, true, true},
        {"Aluminum", "3x2x.25(Rect)", "none", false, rect3, 0.0, 10.0, 4.0, false, false},
        {"Aluminum", "3x1.75 c-channel", "none", false, channel, 0.0, 10.0, 4.0, false, false},
        {"Steel(Rein)", "3x2x.25(*)", "0.5 in plates, 2-10 ft", true, rect3, 10.0, 10.0, 4.0, false, true},
        {"Steel(Rein)", "3x2x0.25(**)", "0.5 in plates, 2-12 ft", true, rect3, 12.0, 20.0, 6.0, true, false},
        {"Steel(Rein)", "4x2x.25(**)", "0.5 in plates, 2-12 ft", true, rect4, 12.0, 20.0, 6.0, true, false},
    };
    std::vector<Table41Row> rows;
    for (const Spec& sp : specs) {
        Table41Row row;
        row.material = sp.material;
        row.section = sp.section;
        row.reinforcement = sp.reinforcement;
        row.damping = lbf_s_per_in(sp.c);
        row.damper_distance = sp.d_ft * ft;
        row.seed_yield = sp.yield;
        row.seed_shock_fail = sp.fail;
        PendulumRigInput& pin = row.input;
        pin.name = std::string(sp.material) + " " + sp.section;
        pin.length = a.length;
        pin.elements = a.elements;
        pin.section = sp.sec;
        pin.material = sp.steel ? a.steel : a.aluminium;
        pin.plate_thickness = sp.plate_end_ft > 0.0 ? a.plate_thickness : 0.0;
        pin.plate_width = a.plate_width;
        pin.plate_start = 2.0 * ft;
        pin.plate_end = sp.plate_end_ft > 0.0 ? sp.plate_end_ft * ft : 2.0 * ft + 1.0;
        pin.damping = constant_damping(row.damping);
        pin.damper_distance = row.damper_distance;
        pin.release_angle = a.release_angle;
        pin.end_mass = a.end_mass;
        pin.gravity = a.gravity;
        row.result = run_pendulum_rig(pin);
        rows.push_back(std::move(row));
    }
    return rows;
}

namespace {

// End velocity of a pendulum released from theta0 (rad), with drag: I w' = -S g sin(th) - drag
// torque(w) - friction (opposing), integrated with RK4 until th = 0.
double swing_velocity(double inertia, double static_moment, double g, double L, double theta0,
                      const std::function<double(double)>& drag_torque) {
    auto acc = [&](double th, double w) { return (-static_moment * g * std::sin(th) + drag_torque(w)) / inertia; };
    double th = theta0, w = 0.0;
    const double dt = 1e-4;  // the swing takes ~1 s; RK4 at 1e-4 s is exact to ~1e-12 here
    for (int k = 0; k < 10000000; ++k) {
        const auto [th1, w1] = rk4_step(acc, th, w, dt);
        if (th1 <= 0.0) return std::abs(w + (w1 - w) * th / (th - th1)) * L;
        th = th1;
        w = w1;
    }
    throw Error("seed_trial_test: the pendulum did not reach the vertical (drag too large)");
}

double bisect(const std::function<double(double)>& f, double lo, double hi) {
    // f(lo) > 0 > f(hi)
    for (int i = 0; i < 200 && hi - lo > 1e-8 * std::max(1.0, hi); ++i) {
        const double m = 0.5 * (lo + hi);
        (f(m) > 0.0 ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

TrialTestResult seed_trial_test(const TrialTestInput& in) {
    detail::require_positive("trial.length", in.length, "m");
    if (!(in.release_angle > 0.0 && in.release_angle < 0.5 * core::pi)) detail::refuse("trial.release_angle", in.release_angle, "rad", "in (0, pi/2)");
    detail::require_positive("trial.measured_velocity", in.measured_velocity, "m/s");
    detail::require_non_negative("trial.beam_mass_per_length", in.beam_mass_per_length, "kg/m");
    detail::require_non_negative("trial.panel_mass", in.panel_mass, "kg");
    if (!(in.beam_mass_per_length + in.panel_mass > 0.0)) detail::refuse("trial.beam_mass_per_length + panel_mass", 0.0, "kg", "> 0");
    detail::require_non_negative("trial.panel_drag_area", in.panel_drag_area, "m^2");
    detail::require_non_negative("trial.beam_drag_width", in.beam_drag_width, "m");
    detail::require_positive("trial.air_density", in.air_density, "kg/m^3");
    const double g = core::standard_gravity, L = in.length, th0 = in.release_angle;
    TrialTestResult r;
    r.velocity_eq41 = core::pendulum_velocity(L, th0);
    r.velocity_eq41_g32 = core::pendulum_velocity(L, th0, 32.0 * core::foot_in_metre);
    r.measured_velocity = in.measured_velocity;
    r.angle_for_measured = core::pendulum_angle(L, in.measured_velocity);
    r.energy_deficit = 1.0 - std::pow(in.measured_velocity / r.velocity_eq41, 2);
    const double rho = in.air_density;
    // Point mass (eq. 4.1's model): I = m L^2, S = m L, drag at the end; per unit mass.
    auto point = [&](double cda) {
        return swing_velocity(L * L, L, g, L, th0, [&](double w) { return -0.5 * rho * cda * (w * L) * std::abs(w * L) * L; });
    };
    // Compound: uniform beam and the panel at the end.
    const double mb = in.beam_mass_per_length * L, mp = in.panel_mass;
    const double I = mb * L * L / 3.0 + mp * L * L, S = mb * L / 2.0 + mp * L;
    auto compound = [&](double cda, double beam_cdw, double friction) {
        return swing_velocity(I, S, g, L, th0, [&](double w) {
            const double panel = 0.5 * rho * cda * (w * L) * std::abs(w * L) * L;
            const double beam = 0.5 * rho * beam_cdw * w * std::abs(w) * std::pow(L, 4) / 4.0;
            return -(panel + beam) - (w > 0 ? friction : (w < 0 ? -friction : 0.0));
        });
    };
    r.velocity_compound = compound(0.0, 0.0, 0.0);
    const double vm = in.measured_velocity;
    // The point mass per kg of pendulum: express the drag area per unit mass of the whole rig.
    const double m_total = mb + mp;
    r.required_drag_area_point = m_total * bisect([&](double a) { return point(a) - vm; }, 0.0, 50.0);
    r.required_drag_area_compound = bisect([&](double a) { return compound(a, 0.0, 0.0) - vm; }, 0.0, 500.0);
    r.estimated_velocity_with_drag = compound(in.panel_drag_area, in.beam_drag_width, 0.0);
    r.required_friction_torque = bisect([&](double f) { return compound(0.0, 0.0, f) - vm; }, 0.0, S * g * std::sin(th0) * 0.999);
    return r;
}

}  // namespace crushpad::structures
