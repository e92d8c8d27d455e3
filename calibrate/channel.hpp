#pragma once
// What a fitted parameter is, what a compared channel is (its label, the model history and the test
// channel it is set against, and how the two are treated), and what a scalar target is. Shared by the prepared problem (residuals.hpp) and the report
// (report.hpp), so a report carries the descriptions the fit used, not a copy made field by field.
#include <string>

namespace crushpad::calibrate {

/// A fitted parameter's identity: shared by the resolved problem and the estimate it gives.
struct ParameterDescription {
    std::string name;        ///< the key, or "<experiment>.time_offset"
    std::string unit;        ///< SI unit ("N/m", "s", "" for a number)
    double start = 0.0;      ///< SI
    bool log_scale = false;  ///< fitted as ln(value)
    bool time_offset = false;
    std::string derivative;  ///< how the residuals are differentiated with respect to it
};

struct ChannelDescription {
    std::string name, history, unit;  ///< label, model history, its unit (the comparison's)
    std::string test_channel, test_unit, source;  ///< as read: selector, file unit, file
    double cfc = 0.0;                 ///< class applied (0 none)
    bool filter_test = false, filter_model = false;
    double scale = 1.0, weight = 1.0;
};

/// What of the model a scalar target is.
enum class TargetKind {
    Response,  ///< a scalar response of the model ("hic", "lumbar_lb", "head_excursion_in")
    Peak,      ///< the peak of a model history within the experiment's window
    Hic,       ///< HIC of a model history (an acceleration), with a window cap
};

/// A scalar target's identity: shared by the prepared problem and the report.
struct TargetDescription {
    std::string name;                        ///< label (the response's when the experiment gives none)
    TargetKind kind = TargetKind::Response;
    std::string response;                    ///< response or history name
    std::string unit;                        ///< unit of the target's value
};

}  // namespace crushpad::calibrate
