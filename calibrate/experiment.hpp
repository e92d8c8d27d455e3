#pragma once
// One test to calibrate against (or to predict): which model runs it, with which fixed settings,
// which test channels are compared with which model histories, and which scalar targets (peaks,
// HIC, any model response) are known only as numbers, as for the seed's tables.
//
//   calibrate::Experiment e;
//   e.name = "19g";
//   e.model = std::make_shared<occupant::SledModel>(setup, "19 g");
//   e.test_file = "tests/19g/test.mme";            // or e.test_data = {...} built in code
//   calibrate::ChannelSpec c;
//   c.test_channel = "11LUSP0000H2FOZD";            // ISO-MME code (or number, or CSV column)
//   c.history = "lumbar_compression_lbf";           // the model history it is compared with
//   e.channels.push_back(c);
//   calibrate::ScalarTarget hic;
//   hic.response = "hic";
//   hic.value = 97.7;
//   e.targets.push_back(hic);
//
// A channel's test samples are converted to the model history's unit, filtered with the channel's
// CFC class (SAE J211-1 defaults by quantity, or as the study says) and sampled on the common
// comparison grid; the model history goes through the same filter and the same grid, optionally
// shifted by the experiment's time offset (model time + offset = test time).
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "calibrate/channel.hpp"
#include "core/model.hpp"
#include "core/time_series.hpp"

namespace crushpad::calibrate {

/// A test channel compared, sample by sample, with a model history.
struct ChannelSpec {
    std::string name;          ///< label in reports and file names; "" = the history's name
    std::string test_channel;  ///< the test's channel: CSV column name, ISO-MME code or number
    std::string history;       ///< the model history it maps to ("head_ar_g", "lumbar_compression_lbf")
    /// The test channel's unit when the file gives none ("" = the file's; a file without a unit
    /// and no unit here is an error). A unit that contradicts the file's is an error too.
    std::string test_unit;
    /// CFC class applied to test and model alike: nullopt = the J211 default of the history
    /// (j211_cfc), 0 = no filter.
    std::optional<double> cfc;
    /// Filter the test samples: nullopt = yes, unless the ISO-MME channel code says the file's
    /// samples are already filtered at this class; false for data filtered elsewhere.
    std::optional<bool> filter_test;
    /// Filter the model history too (default). False when the model already reports the history
    /// filtered at this class (occupant::SledModel filters its channels at the J211 classes), so
    /// that it is not filtered twice.
    bool filter_model = true;
    /// Residual scale in the history's unit: nullopt = the largest |test value| in the window.
    std::optional<double> scale;
    double weight = 1.0;  ///< > 0; multiplies the channel's share of the cost
    /// Comparison window (s, test time); nullopt = the experiment's.
    std::optional<double> t_begin, t_end;
};

enum class PeakSense { Max, Min, Abs };

/// A value known only as a number (a table entry): one residual.
struct ScalarTarget {
    std::string name;                       ///< label; "" = the response's
    TargetKind kind = TargetKind::Response;
    std::string response;                   ///< Response: response name; Peak, Hic: history name
    double value = 0.0;                     ///< the target, in `unit`
    std::string unit;                       ///< unit of value; "" = the model's unit of it
    PeakSense sense = PeakSense::Max;       ///< Peak only
    double hic_window = std::numeric_limits<double>::infinity();  ///< Hic only: s (0.036, 0.015)
    double cfc = 0.0;                       ///< Peak, Hic: CFC class applied first (0 = none)
    std::optional<double> scale;            ///< residual scale in `unit`; nullopt = |value|
    double weight = 1.0;                    ///< > 0
};

/// An unknown shift between test and model time: model time + offset = test time.
struct TimeOffset {
    bool fit = false;      ///< fitted (only for fitted experiments); else held at `value`
    double value = 0.0;    ///< s: the start value, or the fixed value
    double lower = -0.005, upper = 0.005;  ///< s, bounds when fitted
};

/// A test channel as read: its samples in the file's unit.
struct TestChannel {
    std::string selector;             ///< as ChannelSpec::test_channel names it
    core::TimeSeries series;          ///< unit from the file ("" when it gives none)
    std::optional<double> prefiltered_cfc;  ///< ISO-MME: the class the code's letter says
    std::string source;               ///< file it came from ("" for data built in code)
};

struct Experiment {
    std::string name;                           ///< file-safe label ("19g_lap_belt")
    std::shared_ptr<const core::Model> model;   ///< runs this test (its own pulse, restraint...)
    core::ParameterPoint fixed;                 ///< settings of this test that are not fitted
    std::filesystem::path test_file;            ///< CSV or ISO-MME; "" when test_data is given
    std::vector<TestChannel> test_data;         ///< filled by load_test_data, or given in code
    std::vector<ChannelSpec> channels;
    std::vector<ScalarTarget> targets;
    /// Comparison window (s, test time): nullopt = where test and model records overlap.
    std::optional<double> t_begin, t_end;
    /// Comparison grid step (s): nullopt = the model history's sample interval.
    std::optional<double> dt;
    TimeOffset offset;
};

/// Reads the channels the experiment's ChannelSpecs name from its test_file into test_data
/// (keeping channels already there). Errors name the file and the channel: a missing file or
/// channel (listing those present), a truncated file, a missing time reference.
void load_test_data(Experiment& experiment);

/// The SAE J211-1 channel class for a history, by the quantity its name says: head and pelvis
/// accelerations 1000, chest (thorax) accelerations 180, lumbar, neck and femur loads 600, belt,
/// harness and sled 60; displacements (head excursion), angles and anything else 0 (no filter).
double j211_cfc(std::string_view history);

/// The factor that converts a value in unit `from` to unit `to` (value_to = factor * value_from):
/// Error naming both units when they measure different quantities or one is unknown. "" is a
/// dimensionless unit.
double unit_factor(const std::string& from, const std::string& to);

}  // namespace crushpad::calibrate
