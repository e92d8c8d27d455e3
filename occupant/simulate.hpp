#pragma once
// Time integration of the sled model for any scalar type: settle under gravity, fasten the belts,
// then run the pulse with fixed-step classical Runge-Kutta (4th order). The step sequence is fixed
// by the spec, so the same input gives the same output bit for bit, and a Jet run differentiates
// exactly the computation a double run does (the flexible column's committed state included:
// Dynamics::commit after every accepted step). Returns raw (unfiltered) channels in SI.
#include <algorithm>
#include <cmath>
#include <vector>

#include "occupant/dynamics.hpp"

namespace crushpad::occupant {

/// Step settings of one run (SledSpec supplies them).
struct Integration {
    double step = 1e-4;             ///< s
    double output_interval = 1e-4;  ///< s, a multiple of step
    double duration = 0.25;         ///< s after pulse onset
    double settle_time = 0.3;       ///< s of gravity-only settling before the pulse
};

/// One output instant, SI, seat frame (x forward, z up).
template <class T>
struct RawSample {
    double t = 0.0;                       ///< s after pulse onset
    Vec2<T> head_acc, chest_acc, pelvis_acc;  ///< inertial (lab) accelerations, m/s^2
    Vec2<T> head_acc_local;               ///< head acceleration in head axes (fore-aft, up), m/s^2
    T lumbar_compression{}, lumbar_shear{};  ///< N (compression positive)
    T lumbar_moment{};                    ///< N m
    T femur{};                            ///< N per leg, compression positive
    Vec2<T> head_position;                ///< head centre of mass, m
    T head_neck_angle{};                  ///< head relative to upper torso, from seated, rad
    std::vector<T> belt, contact, head_leg;  ///< N
    T pan_stroke{};                       ///< seat pan absorber's stroke, m
    std::array<T, dof_count> q;           ///< coordinates (for animation)
};

/// Kinetic energy 1/2 qdot' M qdot and gravity potential of the state (seat frame).
template <class T>
void energies(const ModelDefinition& m, const State<T>& y, T& kinetic, T& potential) {
    Kinematics<T> k;
    compute_kinematics<T>(m, y.data(), y.data() + dof_count, nullptr, k);
    kinetic = T(0.0);
    potential = T(0.0);
    const Vec2<double> g(-m.gravity * std::sin(m.pitch), -m.gravity * std::cos(m.pitch));
    for (int i = 0; i < segment_count; ++i) {
        const auto u = static_cast<std::size_t>(i);
        const Vec2<T> c = k.point(i, m.com[u]);
        const Vec2<T> v = k.point_velocity(i, c);
        kinetic += 0.5 * m.mass[u] * v.squaredNorm() + 0.5 * m.inertia[u] * k.omega[u] * k.omega[u];
        potential -= m.mass[u] * (g.x() * c.x() + g.y() * c.y());
    }
}

/// One classical RK4 step; k1 = dy/dt at (t, y) when the caller has it already (an output
/// sample computes it), else nullptr.
template <class T>
void rk4_step(const Dynamics<T>& dyn, double t, double h, State<T>& y, const State<T>* known_k1 = nullptr) {
    State<T> k1, k2, k3, k4, tmp;
    constexpr std::size_t n = 2 * dof_count;
    if (known_k1) k1 = *known_k1;
    else dyn.derivative(t, y, k1);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = y[i] + (0.5 * h) * k1[i];
    dyn.derivative(t + 0.5 * h, tmp, k2);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = y[i] + (0.5 * h) * k2[i];
    dyn.derivative(t + 0.5 * h, tmp, k3);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = y[i] + h * k3[i];
    dyn.derivative(t + h, tmp, k4);
    for (std::size_t i = 0; i < n; ++i)
        y[i] += (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

/// The output channels at (t, y) from the loads derivative() computed there.
template <class T>
RawSample<T> sample_of(const ModelDefinition& m, double t, const State<T>& y, const Loads<T>& loads) {
    const Kinematics<T>& k = loads.kinematics;
    RawSample<T> s;
    s.t = t;
    const Vec2<T> frame = loads.frame_acceleration;
    s.head_acc = k.point_acceleration(Head, m.com[Head]) + frame;
    s.chest_acc = k.point_acceleration(UpperTorso, m.com[UpperTorso]) + frame;
    s.pelvis_acc = k.point_acceleration(Pelvis, m.com[Pelvis]) + frame;
    using std::cos;
    using std::sin;
    const T turn = k.angle[Head] - m.posture[Head];
    const T c = cos(turn), sn = sin(turn);
    s.head_acc_local = Vec2<T>(c * s.head_acc.x() + sn * s.head_acc.y(),
                               -sn * s.head_acc.x() + c * s.head_acc.y());
    s.lumbar_compression = loads.lumbar_compression;
    s.lumbar_shear = loads.lumbar_shear;
    s.lumbar_moment = loads.lumbar_moment;
    // Femur: the knee reaction on the lower legs and feet, along the thigh, per leg.
    const Vec2<double> g(-m.gravity * std::sin(m.pitch), -m.gravity * std::cos(m.pitch));
    Vec2<T> reaction(T(0.0), T(0.0));
    for (int i : {LowerLeg, Foot}) {
        const auto u = static_cast<std::size_t>(i);
        const Vec2<T> body(T(g.x()) - frame.x(), T(g.y()) - frame.y());
        reaction += m.mass[u] * (k.point_acceleration(i, m.com[u]) - body) - loads.external[u];
    }
    const Vec2<T> thigh = unit(Vec2<T>(k.origin[LowerLeg] - k.origin[UpperLeg]));
    s.femur = 0.5 * reaction.dot(thigh);
    s.head_position = k.point(Head, m.com[Head]);
    s.head_neck_angle = (k.angle[Head] - k.angle[UpperTorso]) - (m.posture[Head] - m.posture[UpperTorso]);
    s.belt = loads.belt_force;
    s.contact = loads.contact_force;
    s.head_leg = loads.head_leg_force;
    s.pan_stroke = loads.pan_stroke;
    std::copy(y.begin(), y.begin() + dof_count, s.q.begin());
    return s;
}

/// The output channels at (t, y); dy receives dy/dt there (the next step's first stage).
template <class T>
RawSample<T> sample(const ModelDefinition& m, const Dynamics<T>& dyn, double t, const State<T>& y,
                    State<T>& dy) {
    Loads<T> loads;
    dyn.derivative(t, y, dy, &loads);
    return sample_of(m, t, y, loads);
}

/// Settles the occupant, fastens the belts, runs the pulse; params in parameter_set() order.
/// extremes, when given, receives the run's largest penetrations, strains and stop travels.
template <class T>
std::vector<RawSample<T>> simulate(const ModelDefinition& m, const Integration& run,
                                   const std::vector<T>& params, RunExtremes* extremes = nullptr) {
    Dynamics<T> dyn(m, params.data());
    State<T> y;
    y.fill(T(0.0));
    for (int j = 0; j < dof_count; ++j) y[static_cast<std::size_t>(j)] = T(m.q0[static_cast<std::size_t>(j)]);

    // Settling: gravity only, heavily damped, with a larger step (no impact content yet).
    if (run.settle_time > 0.0) {
        dyn.set_settling(true);
        const double h = std::min(2.5 * run.step, 2.5e-4);
        const long steps = std::lround(std::ceil(run.settle_time / h));
        for (long i = 0; i < steps; ++i) {
            rk4_step(dyn, -run.settle_time + static_cast<double>(i) * h, h, y);
            dyn.commit(y, -run.settle_time + static_cast<double>(i + 1) * h);
        }
        for (int j = dof_count; j < 2 * dof_count; ++j) y[static_cast<std::size_t>(j)] = T(0.0);
        dyn.set_settling(false);
    }
    dyn.reset_history(y);
    dyn.fasten_belts(y);

    const long steps = std::lround(run.duration / run.step);
    const long every = std::max(1L, std::lround(run.output_interval / run.step));
    std::vector<RawSample<T>> out;
    out.reserve(static_cast<std::size_t>(steps / every + 1));
    State<T> rate;  // dy/dt at the last output sample: the next step's first stage, reused
    out.push_back(sample(m, dyn, 0.0, y, rate));
    bool have_rate = true;
    for (long i = 0; i < steps; ++i) {
        const double t = static_cast<double>(i) * run.step;
        rk4_step(dyn, t, run.step, y, have_rate ? &rate : nullptr);
        dyn.commit(y, t + run.step);
        have_rate = (i + 1) % every == 0;
        if (have_rate) out.push_back(sample(m, dyn, static_cast<double>(i + 1) * run.step, y, rate));
    }
    if (extremes) *extremes = dyn.extremes();
    return out;
}

}  // namespace crushpad::occupant
