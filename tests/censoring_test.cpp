// Runs that did not finish are right-censored, not absent: every comparison says how many completed,
// why the others did not, and gives figures over every run that count them (docs/outputs.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "helpers.hpp"

namespace hexswarm {
namespace {

TEST(Censoring, RestrictedMeanCountsRunsThatDidNotCompleteAtTheStepLimit) {
  // Three runs completed at 10, 30 and 20 steps, two did not by the limit of 50.
  const Censored c = censored_completion({10, 30, 20}, 5, 50);
  EXPECT_EQ(c.restricted.n, 5);
  EXPECT_DOUBLE_EQ(c.restricted.mean, (10 + 20 + 30 + 50 + 50) / 5.0);
  // Kaplan-Meier's median: the first completion by which three of the five had completed.
  ASSERT_TRUE(c.median.has_value());
  EXPECT_DOUBLE_EQ(*c.median, 30);
}

TEST(Censoring, NoMedianWhenFewerThanHalfCompleted) {
  EXPECT_FALSE(censored_completion({10, 20}, 5, 50).median.has_value());
  // Half of four: the second completion.
  EXPECT_DOUBLE_EQ(*censored_completion({40, 10}, 4, 50).median, 40);
  EXPECT_FALSE(censored_completion({}, 3, 50).median.has_value());
}

// A CSV line's fields, empty ones kept (the CSV here quotes none).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (char ch : line)
    if (ch == ',')
      out.emplace_back();
    else
      out.back() += ch;
  return out;
}

// A comparison where the step limit cuts some runs short: what compare.json, the console and the exit
// code say of them.
TEST(Censoring, CompareReportsRunsThatDidNotFinishAndExitsOne) {
  const auto dir = testing::scratch("censored_compare");
  const testing::Outcome o =
      testing::hexswarm_cli("compare " + std::string(HEXSWARM_SOURCE_DIR) +
                            "/scenarios/paper_fig4.yaml --strategies gebea,parallel_alignment --runs 6 --set "
                            "max_ticks=1150 --out " +
                            dir.string());
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("runs did not complete"), std::string::npos) << o.err;
  const auto j = nlohmann::json::parse(testing::slurp(dir / "compare.json"));
  const auto& g = j["strategies"]["gebea"];
  const auto& per = g["per_seed"];
  std::vector<double> completed_times, capped;
  int completed = 0;
  for (std::size_t i = 0; i < per["seed"].size(); ++i) {
    const bool done = per["completed"][i].get<bool>();
    const double t = per["completion_time"][i].get<double>();
    completed += done;
    if (done) completed_times.push_back(t);
    capped.push_back(done ? std::min(t, 1150.0) : 1150.0);
  }
  // The limit must cut some runs and not all, or the test would not tell.
  ASSERT_GT(completed, 0);
  ASSERT_LT(completed, 6);
  EXPECT_EQ(g["runs"].get<int>(), 6);
  EXPECT_EQ(g["completed"].get<int>(), completed);
  EXPECT_EQ(g["not_completed"]["tick_limit"].get<int>(), 6 - completed);
  EXPECT_EQ(g["completion_time"]["n"].get<int>(), completed);
  double sum = 0;
  for (double v : capped) sum += v;
  EXPECT_EQ(g["completion_time_restricted"]["n"].get<int>(), 6);
  EXPECT_DOUBLE_EQ(g["completion_time_restricted"]["mean"].get<double>(), sum / 6);
  EXPECT_DOUBLE_EQ(g["completion_time_restricted"]["step_limit"].get<double>(), 1150);
  std::sort(completed_times.begin(), completed_times.end());
  if (completed >= 3)
    EXPECT_DOUBLE_EQ(g["completion_time_median"].get<double>(), completed_times[2]);
  else
    EXPECT_TRUE(g["completion_time_median"].is_null());
  // The console says it in words, with the counts.
  EXPECT_NE(o.out.find("gebea: " + std::to_string(completed) + " of 6 runs completed (" +
                       std::to_string(6 - completed) + " tick_limit)"),
            std::string::npos)
      << o.out;
  EXPECT_NE(o.out.find("restricted mean"), std::string::npos) << o.out;
  // The paired ratio only over the seeds both completed.
  const auto& pa = j["strategies"]["parallel_alignment"]["per_seed"];
  std::vector<double> ratios;
  int one_only = 0;
  for (std::size_t i = 0; i < per["seed"].size(); ++i) {
    const bool a = per["completed"][i].get<bool>(), b = pa["completed"][i].get<bool>();
    one_only += a != b;
    if (a && b) ratios.push_back(per["completion_time"][i].get<double>() / pa["completion_time"][i].get<double>());
  }
  ASSERT_GT(one_only, 0) << "no seed where only one completed: the test would not tell";
  const auto& ratio = j["ratios"]["gebea/parallel_alignment"];
  EXPECT_EQ(ratio["pairs"].get<std::size_t>(), ratios.size());
  if (!ratios.empty()) {
    EXPECT_NEAR(ratio["mean"].get<double>(), describe(ratios).mean, 1e-9);
  }
}

TEST(Censoring, SweepTablesCountTheRunsThatDidNotComplete) {
  const auto dir = testing::scratch("censored_sweep");
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "s.yaml");
    f << "sweep:\n  scenario: " << HEXSWARM_SOURCE_DIR << "/scenarios/paper_fig4.yaml\n"
      << "  axes: {max_ticks: [1150]}\n  strategies: [gebea, parallel_alignment]\n  runs: 6\n";
  }
  testing::hexswarm_cli("sweep " + (dir / "s.yaml").string() + " --out " + (dir / "out").string());
  const std::string table = testing::slurp(dir / "out" / "table.csv");
  std::istringstream lines(table);
  std::string header, row;
  std::getline(lines, header);
  std::getline(lines, row);
  auto column = [&](const std::string& name) {
    const std::vector<std::string> h = fields(header), r = fields(row);
    const auto at = std::find(h.begin(), h.end(), name);
    return at == h.end() || r.size() != h.size() ? std::string("missing") : r[static_cast<std::size_t>(at - h.begin())];
  };
  const int completed = std::stoi(column("completed"));
  ASSERT_GT(completed, 0);
  ASSERT_LT(completed, 6);
  EXPECT_EQ(column("runs"), "6");
  EXPECT_EQ(column("step_limit"), "1150.0");
  EXPECT_GT(std::stod(column("completion_time_restricted_mean")), std::stod(column("completion_time_mean")));
  // gebea's ratio to parallel alignment: over the seeds both completed, from runs.csv.
  std::map<std::string, std::map<std::string, bool>> done;  // strategy -> seed -> completed
  std::istringstream runs(testing::slurp(dir / "out" / "runs.csv"));
  std::string runs_header, line;
  std::getline(runs, runs_header);
  const std::vector<std::string> names = fields(runs_header);
  const auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  while (std::getline(runs, line)) {
    const std::vector<std::string> cells = fields(line);
    ASSERT_EQ(cells.size(), names.size()) << line;
    done[cells[at("strategy")]][cells[at("seed")]] = cells[at("completed")] == "true";
  }
  int pairs = 0, one_only = 0;
  for (const auto& [seed, a] : done["gebea"]) {
    const bool b = done["parallel_alignment"][seed];
    pairs += a && b;
    one_only += a != b;
  }
  ASSERT_GT(one_only, 0) << "no seed where only one completed: the test would not tell";
  EXPECT_EQ(column("completion_ratio_to_parallel_alignment_pairs"), pairs == 0 ? "" : std::to_string(pairs));
}

}  // namespace
}  // namespace hexswarm
