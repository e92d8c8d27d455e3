// The sweep runner: failures recorded, order deterministic, resume after SIGKILL with no case
// lost, duplicated or torn.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "doe/classical_designs.hpp"
#include "doe/progress.hpp"
#include "doe/runner.hpp"
#include "doe/space_filling.hpp"

namespace crushpad::doe {
namespace {

namespace fs = std::filesystem;

std::vector<Factor> factors() {
    return {Factor::continuous("x", -1.0, 2.0, "m"), Factor::log_scaled("k", 1.0, 100.0, "N/m"),
            Factor::categorical("foam", {"rigid", "crushable"})};
}

double exact(const Case& c) {
    return c.value("x") * c.value("x") + std::log(c.value("k")) + (c.choice("foam") == "rigid" ? 1 : 2);
}

Responses model(const Case& c) {
    Responses r;
    r.scalars["y"] = exact(c);
    r.scalars["k2"] = 2.0 * c.value("k");
    return r;
}

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("crushpad_doe_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    return dir;
}

std::vector<std::string> lines_of(const fs::path& file) {
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

TEST(Runner, RecordsFailuresAndGoesOn) {
    const fs::path dir = fresh_dir("failures");
    const Design design = latin_hypercube(factors(), 20, 1);
    const Model failing = [](const Case& c) -> Responses {
        if (c.index % 5 == 3) throw Error("mesh inverted at element 7, t = 1.5 ms, \"check dt\"");
        return model(c);
    };
    SweepOptions options;
    options.directory = dir;
    options.responses = {"y", "k2"};
    int reports = 0;
    options.progress = [&reports](const Progress&) { ++reports; };
    const SweepResult r = run_sweep(design, failing, options);
    EXPECT_EQ(reports, 21);
    EXPECT_EQ(r.computed, 20);
    EXPECT_EQ(r.failed, 4);
    for (const CaseRecord& c : r.cases) {
        if (c.input.index % 5 == 3) {
            EXPECT_EQ(c.status, CaseStatus::Failed);
            EXPECT_NE(c.error.find("element 7"), std::string::npos);
        } else {
            EXPECT_EQ(c.status, CaseStatus::Ok);
            EXPECT_EQ(c.responses.scalars.at("y"), exact(c.input));
        }
    }
    // The stored table reads back the same, message (with its comma and quotes) included.
    const auto stored = read_case_table(case_table_path(dir), design.factors, options.responses);
    ASSERT_EQ(stored.size(), 20u);
    for (const CaseRecord& s : stored) {
        const CaseRecord& c = r.cases[static_cast<std::size_t>(s.input.index)];
        EXPECT_EQ(s.status, c.status);
        EXPECT_EQ(s.error, c.error);
        EXPECT_EQ(s.input.values, c.input.values);
        EXPECT_EQ(s.input.choices, c.input.choices);
        if (s.status == CaseStatus::Ok) {
            EXPECT_EQ(s.responses.scalars.at("y"), c.responses.scalars.at("y"));
        }
    }
    // A failed case has no run whose quality could be stated: its quality column reads "-".
    {
        std::ifstream in(case_table_path(dir));
        int dashes = 0;
        for (std::string line; std::getline(in, line);)
            if (line.find(",failed,") != std::string::npos) {
                EXPECT_NE(line.find(",\"-\","), std::string::npos) << line;
                EXPECT_EQ(line.find("valid"), std::string::npos) << line;
                ++dashes;
            }
        EXPECT_EQ(dashes, 4);
    }
    // A rerun reuses everything; with retry_failed only the failures are computed again.
    EXPECT_EQ(run_sweep(design, failing, options).computed, 0);
    options.retry_failed = true;
    const SweepResult retried = run_sweep(design, model, options);
    EXPECT_EQ(retried.computed, 4);
    EXPECT_EQ(retried.failed, 0);
    fs::remove_all(dir);
}

TEST(Runner, SameResultsInTheSameOrderAtAnyThreadCount) {
    const Design design = full_factorial(factors(), {7, 5, 2});
    SweepOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const SweepResult a = run_sweep(design, model, one), b = run_sweep(design, model, two);
    ASSERT_EQ(a.cases.size(), 70u);
    for (std::size_t i = 0; i < a.cases.size(); ++i) {
        EXPECT_EQ(a.cases[i].input.index, static_cast<int>(i));
        EXPECT_EQ(b.cases[i].input.index, static_cast<int>(i));
        EXPECT_EQ(a.cases[i].responses.scalars, b.cases[i].responses.scalars);
    }
}

TEST(Runner, WritesEachCasesHistories) {
    const fs::path dir = fresh_dir("histories");
    const Model with_history = [](const Case& c) {
        Responses r = model(c);
        r.histories.push_back(core::TimeSeries::uniform("head_ax", "g", 0.0, 1e-4, {0.0, c.value("x"), 1.0}));
        return r;
    };
    SweepOptions options;
    options.directory = dir;
    options.responses = {"y"};
    run_sweep(full_factorial(factors(), {3, 1, 1}), with_history, options);
    for (int i = 0; i < 3; ++i) {
        const auto channels = core::read_csv_channels(case_history_path(dir, i));
        ASSERT_EQ(channels.size(), 1u);
        EXPECT_EQ(channels[0].y[1], full_factorial(factors(), {3, 1, 1}).case_at(i).value("x"));
    }
    EXPECT_EQ(case_history_path(dir, 7).filename(), "case_0007.csv");
    fs::remove_all(dir);
}

TEST(Runner, EachCaseRunsSingleThreaded) {
    const Model inner = [](const Case&) {
        int team = 0;
#pragma omp parallel
        {
#pragma omp single
            team = omp_get_num_threads();
        }
        Responses r;
        r.scalars["team"] = team;
        return r;
    };
    SweepOptions options;
    options.threads = 2;
    for (const auto& c : run_sweep(full_factorial(factors(), {3, 2, 2}), inner, options).cases)
        EXPECT_EQ(c.responses.scalars.at("team"), 1.0);
}

TEST(Runner, RefusesATableOfAnotherDesign) {
    const fs::path dir = fresh_dir("changed");
    SweepOptions options;
    options.directory = dir;
    options.responses = {"y"};
    run_sweep(latin_hypercube(factors(), 6, 1), model, options);
    EXPECT_THROW(run_sweep(latin_hypercube(factors(), 6, 2), model, options), Error);
    options.responses = {"y", "k2"};  // another header
    EXPECT_THROW(run_sweep(latin_hypercube(factors(), 6, 1), model, options), Error);
    fs::remove_all(dir);
}

TEST(Runner, TornFinalLineIsDroppedAndItsCaseRerun) {
    const fs::path dir = fresh_dir("torn");
    const Design design = latin_hypercube(factors(), 8, 3);
    SweepOptions options;
    options.directory = dir;
    options.responses = {"y"};
    run_sweep(design, model, options);
    // Keep the header and cases 0..4, then half of case 5's line without its newline.
    auto lines = lines_of(case_table_path(dir));
    ASSERT_EQ(lines.size(), 9u);
    {
        std::ofstream out(case_table_path(dir), std::ios::trunc);
        for (int i = 0; i < 6; ++i) out << lines[static_cast<std::size_t>(i)] << '\n';
        out << lines[6].substr(0, lines[6].size() / 2);
    }
    EXPECT_EQ(read_case_table(case_table_path(dir), design.factors, options.responses).size(), 5u);
    const SweepResult r = run_sweep(design, model, options);
    EXPECT_EQ(r.reused, 5);
    EXPECT_EQ(r.computed, 3);
    const auto after = lines_of(case_table_path(dir));
    EXPECT_EQ(after.size(), 9u);
    EXPECT_EQ(read_case_table(case_table_path(dir), design.factors, options.responses).size(), 8u);
    fs::remove_all(dir);
}

// The child of the kill test: runs the sweep in the directory named by the environment.
// Disabled so it only runs when the parent asks for it.
constexpr int kill_cases = 200;  // ~1.5 s for the child on 2 threads: ample time to kill it
Design kill_design() { return sobol(factors(), kill_cases, 5); }
Responses slow_model(const Case& c) {
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
    return model(c);
}

TEST(RunnerChild, DISABLED_SweepUntilKilled) {
    const char* dir = std::getenv("CRUSHPAD_DOE_KILL_DIR");
    ASSERT_NE(dir, nullptr);
    SweepOptions options;
    options.directory = dir;
    options.responses = {"y", "k2"};
    options.threads = 2;
    run_sweep(kill_design(), slow_model, options);
}

TEST(Runner, ResumesAfterSigkillWithNoCaseLostDuplicatedOrTorn) {
    const fs::path dir = fresh_dir("kill");
    const fs::path table = case_table_path(dir);
    // fork + exec of this test binary: the child starts with a clean OpenMP runtime.
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::setenv("CRUSHPAD_DOE_KILL_DIR", dir.c_str(), 1);
        const int quiet = ::open("/dev/null", O_WRONLY);
        ::dup2(quiet, STDOUT_FILENO);
        ::execl("/proc/self/exe", "doe_tests", "--gtest_also_run_disabled_tests",
                "--gtest_filter=RunnerChild.DISABLED_SweepUntilKilled", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    // Kill it once a few cases are stored, well before the end.
    std::size_t rows_at_kill = 0;
    for (int wait = 0; wait < 2000; ++wait) {
        if (fs::exists(table)) {
            rows_at_kill = lines_of(table).size();
            if (rows_at_kill >= 12) break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the child finished before it was killed";
    const auto stored = read_case_table(table, kill_design().factors, {"y", "k2"});
    ASSERT_GE(stored.size(), 10u);
    ASSERT_LT(stored.size(), static_cast<std::size_t>(kill_cases));

    SweepOptions options;
    options.directory = dir;
    options.responses = {"y", "k2"};
    const SweepResult r = run_sweep(kill_design(), model, options);  // same values, no sleep
    EXPECT_EQ(r.reused, static_cast<int>(stored.size()));
    EXPECT_EQ(r.reused + r.computed, kill_cases);
    EXPECT_EQ(r.failed, 0);

    // Every line whole, every index exactly once, every value what the model gives.
    const auto lines = lines_of(table);
    EXPECT_EQ(lines.size(), static_cast<std::size_t>(kill_cases) + 1);
    const auto all = read_case_table(table, kill_design().factors, options.responses);
    ASSERT_EQ(all.size(), static_cast<std::size_t>(kill_cases));
    std::map<int, int> seen;
    for (const auto& c : all) {
        ++seen[c.input.index];
        EXPECT_EQ(c.responses.scalars.at("y"), exact(kill_design().case_at(c.input.index)));
    }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(kill_cases));
    for (const auto& [index, count] : seen) EXPECT_EQ(count, 1) << "case " << index;
    fs::remove_all(dir);
}

TEST(Progress, PlainLinesWhenNotATerminal) {
    std::FILE* file = std::tmpfile();
    ASSERT_NE(file, nullptr);
    SweepOptions options;
    options.threads = 1;
    options.progress = progress_printer(file);
    run_sweep(full_factorial(factors(), {2, 2, 1}), model, options);
    std::rewind(file);
    std::string text(4096, '\0');
    text.resize(std::fread(text.data(), 1, text.size(), file));
    std::fclose(file);
    EXPECT_NE(text.find("sweep: 4 cases"), std::string::npos) << text;
    EXPECT_NE(text.find("4/4 done, 0 failed"), std::string::npos) << text;
}

}  // namespace
}  // namespace crushpad::doe
