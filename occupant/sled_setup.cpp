#include "occupant/sled_setup.hpp"

#include <cmath>
#include <cstdio>

#include "core/channel_file.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "occupant/definition.hpp"

namespace crushpad::occupant {
namespace {

using core::Dimension;
using S = SledSetup;
constexpr double deg = core::pi / 180.0;

[[noreturn]] void refuse(const std::string& key, const std::string& problem) { throw core::ParameterError(key, problem); }


// A field that may be absent (the optional keys of a study): the table reads 0 or "" for it.
template <class T>
T or_default(const std::optional<T>& v) {
    return v ? *v : T{};
}

core::ParameterTable<SledSetup> make_sled_parameters() {
    core::ParameterTable<SledSetup> t;
    t.choice("occupant.data_set", "hybrid2_50th, child_3yo, or an occupant data file (TOML) relative to the study", {},
             [](S& s, const std::string& v) { s.data_set = v; }, [](const S& s) { return s.data_set; });
    t.number("occupant.pelvis_flesh_scale",
             "multiplies the pelvis flesh's force-penetration law of the data set (seat pan, seat back and bulkhead "
             "contacts, before the series combination with a cushion); for calibrating the child's pelvis flesh, an "
             "estimate with no published source",
             [](S& s, double v) { s.pelvis_flesh_scale = v; }, [](const S& s) { return s.pelvis_flesh_scale; })
        .above(0.0)
        .at_most(100.0);
    t.choice("lumbar.model",
             "lumbar spine: bushing (3-dof spring-damper with bending joints) or flexible (the Hybrid II rubber "
             "column of nonlinear beam elements with its cable, kineto-static, the thorax bolted to its top; "
             "occupant/LUMBAR.md). With flexible, the lumbar.column.* parameters apply and lumbar.axial_*, "
             "lumbar.shear_*, joints lumbar.* and lumbar_thoracic.* do nothing; only occupants with a column "
             "data set (hybrid2_50th)",
             {"bushing", "flexible"}, [](S& s, const std::string& v) { s.lumbar_model = v; },
             [](const S& s) { return s.lumbar_model; });
    t.choice("restraint.kind",
             "none, lap_belt, 4_point or 5_point (default: the occupant's seat: adult lap_belt, child 5_point)",
             {"none", "lap_belt", "4_point", "5_point"}, [](S& s, const std::string& v) { s.restraint = v; },
             [](const S& s) { return or_default(s.restraint); })
        .make_optional();
    t.choice("restraint.webbing", "webbing preset: polyester or nylon", {"polyester", "nylon"},
             [](S& s, const std::string& v) { s.webbing = v; }, [](const S& s) { return s.webbing; });
    t.choice("seat.cushion",
             "seat cushion: rigid, baseline, soft (presets) or user (then cushion_thickness, cushion_strain, "
             "cushion_stress; it replaces the seat pan's cushion, and the back's for the adult)",
             {"rigid", "baseline", "soft", "user"}, [](S& s, const std::string& v) { s.cushion = v; },
             [](const S& s) { return s.cushion; });
    t.quantity("seat.cushion_thickness", Dimension::Length, "user cushion: foam thickness",
               [](S& s, double v) { s.cushion_thickness = v; }, [](const S& s) { return or_default(s.cushion_thickness); })
        .make_optional()
        .above(0.0)
        .at_most(0.3);
    t.quantities("seat.cushion_strain", Dimension::Dimensionless,
                 "user cushion: compressive strains of the stress table, increasing from 0",
                 [](S& s, const std::vector<double>& v) { s.cushion_strain = v; },
                 [](const S& s) { return or_default(s.cushion_strain); })
        .make_optional()
        .at_least(0.0)
        .below(1.0)
        .items(2, 32);
    t.quantities("seat.cushion_stress", Dimension::Pressure, "user cushion: compressive stresses at cushion_strain",
                 [](S& s, const std::vector<double>& v) { s.cushion_stress = v; },
                 [](const S& s) { return or_default(s.cushion_stress); })
        .make_optional()
        .at_least(0.0)
        .items(2, 32);
    std::vector<std::string> far;
    for (const auto& [name, test] : far_pulse_names()) far.push_back(name);
    t.choice("pulse.far",
             "a FAR minimum pulse (with its pitch and yaw): part23_b1_first_row (19 g, 31 ft/s, 60 deg pitch), "
             "part23_b1_other, part23_b2_first_row, part23_b2_other, part25_b1 (14 g, 35 ft/s, 60 deg), part25_b2; "
             "the (b)(2) tests are yawed and need pulse.yaw = \"0 deg\". Without any pulse key: part23_b1_first_row "
             "for the adult, part25_b1 for the child",
             far, [](S& s, const std::string& v) { s.far_pulse = v; }, [](const S& s) { return or_default(s.far_pulse); })
        .make_optional();
    t.quantity("pulse.peak", Dimension::Acceleration, "triangular pulse: peak sled deceleration, e.g. \"19 g\"",
               [](S& s, double v) { s.pulse_peak = v; }, [](const S& s) { return or_default(s.pulse_peak); })
        .make_optional()
        .above(0.0)
        .at_most(100.0 * core::standard_gravity);
    t.quantity("pulse.time_to_peak", Dimension::Time, "triangular pulse: rise time to the peak",
               [](S& s, double v) { s.pulse_time_to_peak = v; }, [](const S& s) { return or_default(s.pulse_time_to_peak); })
        .make_optional()
        .above(0.0)
        .at_most(1.0);
    t.quantity("pulse.delta_v", Dimension::Velocity, "triangular pulse: velocity change (area of the triangle)",
               [](S& s, double v) { s.pulse_delta_v = v; }, [](const S& s) { return or_default(s.pulse_delta_v); })
        .make_optional()
        .above(0.0)
        .at_most(100.0);
    t.choice("pulse.file", "measured pulse: CSV (first column time) or ISO-MME test, relative to the study file", {},
             [](S& s, const std::string& v) { s.pulse_file = v; }, [](const S& s) { return or_default(s.pulse_file); })
        .make_optional();
    t.choice("pulse.channel", "measured pulse: channel name (CSV) or code / number (ISO-MME); positive = deceleration", {},
             [](S& s, const std::string& v) { s.pulse_channel = v; }, [](const S& s) { return or_default(s.pulse_channel); })
        .make_optional();
    t.choice("pulse.unit", "measured pulse: unit assumed when the file gives none, g or m/s^2", {"g", "m/s^2"},
             [](S& s, const std::string& v) { s.pulse_unit = v; }, [](const S& s) { return or_default(s.pulse_unit); })
        .make_optional();
    t.quantity("pulse.pitch", Dimension::Angle, "seat pitch (default: the FAR pulse's, else 0); 60 deg for (b)(1)",
               [](S& s, double v) { s.pitch = v; }, [](const S& s) { return or_default(s.pitch); })
        .make_optional()
        .at_least(-core::pi / 2)
        .at_most(core::pi / 2);
    t.quantity("pulse.yaw", Dimension::Angle, "seat yaw (default: the FAR pulse's, else 0); must be 0: the model is planar",
               [](S& s, double v) { s.yaw = v; }, [](const S& s) { return or_default(s.yaw); })
        .make_optional()
        .at_least(-core::pi)
        .at_most(core::pi);
    t.quantity("bulkhead.distance", Dimension::Length,
               "forward bulkhead (or seat back ahead) from the seat reference point, touched by head, torso and legs "
               "(none if absent)",
               [](S& s, double v) { s.bulkhead_distance = v; }, [](const S& s) { return or_default(s.bulkhead_distance); })
        .make_optional()
        .above(0.2)
        .at_most(3.0);
    t.choice("bulkhead.padding",
             "head padding force-crush CSV (columns crush (m), force (N)), e.g. a head_impact run's "
             "force_indentation.csv, relative to the study; its loading branch is used",
             {}, [](S& s, const std::string& v) { s.bulkhead_padding = v; },
             [](const S& s) { return or_default(s.bulkhead_padding); })
        .make_optional();
    t.quantity("simulation.duration", Dimension::Time, "simulated time after the pulse onset",
               [](S& s, double v) { s.duration = v; }, [](const S& s) { return s.duration; })
        .above(0.0)
        .at_most(2.0)
        .shown_in("ms");
    t.quantity("simulation.step", Dimension::Time, "RK4 step (halving it changes HIC and lumbar load by < 1%)",
               [](S& s, double v) { s.step = v; }, [](const S& s) { return s.step; })
        .at_least(1e-6)
        .at_most(1e-3)
        .shown_in("ms");
    t.quantity("simulation.output_interval", Dimension::Time, "history sample interval, a multiple of the step",
               [](S& s, double v) { s.output_interval = v; }, [](const S& s) { return s.output_interval; })
        .above(0.0)
        .at_most(1e-3)
        .shown_in("ms");
    t.quantity("simulation.settle_time", Dimension::Time,
               "settling under gravity before the pulse (results depend slightly on it; keep it fixed when comparing)",
               [](S& s, double v) { s.settle_time = v; }, [](const S& s) { return s.settle_time; })
        .at_least(0.0)
        .at_most(2.0);
    t.quantity("quality.max_law_extrapolation", Dimension::Dimensionless,
               "a run is invalid when a contact penetration or belt strain passes its force law's data by more than "
               "this fraction of the data's range (beyond it the law is extended linearly, an estimate)",
               [](S& s, double v) { s.quality.law_extrapolation = v; },
               [](const S& s) { return s.quality.law_extrapolation; })
        .at_least(0.0)
        .at_most(10.0);
    t.quantity("quality.max_stop_overtravel", Dimension::Angle,
               "a run is invalid when a joint travels past its range-of-motion stop by more than this (the stop "
               "is an estimated stiff spring)",
               [](S& s, double v) { s.quality.stop_overtravel = v; }, [](const S& s) { return s.quality.stop_overtravel; })
        .above(0.0)
        .at_most(core::pi)
        .shown_in("deg");
    t.quantity("report.head_strike_force", Dimension::Force,
               "head contact force above which the head is striking something: the head-strike HIC is taken "
               "over that contact (FAR 25.562(c)(5))",
               [](S& s, double v) { s.quality.head_strike_force = v; }, [](const S& s) { return s.quality.head_strike_force; })
        .above(0.0)
        .shown_in("lbf");
    t.choice("report.occupant", "whose limits are checked: adult or child (default: the data set's occupant)",
             {"adult", "child"}, [](S& s, const std::string& v) { s.limits = v; }, [](const S& s) { return or_default(s.limits); })
        .make_optional();
    return t;
}

std::filesystem::path relative(const SledSetup& s, const std::string& file) {
    const std::filesystem::path p(file);
    return p.is_absolute() ? p : s.base_directory / p;
}

Dummy dummy_of(const SledSetup& s) {
    Dummy d;
    try {
        d = s.data_set == "hybrid2_50th" || s.data_set == "child_3yo" ? load_builtin_dummy(s.data_set)
                                                                        : load_dummy(relative(s, s.data_set));
    } catch (const core::ParameterError&) {
        throw;
    } catch (const Error& e) {
        refuse("occupant.data_set", e.what());
    }
    if (s.pelvis_flesh_scale != 1.0)
        for (double& f : d.segments[Pelvis].flesh.y) f *= s.pelvis_flesh_scale;
    return d;
}

Cushion user_cushion(const SledSetup& s) {
    if (!s.cushion_thickness || !s.cushion_strain || !s.cushion_stress)
        refuse("seat.cushion", "\"user\" needs seat.cushion_thickness, seat.cushion_strain and seat.cushion_stress");
    Cushion c;
    c.name = "user";
    c.thickness = *s.cushion_thickness;
    c.stress.x = *s.cushion_strain;
    c.stress.y = *s.cushion_stress;
    try {
        c.stress.validate("seat.cushion_strain / seat.cushion_stress");
    } catch (const Error& e) {
        refuse("seat.cushion_strain", e.what());
    }
    return c;
}

enum class PulseSource { None, Far, Triangle, File };

PulseSource pulse_source(const SledSetup& s) {
    std::vector<std::pair<PulseSource, std::string>> given;
    if (s.far_pulse) given.push_back({PulseSource::Far, "pulse.far"});
    if (s.pulse_peak) given.push_back({PulseSource::Triangle, "pulse.peak"});
    else if (s.pulse_time_to_peak) given.push_back({PulseSource::Triangle, "pulse.time_to_peak"});
    else if (s.pulse_delta_v) given.push_back({PulseSource::Triangle, "pulse.delta_v"});
    if (s.pulse_file) given.push_back({PulseSource::File, "pulse.file"});
    if (given.size() > 1)
        refuse(given[1].second, "give one pulse: pulse.far, or pulse.peak + time_to_peak + delta_v, or pulse.file + channel "
                                "(this one conflicts with " + given[0].second + ")");
    if (!s.pulse_file && s.pulse_channel) refuse("pulse.channel", "a channel needs pulse.file (the measured pulse's file)");
    return given.empty() ? PulseSource::None : given[0].first;
}

void set_pulse(SledSpec& spec, const SledSetup& s) {
    const bool child = spec.dummy.occupant == core::Occupant::Child3yo;
    switch (pulse_source(s)) {
        case PulseSource::Far:
            for (const auto& [name, test] : far_pulse_names())
                if (name == *s.far_pulse) spec.pulse = core::far_pulse(test);
            if (!spec.pulse) refuse("pulse.far", "\"" + *s.far_pulse + "\" is not a FAR pulse");
            break;
        case PulseSource::Triangle:
            for (const auto& [field, key] : {std::pair{&s.pulse_peak, "pulse.peak"}, std::pair{&s.pulse_time_to_peak, "pulse.time_to_peak"},
                                             std::pair{&s.pulse_delta_v, "pulse.delta_v"}})
                if (!*field)
                    refuse("pulse.peak", std::string("a triangular pulse needs pulse.peak, pulse.time_to_peak and "
                                                     "pulse.delta_v; ") + key + " is missing");
            try {
                spec.pulse = core::triangular_pulse("triangular", *s.pulse_peak, *s.pulse_time_to_peak, *s.pulse_delta_v);
            } catch (const Error& e) {
                refuse("pulse.delta_v", e.what());
            }
            break;
        case PulseSource::File: {
            if (!s.pulse_channel) refuse("pulse.file", "a measured pulse needs pulse.channel");
            try {
                const core::ChannelFile file = core::ChannelFile::open(relative(s, *s.pulse_file));
                core::TimeSeries g = core::acceleration_in_g(file.channel(*s.pulse_channel), s.pulse_unit ? *s.pulse_unit : "");
                g.unit = "g";
                spec.measured_pulse = std::move(g);
            } catch (const core::ParameterError&) {
                throw;
            } catch (const Error& e) {
                refuse("pulse.file", e.what());
            }
            spec.pulse.reset();
            spec.pitch = spec.yaw = 0.0;
            return;
        }
        case PulseSource::None:
            // No pulse given: the regulation's for the occupant (documented at pulse.far).
            spec.pulse = core::far_pulse(child ? core::FarTest::Part25_b1 : core::FarTest::Part23_b1_FirstRow);
            break;
    }
    spec.pitch = spec.pulse->pitch;
    spec.yaw = spec.pulse->yaw;
}

}  // namespace

const std::vector<std::pair<std::string, core::FarTest>>& far_pulse_names() {
    static const std::vector<std::pair<std::string, core::FarTest>> tests = {
        {"part23_b1_first_row", core::FarTest::Part23_b1_FirstRow},
        {"part23_b1_other", core::FarTest::Part23_b1_Other},
        {"part23_b2_first_row", core::FarTest::Part23_b2_FirstRow},
        {"part23_b2_other", core::FarTest::Part23_b2_Other},
        {"part25_b1", core::FarTest::Part25_b1},
        {"part25_b2", core::FarTest::Part25_b2},
    };
    return tests;
}

const core::ParameterTable<SledSetup>& sled_parameters() {
    static const core::ParameterTable<SledSetup> table = make_sled_parameters();
    return table;
}

Table padding_table(const std::filesystem::path& file) {
    Table t;
    const core::CsvTable csv = core::read_csv(file);
    const std::size_t ic = csv.column("crush"), iforce = csv.column("force");
    for (auto [i, unit] : {std::pair{ic, "m"}, std::pair{iforce, "N"}})
        if (!csv.units[i].empty() && csv.units[i] != unit)
            throw Error("column '" + csv.names[i] + "' is in " + csv.units[i] + "; give it in " + unit);
    t.x.push_back(0.0);
    t.y.push_back(0.0);
    for (std::size_t r = 0; r < csv.columns[ic].size(); ++r) {
        const double x = csv.columns[ic][r], f = csv.columns[iforce][r];
        // Deeper and harder than every point kept: a force dip of the loading branch (a stress
        // wave in the padding, a buckling cell row) is passed over, so the law is a rising curve.
        if (std::isfinite(x) && std::isfinite(f) && x > t.x.back() && f > t.y.back()) {
            t.x.push_back(x);
            t.y.push_back(f);
        }
    }
    if (t.x.size() < 2) throw Error("no crush above 0 in the file");
    return t;
}

SledSpec sled_spec(const SledSetup& s) {
    SledSpec spec;
    spec.dummy = dummy_of(s);
    try {
        spec.lumbar_model = lumbar_model(s.lumbar_model);
        if (spec.lumbar_model == LumbarModel::Flexible && !spec.dummy.lumbar_column.empty())
            spec.lumbar_column = lumbar_column_of(spec);
    } catch (const core::ParameterError&) {
        throw;
    } catch (const Error& e) {
        refuse("lumbar.model", e.what());
    }
    const bool child = spec.dummy.occupant == core::Occupant::Child3yo;
    spec.seat = default_seat(spec.dummy, s.cushion == "user" ? "rigid" : s.cushion);
    if (s.cushion == "user") {
        const Cushion c = user_cushion(s);
        for (Surface& surface : spec.seat.surfaces)
            if (surface.name == "seat_pan" || (surface.name == "seat_back" && !child)) surface.cushion = c;
    }
    if (s.bulkhead_distance) {
        std::optional<Table> padding;
        if (s.bulkhead_padding) {
            try {
                padding = padding_table(relative(s, *s.bulkhead_padding));
            } catch (const Error& e) {
                refuse("bulkhead.padding", "\"" + *s.bulkhead_padding + "\": " + std::string(e.what()) +
                                               " (expected columns crush (m) and force (N), as a head_impact run's "
                                               "force_indentation.csv)");
            }
        }
        try {
            add_bulkhead(spec.seat, *s.bulkhead_distance, padding);
        } catch (const Error& e) {
            refuse(s.bulkhead_padding ? "bulkhead.padding" : "bulkhead.distance", e.what());
        }
    } else if (s.bulkhead_padding) {
        refuse("bulkhead.padding", "a padding needs bulkhead.distance (where the bulkhead stands)");
    }
    if (s.restraint) spec.seat.restraint.kind = restraint_kind(*s.restraint);
    spec.seat.restraint.webbing = s.webbing;
    set_pulse(spec, s);
    if (s.pitch) spec.pitch = *s.pitch;
    if (s.yaw) spec.yaw = *s.yaw;
    spec.duration = s.duration;
    spec.step = s.step;
    spec.output_interval = s.output_interval;
    spec.settle_time = s.settle_time;
    spec.quality = s.quality;
    if (s.limits) spec.limits = *s.limits == "child" ? core::Occupant::Child3yo : core::Occupant::Adult50th;
    spec.validate();
    spec.parameters = s.parameters;
    parameter_set(spec);  // every override known and in its range: ParameterError keyed by its name
    return spec;
}

std::string pulse_text(const SledSetup& setup, const SledSpec& spec) {
    std::string text;
    char buf[160];
    if (spec.measured_pulse) {
        text = "measured (" + or_default(setup.pulse_file) + ", " + or_default(setup.pulse_channel) + ")";
    } else {
        const core::SledPulse& p = *spec.pulse;
        std::snprintf(buf, sizeof buf, "%s %.3g g, %.3g ms to peak, dv %.3g ft/s", p.name.c_str(), p.peak / core::standard_gravity,
                      p.time_to_peak * 1e3, p.delta_v / core::foot_in_metre);
        text = buf;
        if (pulse_source(setup) == PulseSource::None) text = p.name + " (default)";
    }
    std::snprintf(buf, sizeof buf, ", pitch %.3g deg", spec.pitch / deg);
    return text + buf;
}

}  // namespace crushpad::occupant
