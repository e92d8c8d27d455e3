#pragma once
// A sled test as a study states it: which occupant, which seat cushion and restraint, which
// pulse, the simulation settings and named model parameter overrides. Every field is declared
// once, with its study key, unit, default, range and documentation, in sled_parameters(); a study,
// a DOE case or an optimizer sets it by key, in SI. sled_spec() lays it out as the SledSpec the
// model runs (loading the data set and the files it names).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/parameter_table.hpp"
#include "occupant/sled_spec.hpp"

namespace crushpad::occupant {

struct SledSetup {
    /// hybrid2_50th, child_3yo, or an occupant data file (TOML), relative to base_directory
    /// [occupant.data_set]
    std::string data_set = "hybrid2_50th";
    /// Multiplies the pelvis flesh's force-penetration law of the data set (every pelvis contact:
    /// seat pan, seat back, bulkhead): for calibration of the [EST] child pelvis flesh, which
    /// has no published source [occupant.pelvis_flesh_scale]
    double pelvis_flesh_scale = 1.0;
    std::filesystem::path base_directory;  ///< where relative file names are read from (the study's folder)
    /// bushing or flexible: the lumbar spine model [lumbar.model]
    std::string lumbar_model = "bushing";

    std::optional<std::string> restraint;  ///< none, lap_belt, 4_point, 5_point; none given: the seat's [restraint.kind]
    std::string webbing = "polyester";     ///< [restraint.webbing]
    std::string cushion = "rigid";         ///< rigid, baseline, soft, or user [seat.cushion]
    // A user cushion (cushion = "user"): thickness and compressive stress-strain table.
    std::optional<double> cushion_thickness;            ///< m [seat.cushion_thickness]
    std::optional<std::vector<double>> cushion_strain;  ///< [seat.cushion_strain]
    std::optional<std::vector<double>> cushion_stress;  ///< Pa [seat.cushion_stress]

    // The pulse: one of a FAR pulse, a triangle, or a measured file. None: the FAR pulse of the
    // occupant (23.562(b)(1) first row for the adult, 25.562(b)(1) for the child).
    std::optional<std::string> far_pulse;         ///< [pulse.far]
    std::optional<double> pulse_peak;             ///< m/s^2 [pulse.peak]
    std::optional<double> pulse_time_to_peak;     ///< s [pulse.time_to_peak]
    std::optional<double> pulse_delta_v;          ///< m/s [pulse.delta_v]
    std::optional<std::string> pulse_file;        ///< CSV or ISO-MME, relative to base_directory [pulse.file]
    std::optional<std::string> pulse_channel;     ///< [pulse.channel]
    std::optional<std::string> pulse_unit;        ///< g or m/s^2, when the file gives none [pulse.unit]
    std::optional<double> pitch;                  ///< rad; default the FAR pulse's, else 0 [pulse.pitch]
    std::optional<double> yaw;                    ///< rad; must be 0 [pulse.yaw]

    std::optional<double> bulkhead_distance;      ///< m [bulkhead.distance]
    std::optional<std::string> bulkhead_padding;  ///< force-crush CSV, relative to base_directory [bulkhead.padding]

    double duration = 0.25;         ///< s [simulation.duration]
    double step = 1e-4;             ///< s [simulation.step]
    double output_interval = 1e-4;  ///< s [simulation.output_interval]
    double settle_time = 0.3;       ///< s [simulation.settle_time]

    /// adult or child: whose injury limits are checked (default: the data set's occupant) [report.occupant]
    std::optional<std::string> limits;

    /// Run-quality limits [quality.max_law_extrapolation, quality.max_stop_overtravel] and the
    /// head-strike threshold [report.head_strike_force]
    SledQualityLimits quality;

    /// Named model parameter overrides (SI): "lumbar.axial_stiffness", "seat_pan.stiffness_scale"...
    std::map<std::string, double> parameters;
};

/// Every sled input but the named model parameters (their list depends on the seat and restraint
/// built: parameter_set()).
const core::ParameterTable<SledSetup>& sled_parameters();

/// The spec the model runs: the data set loaded, the seat laid out with its cushion, bulkhead and
/// restraint, the pulse made or read, the parameter overrides checked against parameter_set().
/// Throws core::ParameterError keyed by the study key at fault ("pulse.yaw", "seat.cushion",
/// "bulkhead.padding", the parameter's name...).
SledSpec sled_spec(const SledSetup& setup);

/// The pulse in words, for reports ("part23_b1_first_row 19 g, 50 ms to peak, dv 31 ft/s, pitch 60 deg").
std::string pulse_text(const SledSetup& setup, const SledSpec& spec);

/// The FAR pulse names a study uses: part23_b1_first_row ... part25_b2.
const std::vector<std::pair<std::string, core::FarTest>>& far_pulse_names();

/// The padding force-crush curve of a CSV with columns crush (m) and force (N), e.g. a head_impact
/// run's force_indentation.csv: its loading branch (each sample deeper and harder than every
/// earlier one kept: force dips are passed over), from (0, 0). Error saying what the file lacks.
Table padding_table(const std::filesystem::path& file);

}  // namespace crushpad::occupant
