#pragma once
// Helpers of the studies tests: a temporary directory, the CLI run in-process, pulse fixtures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/time_series.hpp"
#include "studies/runner/cli/cli.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies::testing {

/// A fresh directory removed at the end of the test.
class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("crushpad_studies_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }

private:
    std::filesystem::path path_;
};

struct CliResult {
    int code = 0;
    std::string out, err;
};

inline CliResult cli(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    const int code = run_cli(args, out, err);
    return {code, out.str(), err.str()};
}

/// A rectangular pulse of `level` from t0 for `length` s, sampled at dt, zero elsewhere, over
/// [0, span]: the trapezoid integral of the samples is exactly level*length.
inline core::TimeSeries rectangular_pulse(const std::string& name, const std::string& unit, double level,
                                          double length, double dt = 1e-4, double t0 = 0.01, double span = 0.1) {
    const auto n = static_cast<std::size_t>(span / dt + 0.5) + 1;
    const auto i0 = static_cast<std::size_t>(t0 / dt + 0.5);
    const auto i1 = i0 + static_cast<std::size_t>(length / dt + 0.5);
    std::vector<double> y(n, 0.0);
    for (std::size_t i = i0; i <= i1 && i < n; ++i) y[i] = level;
    return core::TimeSeries::uniform(name, unit, 0.0, dt, std::move(y));
}

inline std::string read_text(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
}

/// The reference data directory, or "" (the test should GTEST_SKIP).
inline std::filesystem::path reference_dir() {
    const std::filesystem::path dir = CRUSHPAD_REFERENCE_DIR;
    return std::filesystem::exists(dir) ? dir : std::filesystem::path();
}

/// A committed study run once through the CLI into a temporary folder (for a suite's
/// SetUpTestSuite): its exit code, console text and, when it ran, its summary.json.
struct CommittedRun {
    std::filesystem::path dir;
    int code = -1;
    std::string out;
    nlohmann::json summary;
};

inline CommittedRun run_committed_study(const std::string& study_file, const std::string& tag) {
    CommittedRun run;
    run.dir = std::filesystem::temp_directory_path() / ("crushpad_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(run.dir);
    const CliResult r = cli({"run", study_file, "--out", (run.dir / "out").string()});
    run.code = r.code;
    run.out = r.out + r.err;
    if (r.code == 0) run.summary = nlohmann::json::parse(read_text(run.dir / "out/summary.json"));
    return run;
}

/// Expects the study `text` (read as bad.toml) to be refused with every one of `parts` in the message.
inline void expect_study_refused(const std::string& text, const std::vector<std::string>& parts) {
    try {
        load_study_text(text, "bad.toml");
        ADD_FAILURE() << "accepted:\n" << text;
    } catch (const Error& e) {
        const std::string what = e.what();
        for (const std::string& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
    }
}

}  // namespace crushpad::studies::testing
