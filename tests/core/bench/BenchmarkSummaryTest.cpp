// The benchmark's pure parts: the trial list, the table's statistics, the CSV and JSON forms.
#include "bench/BenchmarkConfig.h"
#include "bench/BenchmarkReport.h"
#include "bench/CellSummary.h"
#include "io/FileIo.h"
#include "io/JsonReader.h"
#include "io/LocatedError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <tuple>

using namespace hbf;
using namespace hbf::bench;

namespace {

BenchmarkConfig someConfig() {
    BenchmarkConfig c;
    c.files = {"a/p1_tunnel.json", "b/sussman.json"};
    c.heuristics = {"ff", "zero", "add"};
    c.searches = {"gbfs", "hill"};
    c.trialsPerCell = 4;
    c.seedBase = 7;
    return c;
}

Trial trial(const std::string& heuristic, TrialStatus status, double time, std::int64_t length,
            std::int64_t visited) {
    Trial t = Trial::planned(0, "p", heuristic, "gbfs", 1);
    t.status = status;
    t.timeS = time;
    t.length = length;
    t.visited = visited;
    return t;
}

}  // namespace

TEST(BenchmarkTrials, ExpansionIsEveryCombinationInTableOrderAndDeterministic) {
    const BenchmarkConfig c = someConfig();
    const std::vector<Trial> a = expandTrials(c);
    ASSERT_EQ(a.size(), 2u * 3u * 2u * 4u);
    std::set<std::tuple<std::size_t, std::string, std::string, std::uint64_t>> distinct;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Trial& t = a[i];
        // Files, then heuristics, then searches, then seeds: index = ((f*3 + h)*2 + s)*4 + k.
        EXPECT_EQ(t.file, i / 24);
        EXPECT_EQ(t.heuristic, c.heuristics[(i / 8) % 3]);
        EXPECT_EQ(t.search, c.searches[(i / 4) % 2]);
        EXPECT_EQ(t.seed, 7u + i % 4);
        EXPECT_EQ(t.problem, t.file == 0 ? "p1_tunnel" : "sussman");
        EXPECT_EQ(t.status, TrialStatus::Pending);
        distinct.insert({t.file, t.heuristic, t.search, t.seed});
    }
    EXPECT_EQ(distinct.size(), a.size());
    const std::vector<Trial> b = expandTrials(c);
    ASSERT_EQ(b.size(), a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].file, b[i].file);
        EXPECT_EQ(a[i].heuristic, b[i].heuristic);
        EXPECT_EQ(a[i].search, b[i].search);
        EXPECT_EQ(a[i].seed, b[i].seed);
    }
}

TEST(BenchmarkTrials, AConfigThatRunsNothingOrIsOutOfRangeIsRefused) {
    auto refused = [](auto change) {
        BenchmarkConfig c = someConfig();
        change(c);
        EXPECT_THROW(expandTrials(c), std::invalid_argument);
    };
    refused([](BenchmarkConfig& c) { c.files.clear(); });
    refused([](BenchmarkConfig& c) { c.heuristics.clear(); });
    refused([](BenchmarkConfig& c) { c.searches.clear(); });
    refused([](BenchmarkConfig& c) { c.trialsPerCell = 0; });
    refused([](BenchmarkConfig& c) { c.timeoutS = 0; });
    refused([](BenchmarkConfig& c) { c.timeoutS = std::nan(""); });
    refused([](BenchmarkConfig& c) { c.jobs = 0; });
    refused([](BenchmarkConfig& c) { c.jobs = BenchmarkConfig::kMaxJobs + 1; });
}

TEST(BenchmarkTrials, GraceDefaultsToTheDeclaredShareOfTheBudget) {
    BenchmarkConfig c;
    c.timeoutS = 60;
    EXPECT_DOUBLE_EQ(c.grace(), BenchmarkConfig::kGraceBaseS + BenchmarkConfig::kGraceShare * 60);
    c.graceS = 0.5;
    EXPECT_DOUBLE_EQ(c.grace(), 0.5);
}

TEST(BenchmarkSummary, MedianAndMedianAbsoluteDeviation) {
    EXPECT_TRUE(std::isnan(median({})));
    EXPECT_TRUE(std::isnan(medianAbsoluteDeviation({})));
    EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2);
    EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
    EXPECT_DOUBLE_EQ(median({5}), 5);
    // The median of {1, 2, 3, 10} is 2.5; the deviations {1.5, 0.5, 0.5, 7.5} have median 1.
    EXPECT_DOUBLE_EQ(medianAbsoluteDeviation({1, 2, 3, 10}), 1.0);
    EXPECT_DOUBLE_EQ(medianAbsoluteDeviation({7, 7, 7}), 0.0);
}

TEST(BenchmarkSummary, SuccessRateAndMediansAreOverTheValidPlansOnly) {
    std::vector<Trial> trials = {
        trial("ff", TrialStatus::Solved, 1.0, 10, 100),
        trial("ff", TrialStatus::Solved, 3.0, 12, 300),
        trial("ff", TrialStatus::Solved, 2.0, 14, 200),
        trial("ff", TrialStatus::Invalid, 0.1, 2, 5),      // not a success, and counted
        trial("ff", TrialStatus::Timeout, 60.0, 0, 9999),  // not a success
        trial("zero", TrialStatus::Crash, 0.2, -1, -1),
        trial("zero", TrialStatus::Killed, 70.0, -1, -1),
        trial("zero", TrialStatus::Pending, Trial::kNoValue, -1, -1),  // not run: in no count
    };
    const std::vector<CellSummary> cells = summarize(trials);
    ASSERT_EQ(cells.size(), 2u);
    const CellSummary& ff = cells[0];
    EXPECT_EQ(ff.heuristic, "ff");
    EXPECT_EQ(ff.trials, 5);
    EXPECT_EQ(ff.successes, 3);
    EXPECT_DOUBLE_EQ(ff.successRate(), 0.6);
    EXPECT_EQ(ff.invalid, 1);
    EXPECT_EQ(ff.failed, 0);
    EXPECT_DOUBLE_EQ(ff.timeMedian, 2.0);
    EXPECT_DOUBLE_EQ(ff.timeMad, 1.0);
    EXPECT_DOUBLE_EQ(ff.lengthMedian, 12.0);
    EXPECT_DOUBLE_EQ(ff.lengthMad, 2.0);
    EXPECT_DOUBLE_EQ(ff.visitedMedian, 200.0);
    const CellSummary& zero = cells[1];
    EXPECT_EQ(zero.trials, 2);
    EXPECT_EQ(zero.successes, 0);
    EXPECT_EQ(zero.failed, 2);
    EXPECT_DOUBLE_EQ(zero.successRate(), 0.0);
    EXPECT_TRUE(std::isnan(zero.timeMedian));
    EXPECT_TRUE(std::isnan(zero.lengthMad));
}

TEST(BenchmarkReport, TheCsvHeaderIsTheDocumentedOne) {
    // docs/cli.md and the files already written by `hbf bench --csv` name these columns.
    EXPECT_EQ(trialsCsvHeader(),
              "problem,heuristic,search,seed,status,time_s,length,visited,expanded,samples,"
              "collision_checks,motion_share,wall_s,params");
}

TEST(BenchmarkReport, CsvRowsReadBackAsWritten) {
    std::vector<Trial> trials = {trial("ff", TrialStatus::Solved, 0.125, 7, 42),
                                 trial("zero", TrialStatus::Crash, 0.5, -1, -1)};
    trials[0].seed = 3;
    trials[0].collisionChecks = 1234;
    trials[0].motionShare = 0.25;
    trials[0].wallS = 0.75;
    const std::string path = ::testing::TempDir() + "bench-rows.csv";
    io::writeFileAtomically(path, trialsCsv(trials));
    const std::vector<Trial> back = readTrialsCsv(path);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].heuristic, "ff");
    EXPECT_EQ(back[0].seed, 3u);
    EXPECT_EQ(back[0].status, TrialStatus::Solved);
    EXPECT_DOUBLE_EQ(back[0].timeS, 0.125);
    EXPECT_EQ(back[0].length, 7);
    EXPECT_EQ(back[0].visited, 42);
    EXPECT_EQ(back[0].collisionChecks, 1234);
    EXPECT_EQ(back[0].samples, -1);  // an empty cell: no value
    EXPECT_DOUBLE_EQ(back[0].motionShare, 0.25);
    EXPECT_EQ(back[1].status, TrialStatus::Crash);
    EXPECT_EQ(back[1].length, -1);
    std::filesystem::remove(path);
}

TEST(BenchmarkReport, ACsvThatIsNotBenchRowsNamesItsLineAndField) {
    const std::string path = ::testing::TempDir() + "bench-bad.csv";
    io::writeFileAtomically(path, "a,b\n");
    try {
        readTrialsCsv(path);
        FAIL() << "a foreign header was accepted";
    } catch (const io::LocatedError& e) {
        EXPECT_EQ(e.line(), 1u);
        EXPECT_EQ(e.field(), "header");
    }
    io::writeFileAtomically(path, trialsCsvHeader() + "\np,ff,gbfs,1,solved,x,,,,,,,,\n");
    try {
        readTrialsCsv(path);
        FAIL() << "'x' was read as a time";
    } catch (const io::LocatedError& e) {
        EXPECT_EQ(e.line(), 2u);
        EXPECT_EQ(e.column(), 20u);  // where the cell starts
        EXPECT_EQ(e.field(), "time_s");
        EXPECT_NE(std::string(e.what()).find("'x' is not a number"), std::string::npos);
    }
    std::filesystem::remove(path);
}

TEST(BenchmarkReport, JsonHasTheRowsAndTheTableWithNullsForMissingValues) {
    BenchmarkConfig c = someConfig();
    BenchmarkResult r;
    r.trials = {trial("ff", TrialStatus::Solved, 1.5, 9, 30),
                trial("ff", TrialStatus::Crash, 0.1, -1, -1)};
    r.trials[1].message = "killed by signal 11";
    r.summary = summarize(r.trials);
    const io::JsonValue root = io::parseJson(benchmarkJson(c, r));
    ASSERT_TRUE(root.find("trials") && root.find("summary"));
    const io::JsonValue& rows = *root.find("trials");
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].find("status")->stringValue(), "solved");
    EXPECT_EQ(rows[0].find("file")->stringValue(), "a/p1_tunnel.json");
    EXPECT_TRUE(rows[1].find("length")->isNull());
    EXPECT_EQ(rows[1].find("message")->stringValue(), "killed by signal 11");
    EXPECT_EQ(root.find("summary")->operator[](0).find("success_rate")->numberValue(), 0.5);
    EXPECT_EQ(root.find("trials_per_cell")->numberValue(), 4);
}
