// Sweeps: the sweep file's reading (product, zip, ranges, errors) and the hexswarm binary's sweep, job
// and gather as a user runs them: results equal to `hexswarm run`'s, resumption after SIGKILL, GNU
// parallel giving the same runs.csv as the local engine, and bad files refused with nothing written.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "helpers.hpp"
#include "hexswarm/io/sweep.hpp"
#include "hexswarm/io/sweep_reader.hpp"
#include "hexswarm/io/trace.hpp"

namespace fs = std::filesystem;
using hexswarm::testing::hexswarm_cli;
using hexswarm::testing::Outcome;
using hexswarm::testing::scratch;
using hexswarm::testing::slurp;

namespace hexswarm {
namespace {

const std::string kSource = HEXSWARM_SOURCE_DIR;
const std::string kBinary = HEXSWARM_BINARY;
const std::vector<std::string> kLevels = {"grid", "motion"};

const std::string kBase = R"(
name: base
seed: 7
map: {width: 10, height: 10}
robots: {count: 4}
)";

// A sweep file in a scratch directory beside its base scenario (base.yaml), read.
SweepSpec sweep_from(const std::string& body, const std::string& name = "sweep") {
  const fs::path dir = scratch(name);
  fs::create_directories(dir);
  std::ofstream(dir / "base.yaml") << kBase;
  std::ofstream(dir / "cells.yaml") << "map: {width: 10, height: 10}\nrobots:\n  {count: 2, start: [[0, 0], [5, 0]]}\n";
  std::ofstream(dir / "s.yaml") << body;
  return read_sweep((dir / "s.yaml").string(), testing::components(), kLevels);
}

std::string error_of(const std::string& body) {
  try {
    sweep_from(body, "error");
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    // Say the file by its name only, so that expectations do not hold the scratch path.
    const auto at = msg.find("s.yaml");
    return at == std::string::npos ? msg : msg.substr(at);
  }
  return "";
}

TEST(SweepFile, AxesCombineAsAProductFirstAxisSlowest) {
  const SweepSpec s = sweep_from(
      "sweep:\n  scenario: base.yaml\n  axes:\n    robots.count: [2, 3]\n    comm.range: {from: 1, to: 3, step: 1}\n"
      "  runs: 2\n");
  ASSERT_EQ(s.points.size(), 6U);
  EXPECT_EQ(s.axes, (std::vector<std::string>{"robots.count", "comm.range"}));
  EXPECT_EQ(s.points[0].axis_values, (std::vector<std::string>{"2", "1"}));
  EXPECT_EQ(s.points[2].axis_values, (std::vector<std::string>{"2", "3"}));
  EXPECT_EQ(s.points[3].axis_values, (std::vector<std::string>{"3", "1"}));
  EXPECT_EQ(s.points[5].scenario.robot_count(), 3);
  EXPECT_EQ(s.points[5].scenario.comm.range, 3);
  EXPECT_EQ(s.strategies, (std::vector<std::string>{"gebea"}));  // the scenario's own
  EXPECT_EQ(s.levels, (std::vector<std::string>{"grid"}));
  EXPECT_EQ(s.runs, 2);
}

TEST(SweepFile, ZippedAxesMoveTogether) {
  const SweepSpec s = sweep_from(
      "sweep:\n  scenario: base.yaml\n  axes:\n    map.width: [10, 20]\n    robots.count: [2, 3, 4]\n"
      "    map.height: [10, 20]\n  zip: [[map.width, map.height]]\n");
  ASSERT_EQ(s.points.size(), 6U);
  for (const SweepPoint& p : s.points) EXPECT_EQ(p.scenario.width, p.scenario.height);
  EXPECT_EQ(s.points[3].axis_values, (std::vector<std::string>{"20", "2", "20"}));
}

TEST(SweepFile, RangesOfRealsAndListValuesAreWrittenAsInTheFile) {
  const SweepSpec s = sweep_from(
      "sweep:\n  scenario: base.yaml\n  axes:\n    comm.loss: {from: 0.0, to: 0.3, step: 0.1}\n"
      "    map.explore_time: [[1, 10], [1, 30]]\n");
  ASSERT_EQ(s.points.size(), 8U);
  EXPECT_EQ(s.points[6].axis_values, (std::vector<std::string>{"0.3", "[1, 10]"}));
  EXPECT_DOUBLE_EQ(s.points[6].scenario.comm.loss, 0.3);
  EXPECT_EQ(s.points[7].scenario.explore_max, 30);
}

TEST(SweepFile, AnInlineScenarioIsReadWithTheSweepFilesLines) {
  const SweepSpec s = sweep_from(
      "sweep:\n  scenario:\n    map: {width: 6, height: 6}\n    robots: {count: 2}\n  axes:\n    seed: [1, 2]\n");
  ASSERT_EQ(s.points.size(), 2U);
  EXPECT_EQ(s.points[1].scenario.seed, 2U);
  EXPECT_EQ(error_of("sweep:\n  scenario:\n    map: {width: 6, height: 6}\n    robots: {count: 99}\n"),
            "s.yaml:4:13: error: robots.count: 99 robots do not fit on 36 passable cells");
}

TEST(SweepFile, BadFilesAreNamedWithLineColumnAndKey) {
  EXPECT_EQ(error_of("sweep:\n  scenario: base.yaml\n  axes:\n    robots.cont: [2]\n"),
            "s.yaml:4:19: error: robots.cont: unknown key 'cont'; did you mean 'count'?");
  EXPECT_EQ(error_of("sweep:\n  scenario: base.yaml\n  axes:\n    robots.count: []\n"),
            "s.yaml:4:19: error: sweep.axes.robots.count: an axis needs at least one value");
  EXPECT_EQ(error_of("sweep:\n  scenario: base.yaml\n  axes:\n    comm.range: [1, 2, 99]\n"),
            "s.yaml:4:24: error: comm.range: must be between 1 and 64, got 99");
  EXPECT_EQ(error_of("sweep:\n  scenario: base.yaml\n  axes:\n    comm.range: [1, 2]\n    comm.loss: [0, 0.1, 0.2]\n"
                     "  zip: [[comm.range, comm.loss]]\n"),
            "s.yaml:6:9: error: sweep.zip: zips axes of different lengths: comm.range has 2 values, comm.loss has 3");
  EXPECT_EQ(error_of("sweep:\n  scenario: base.yaml\n  strategies: [gebea, frontiers]\n"),
            "s.yaml:3:23: error: sweep.strategies: unknown value 'frontiers'; did you mean 'frontier'?");
  EXPECT_EQ(error_of("sweep:\n  scenario: base.yaml\n  runz: 3\n"),
            "s.yaml:3:3: error: sweep.runz: unknown key 'runz'; did you mean 'runs'?");
  EXPECT_EQ(error_of("sweep:\n  scenario: missing.yaml\n").substr(0, 46),
            "s.yaml:2:13: error: sweep.scenario: no scenari");
  EXPECT_EQ(error_of("sweep:\n  scenario: base.yaml\n  axes:\n    robots: [{count: 2}]\n    robots.count: [3]\n"),
            "s.yaml:5:5: error: sweep.axes.robots.count: overlaps the axis 'robots'");
  // A value that breaks a key it does not set (a start cell no longer on the map): the point is named.
  EXPECT_EQ(error_of("sweep:\n  scenario: cells.yaml\n  axes:\n    map.width: [10, 3]\n"),
            "s.yaml: error: at map.width=3: " + scratch("error").string() +
                "/cells.yaml:3:31: error: robots.start: must be between 0 and 2, got 5");
}

// ---- the binary ----



const std::string kSmall = kSource + "/tests/sweeps/small.yaml";

// RFC 4180 rows: fields split at commas outside quotes, "" inside quotes a quote.
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
    } else if (c == '\n') {
      row.push_back(field);
      rows.push_back(row);
      row.clear();
      field.clear();
    } else {
      field += c;
    }
  }
  return rows;
}

// summary.json's scalars by dotted path, as a reader of runs.csv expects them.
void scalars(const nlohmann::ordered_json& j, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (const auto& [key, value] : j.items()) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object())
      scalars(value, path, out);
    else if (value.is_string())
      out[path] = value.get<std::string>();
    else if (!value.is_array())
      out[path] = value.dump();
  }
}

TEST(SweepCli, EveryRowOfRunsCsvIsWhatRunGivesForThatJob) {
  const fs::path dir = scratch("sweep_local");
  const Outcome o = hexswarm_cli("sweep " + kSmall + " --out " + dir.string());
  ASSERT_EQ(o.code, 0) << o.err;
  const auto rows = csv_rows(slurp(dir / "runs.csv"));
  ASSERT_EQ(rows.size(), 1U + 2 * 2 * 2 * 3);
  const auto& header = rows.front();
  ASSERT_EQ(std::vector<std::string>(header.begin(), header.begin() + 6),
            (std::vector<std::string>{"job", "strategy", "level", "seed", "robots.count", "map.explore_time"}));
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    const fs::path out = scratch("sweep_run");
    const std::string args = "run " + kSource + "/scenarios/paper_fig4.yaml --set map.width=12 --set map.height=12 " +
                             "--set robots.count=" + row[4] + " --set 'map.explore_time=" + row[5] + "' --strategy " +
                             row[1] + " --level " + row[2] + " --seed " + row[3] + " --out " + out.string();
    ASSERT_LE(hexswarm_cli(args).code, 1) << args;
    auto summary = nlohmann::ordered_json::parse(slurp(out / "summary.json"));
    summary.erase("profile");
    // The job's own summary.json is the run's, byte for byte but for the wall times.
    EXPECT_EQ(slurp(dir / "runs" / row[0] / "summary.json"), summary.dump(2) + "\n") << row[0];
    std::map<std::string, std::string> expected;
    scalars(summary, "", expected);
    // Every metric of the run in its column; a column another strategy's runs have is empty.
    for (std::size_t c = 6; c < header.size(); ++c)
      EXPECT_EQ(row[c], expected.count(header[c]) ? expected[header[c]] : "") << row[0] << " " << header[c];
    for (const auto& [key, value] : expected) {
      if (key == "scenario" || key == "strategy" || key == "strategy_note" || key == "level" || key == "seed") continue;
      EXPECT_NE(std::find(header.begin(), header.end(), key), header.end()) << key;
    }
    for (const char* key : {"completion_time", "lower_bound", "overlap_cells", "connected_fraction"})
      EXPECT_NE(std::find(header.begin(), header.end(), key), header.end()) << key;
  }
  // table.csv: one row per point and strategy, with the paired ratio to the other strategy.
  const auto table = csv_rows(slurp(dir / "table.csv"));
  ASSERT_EQ(table.size(), 1U + 4 * 2);
  const auto ratio = std::find(table[0].begin(), table[0].end(), "completion_ratio_to_parallel_alignment_mean");
  ASSERT_NE(ratio, table[0].end());
  EXPECT_FALSE(table[1][static_cast<std::size_t>(ratio - table[0].begin())].empty());  // gebea's row
  for (const char* chart : {"robots.count.png", "map.explore_time.png", "heat_robots.count_map.explore_time.png"})
    EXPECT_TRUE(fs::is_regular_file(dir / "charts" / chart)) << chart;
}

std::size_t finished_jobs(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "runs", ec))  // not the temporaries, .tmp-*
    n += e.path().filename().string()[0] != '.' && fs::is_regular_file(e.path() / "summary.json");
  return n;
}

// A sweep of larger maps than small.yaml's, so that a signal lands among the jobs rather than after them.
fs::path slow_sweep() {
  const fs::path file = scratch("slow.yaml");
  std::ofstream(file) << "sweep:\n  scenario: " << kSource << "/scenarios/paper_fig4.yaml\n"
                      << "  axes: {robots.count: [4, 8], map.width: [30, 40]}\n"
                      << "  strategies: [gebea, parallel_alignment]\n  runs: 4\n  set: {map.height: 30}\n";
  return file;
}
constexpr std::size_t kSlowJobs = 2 * 2 * 2 * 4;

// Starts `hexswarm sweep FILE --out DIR`, waits until `jobs` of its jobs have finished, sends `signal`
// and returns the exit code (-1 when the signal killed it).
int signal_sweep_after(const fs::path& file, const fs::path& dir, std::size_t jobs, int signal) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr)) _exit(120);
    execl(kBinary.c_str(), kBinary.c_str(), "sweep", file.c_str(), "--out", dir.c_str(), nullptr);
    _exit(121);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (finished_jobs(dir) < jobs && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SweepCli, SigintStopsASweepWithItsFinishedJobsWholeAndNothingElse) {
  const fs::path dir = scratch("sweep_sigint");
  EXPECT_EQ(signal_sweep_after(slow_sweep(), dir, 3, SIGINT), 130);
  const std::size_t done = finished_jobs(dir);
  EXPECT_GE(done, 3U);
  EXPECT_LT(done, kSlowJobs);
  EXPECT_FALSE(fs::exists(dir / "runs.csv"));
  for (const auto& e : fs::directory_iterator(dir / "runs")) {
    EXPECT_NE(e.path().filename().string()[0], '.') << "a temporary is left: " << e.path();
    for (const char* name : {"summary.json", "coverage.csv", "profile.json"})
      EXPECT_TRUE(fs::is_regular_file(e.path() / name)) << e.path() << " lacks " << name;
  }
}

TEST(SweepCli, ASweepKilledPartWayResumesToTheSameRunsCsv) {
  const fs::path whole = scratch("sweep_whole"), killed = scratch("sweep_killed");
  const fs::path file = slow_sweep();
  const Outcome first = hexswarm_cli("sweep " + file.string() + " --out " + whole.string());
  ASSERT_EQ(first.code, 0) << first.err;
  const std::size_t total = kSlowJobs;
  ASSERT_EQ(finished_jobs(whole), total);
  EXPECT_EQ(signal_sweep_after(file, killed, 3, SIGKILL), -1);
  const std::size_t before = finished_jobs(killed);
  ASSERT_GE(before, 3U);
  ASSERT_LT(before, total) << "the sweep finished before it was killed: the test needs slower jobs";
  EXPECT_FALSE(fs::exists(killed / "runs.csv"));
  // What finished before the kill is not run again.
  std::map<std::string, fs::file_time_type> kept;
  for (const auto& e : fs::directory_iterator(killed / "runs"))
    if (e.path().filename().string()[0] != '.' && fs::is_regular_file(e.path() / "summary.json"))
      kept[e.path().filename().string()] = fs::last_write_time(e.path() / "summary.json");

  const Outcome resumed = hexswarm_cli("sweep " + file.string() + " --out " + killed.string());
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("; " + std::to_string(total - before) + " to run;"), std::string::npos) << resumed.out;
  for (const auto& [id, time] : kept) EXPECT_EQ(fs::last_write_time(killed / "runs" / id / "summary.json"), time) << id;
  EXPECT_EQ(slurp(killed / "runs.csv"), slurp(whole / "runs.csv"));
  EXPECT_EQ(slurp(killed / "table.csv"), slurp(whole / "table.csv"));
  for (const auto& e : fs::directory_iterator(killed / "runs"))
    EXPECT_NE(e.path().filename().string().rfind(".tmp-", 0), 0U) << "a killed job's temporary is left: " << e.path();
}

TEST(SweepCli, GnuParallelGivesTheLocalEnginesRunsCsv) {
  const fs::path local = scratch("sweep_by_local"), parallel = scratch("sweep_by_parallel");
  ASSERT_EQ(hexswarm_cli("sweep " + kSmall + " --out " + local.string()).code, 0);
  const Outcome o = hexswarm_cli("sweep " + kSmall + " --engine parallel --jobs 2 --out " + parallel.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(slurp(parallel / "runs.csv"), slurp(local / "runs.csv"));
  EXPECT_EQ(slurp(parallel / "table.csv"), slurp(local / "table.csv"));
}

TEST(SweepCli, AOneWayChartNamesTheAxesItAveragesOver) {
  // robots.count and map.explore_time both change the model: a chart against one is a mean over the
  // other's values, and its title says which.
  const fs::path dir = scratch("sweep_chart_titles");
  ASSERT_EQ(hexswarm_cli("sweep " + kSmall + " --out " + dir.string()).code, 0);
  const sweep::Gathered g = sweep::gather(sweep::read_plan(dir.string()));
  ASSERT_EQ(g.charts.size(), 2U);
  EXPECT_EQ(g.charts[0].title,
            "completion / lower bound against robots.count (mean over map.explore_time in {[1, 5], [1, 20]}, 95% CI)");
  EXPECT_EQ(g.charts[1].title,
            "completion / lower bound against map.explore_time (mean over robots.count in {4, 8}, 95% CI)");
}

TEST(SweepCli, AnAxisTheSummaryAlsoReportsHasOneColumn) {
  // task_allocation is both an axis and a summary field: runs.csv names it once, as the axis.
  const fs::path dir = scratch("sweep_allocation"), file = scratch("allocation.yaml");
  std::ofstream(file) << "sweep:\n  scenario: " << kSource << "/scenarios/earthquake.yaml\n"
                      << "  axes: {task_allocation: [roaming, oracle]}\n  strategies: [gebea]\n  runs: 1\n";
  const Outcome o = hexswarm_cli("sweep " + file.string() + " --out " + dir.string());
  ASSERT_EQ(o.code, 0) << o.err;
  const auto rows = csv_rows(slurp(dir / "runs.csv"));
  ASSERT_EQ(rows.size(), 3U);
  EXPECT_EQ(std::count(rows[0].begin(), rows[0].end(), "task_allocation"), 1);
  EXPECT_EQ(rows[1][4], "roaming");
  EXPECT_EQ(rows[2][4], "oracle");
}

TEST(SweepCli, ATracingSweepWritesEachJobTheTraceRunWritesForIt) {
  const fs::path dir = scratch("sweep_traced"), file = scratch("traced.yaml");
  std::ofstream(file) << "sweep:\n  scenario: " << kSource << "/scenarios/paper_fig4.yaml\n"
                      << "  axes: {robots.count: [4, 6]}\n  set: {map.width: 10, map.height: 10}\n"
                      << "  strategies: [gebea, frontier]\n  runs: 1\n  trace: true\n";
  // Through `hexswarm job` as the parallel and Slurm engines run it, and in-process as the local one does.
  ASSERT_EQ(hexswarm_cli("sweep " + file.string() + " --plan --out " + dir.string()).code, 0);
  ASSERT_EQ(hexswarm_cli("job " + dir.string() + " p0000-gebea-grid-s1").code, 0);
  const Outcome o = hexswarm_cli("sweep " + file.string() + " --out " + dir.string());
  ASSERT_EQ(o.code, 0) << o.err;
  for (const std::string count : {"4", "6"})
    for (const std::string strategy : {"gebea", "frontier"}) {
      const std::string job = std::string("p000") + (count == "4" ? "0" : "1") + "-" + strategy + "-grid-s1";
      const fs::path out = scratch("sweep_traced_run");
      const std::string args = "run " + kSource + "/scenarios/paper_fig4.yaml --set map.width=10 --set map.height=10 " +
                               "--set robots.count=" + count + " --strategy " + strategy + " --trace --out " + out.string();
      ASSERT_EQ(hexswarm_cli(args).code, 0) << args;
      EXPECT_EQ(read_trace_lines((dir / "runs" / job / "trace.jsonl.gz").string()),
                read_trace_lines((out / "trace.jsonl.gz").string()))
          << job;
    }
}

TEST(SweepCli, AFailedJobLeavesItsErrorAndIsRetriedOnlyWhenAsked) {
  const fs::path dir = scratch("sweep_failing");
  ASSERT_EQ(hexswarm_cli("sweep " + kSmall + " --plan --out " + dir.string()).code, 0);
  EXPECT_FALSE(fs::exists(dir / "runs"));
  // A plan whose first job asks for more robots than fit: the kind of error a hand-edited plan, or a
  // scenario changed on a shared filesystem under a running sweep, gives.
  std::string plan = slurp(dir / "plan.jsonl");
  const std::string first = plan.substr(0, plan.find('\n'));
  std::string broken = first;
  broken.replace(broken.find("\"robots.count\":\"4\""), 18, "\"robots.count\":\"999\"");
  plan.replace(0, first.size(), broken);
  std::ofstream(dir / "plan.jsonl") << plan;
  const std::string id = "p0000-gebea-grid-s1";
  const Outcome job = hexswarm_cli("job " + dir.string() + " " + id);
  EXPECT_EQ(job.code, 1);
  const auto error = nlohmann::json::parse(slurp(dir / "runs" / id / "error.json"));
  EXPECT_EQ(error["exit_code"], 2);
  EXPECT_NE(error["error"].get<std::string>().find("999 robots do not fit"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "runs" / id / "summary.json"));
  // An unknown id is refused before anything runs.
  EXPECT_EQ(hexswarm_cli("job " + dir.string() + " p0000-gebea-grid-s9").code, 2);
  // The plan is now another sweep's: a sweep into the same directory is refused, nothing changed.
  const Outcome again = hexswarm_cli("sweep " + kSmall + " --out " + dir.string());
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("holds the plan of another sweep"), std::string::npos) << again.err;
  // Put the plan back: the failed job stays failed until --retry-failed.
  std::ofstream(dir / "plan.jsonl") << plan.replace(0, broken.size(), first);
  const Outcome rest = hexswarm_cli("sweep " + kSmall + " --out " + dir.string());
  EXPECT_EQ(rest.code, 1);
  EXPECT_NE(rest.out.find("23 of 24 runs (1 failed"), std::string::npos) << rest.out;
  const Outcome retried = hexswarm_cli("sweep " + kSmall + " --retry-failed --out " + dir.string());
  EXPECT_EQ(retried.code, 0) << retried.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "runs" / id / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "runs" / id / "error.json"));
}

TEST(SweepCli, ABadSweepFileExitsTwoAndWritesNothing) {
  const fs::path dir = scratch("sweep_bad");
  fs::create_directories(dir);
  const std::string scenario = kSource + "/scenarios/paper_fig4.yaml";
  const std::map<std::string, std::string> bad = {
      {"unknown key", "  axes: {comm.rang: [1, 2]}\n"},
      {"empty axis", "  axes: {comm.range: []}\n"},
      {"out of range", "  axes: {comm.loss: [0.5, 1.5]}\n"},
      {"zip lengths", "  axes: {comm.range: [1, 2], comm.loss: [0.1]}\n  zip: [[comm.range, comm.loss]]\n"}};
  for (const auto& [what, body] : bad) {
    const fs::path file = dir / "bad.yaml", out = dir / "out";
    std::ofstream(file) << "sweep:\n  scenario: " << scenario << "\n" << body;
    const Outcome o = hexswarm_cli("sweep " + file.string() + " --out " + out.string());
    EXPECT_EQ(o.code, 2) << what;
    EXPECT_EQ(o.err.rfind(file.string() + ":", 0), 0U) << what << ": " << o.err;
    EXPECT_NE(o.err.find(": error: "), std::string::npos) << what << ": " << o.err;
    EXPECT_FALSE(fs::exists(out)) << what;
  }
}

}  // namespace
}  // namespace hexswarm
