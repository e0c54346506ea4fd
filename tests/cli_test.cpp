// End-to-end: the hexswarm binary as a user runs it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "helpers.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kBinary = HEXSWARM_BINARY;
const std::string kScenarios = std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/";

using hexswarm::testing::hexswarm_cli;
using hexswarm::testing::Outcome;
using hexswarm::testing::scratch;
using hexswarm::testing::slurp;


// A summary.json's text without its profile (wall times), reformatted.
std::string without_profile(const fs::path& summary) {
  auto j = nlohmann::ordered_json::parse(slurp(summary));
  EXPECT_TRUE(j.contains("profile")) << summary;
  j.erase("profile");
  return j.dump(2);
}


TEST(Cli, RunWritesSummaryAndCoverage) {
  const fs::path out = scratch("run");
  ASSERT_EQ(hexswarm_cli("run " + kScenarios + "paper_fig4.yaml --out " + out.string()).code, 0);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  for (const char* key :
       {"scenario", "strategy", "level", "seed", "completed", "completion_time", "cells_total", "cells_explored",
        "lower_bound", "connected_fraction", "largest_network_share", "overlap_cells", "messages"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_EQ(j["cells_explored"], j["cells_total"]);
  EXPECT_GE(j["completion_time"].get<int>(), j["lower_bound"].get<int>());
  const std::string csv = slurp(out / "coverage.csv");
  EXPECT_EQ(csv.rfind("time,explored_fraction", 0), 0U);
  EXPECT_NE(csv.find(std::to_string(j["completion_time"].get<int>()) + ",1.000000"), std::string::npos);
}

TEST(Cli, OptionsOfAComponentNoRunUsesAreAWarning) {
  const fs::path dir = scratch("unused_sections");
  fs::create_directories(dir);
  const fs::path file = dir / "two.yaml";
  std::ofstream(file) << "map: {width: 8, height: 6}\nrobots: {count: 3}\nstrategy: gebea\ncohesive: {robots_per_row: 1}\n";
  const Outcome run = hexswarm_cli("run " + file.string() + " --out " + (dir / "run").string());
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.err.find(file.string() + ": warning: cohesive: options of the strategy 'cohesive', which this run does "
                                         "not use (it runs gebea)"),
            std::string::npos)
      << run.err;
  // A comparison that runs cohesive uses them; one that does not is told so, naming what it runs.
  const std::string compare = "compare " + file.string() + " --runs 1 --out " + (dir / "compare").string();
  EXPECT_EQ(hexswarm_cli(compare + " --strategies gebea,cohesive").err.find("warning"), std::string::npos);
  EXPECT_NE(hexswarm_cli(compare + " --strategies gebea,frontier").err.find("(it runs gebea, frontier)"),
            std::string::npos);
}

TEST(Cli, SameSeedSameBytes) {
  const fs::path a = scratch("det_a"), b = scratch("det_b");
  for (const fs::path& out : {a, b})
    ASSERT_EQ(hexswarm_cli("run " + kScenarios + "lossy_radio.yaml --seed 4 --out " + out.string()).code, 0);
  EXPECT_EQ(without_profile(a / "summary.json"), without_profile(b / "summary.json"));
  EXPECT_EQ(slurp(a / "coverage.csv"), slurp(b / "coverage.csv"));
  // compare on two threads and on one: the same bytes.
  ASSERT_EQ(hexswarm_cli("compare " + kScenarios + "paper_fig4.yaml --runs 6 --threads 2 --out " + a.string()).code, 0);
  ASSERT_EQ(hexswarm_cli("compare " + kScenarios + "paper_fig4.yaml --runs 6 --threads 1 --out " + b.string()).code, 0);
  EXPECT_EQ(slurp(a / "compare.json"), slurp(b / "compare.json"));
  const fs::path c = scratch("det_c");
  ASSERT_EQ(hexswarm_cli("run " + kScenarios + "lossy_radio.yaml --seed 5 --out " + c.string()).code, 0);
  EXPECT_NE(without_profile(a / "summary.json"), without_profile(c / "summary.json"));  // another seed differs
}

TEST(Cli, CompareReportsPairedStatistics) {
  const fs::path out = scratch("compare");
  ASSERT_EQ(hexswarm_cli("compare " + kScenarios + "paper_fig4.yaml --strategies gebea,parallel_alignment --runs 5 --out " +
               out.string())
                .code,
            0);
  const auto j = nlohmann::json::parse(slurp(out / "compare.json"));
  EXPECT_EQ(j["seeds"]["first"], 1);
  EXPECT_EQ(j["seeds"]["last"], 5);
  std::vector<double> gebea_times, pa_times;
  for (const char* s : {"gebea", "parallel_alignment"}) {
    const auto& e = j["strategies"][s];
    EXPECT_EQ(e["runs"], 5);
    EXPECT_GT(e["completion_time"]["ci95"].get<double>(), 0.0);
    EXPECT_EQ(e["runs_below_lower_bound"], 0);
    // Every run's own values, in seed order: their mean is the reported mean.
    const auto& p = e["per_seed"];
    EXPECT_EQ(p["seed"], nlohmann::json::parse("[1, 2, 3, 4, 5]"));
    ASSERT_EQ(p["completion_time"].size(), 5U);
    double sum = 0;
    for (const auto& v : p["completion_time"]) sum += v.get<double>();
    EXPECT_DOUBLE_EQ(sum / 5, e["completion_time"]["mean"].get<double>());
    for (const char* column : {"completed", "lower_bound", "completion_over_lower_bound", "overlap_cells",
                               "connected_fraction", "largest_network_share", "messages", "robots_failed"})
      EXPECT_EQ(p[column].size(), 5U) << column;
    (std::string(s) == "gebea" ? gebea_times : pa_times) = p["completion_time"].get<std::vector<double>>();
  }
  // The paired ratio is the mean of the per-seed ratios.
  double ratio_sum = 0;
  for (int i = 0; i < 5; ++i) ratio_sum += gebea_times[i] / pa_times[i];
  EXPECT_NEAR(j["ratios"]["gebea/parallel_alignment"]["mean"].get<double>(), ratio_sum / 5, 1e-12);
  EXPECT_TRUE(j["strategies"]["parallel_alignment"].contains("note"));  // labelled a reconstruction
  const double r = j["ratios"]["gebea/parallel_alignment"]["mean"].get<double>();
  EXPECT_GT(r, 0.0);
  EXPECT_LT(r, 2.0);
  EXPECT_TRUE(fs::exists(out / "coverage_mean.csv"));
}

TEST(Cli, BadScenarioExitsTwoAndWritesNothing) {
  const fs::path dir = scratch("bad");
  fs::create_directories(dir);
  const fs::path file = dir / "bad.yaml";
  std::ofstream(file) << "map: {width: 10, height: 10}\nrobots: {count: 3, strat: line}\n";
  const fs::path out = dir / "out";
  const Outcome o = hexswarm_cli("run " + file.string() + " --out " + out.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find(file.string() + ":2:20: error: robots.strat: unknown key 'strat'; did you mean 'start'?"),
            std::string::npos)
      << o.err;
  EXPECT_FALSE(fs::exists(out));
  const Outcome set = hexswarm_cli("compare " + kScenarios + "paper_fig4.yaml --set comm.rang=2 --out " + out.string());
  EXPECT_EQ(set.code, 2);
  EXPECT_NE(set.err.find("--set comm.rang: error: unknown key 'rang'; did you mean 'range'?"), std::string::npos)
      << set.err;
  EXPECT_EQ(hexswarm_cli("run " + dir.string() + "/missing.yaml").code, 2);
  EXPECT_EQ(hexswarm_cli("compare " + kScenarios + "paper_fig4.yaml --strategies gebea,frontiers").code, 2);
  const Outcome level = hexswarm_cli("run " + kScenarios + "paper_fig4.yaml --level motoin");
  EXPECT_EQ(level.code, 2);
  EXPECT_NE(level.err.find("did you mean 'motion'?"), std::string::npos) << level.err;
  // Names get the nearest valid one whatever their case; a negative seed and a name given twice are errors.
  const Outcome upper = hexswarm_cli("run " + kScenarios + "paper_fig4.yaml --strategy GEBEA");
  EXPECT_EQ(upper.code, 2);
  EXPECT_NE(upper.err.find("--strategy: error: unknown strategy 'GEBEA'; did you mean 'gebea'?"), std::string::npos)
      << upper.err;
  const Outcome negative = hexswarm_cli("run " + kScenarios + "paper_fig4.yaml --seed -1");
  EXPECT_EQ(negative.code, 2);
  EXPECT_NE(negative.err.find("--seed"), std::string::npos) << negative.err;
  const Outcome twice = hexswarm_cli("compare " + kScenarios + "paper_fig4.yaml --levels grid,motion,grid --runs 1");
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.err.find("--levels: error: 'grid' is named twice"), std::string::npos) << twice.err;
  const Outcome same = hexswarm_cli("compare " + kScenarios + "paper_fig4.yaml --strategies gebea,frontier,gebea --runs 1");
  EXPECT_EQ(same.code, 2);
  EXPECT_NE(same.err.find("--strategies: error: 'gebea' is named twice"), std::string::npos) << same.err;
  EXPECT_EQ(hexswarm_cli("run").code, 2);
  EXPECT_EQ(hexswarm_cli("fly").code, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, ValidatePassesCleanMotionAndNamesTheRobotsOfADeliberateCollision) {
  const Outcome clean = hexswarm_cli("validate " + kScenarios + "paper_fig4.yaml");
  EXPECT_EQ(clean.code, 0) << clean.out;
  EXPECT_NE(clean.out.find("valid: 0 faults"), std::string::npos) << clean.out;
  // Without avoidance, robots drive through each other.
  const Outcome crash = hexswarm_cli("validate " + kScenarios + "paper_fig4.yaml --set motion.avoidance=none");
  EXPECT_EQ(crash.code, 1);
  EXPECT_NE(crash.out.find("paper_fig4.yaml: fault: t="), std::string::npos) << crash.out;
  EXPECT_NE(crash.out.find(" touched robot "), std::string::npos) << crash.out;
  EXPECT_NE(crash.out.find("INVALID"), std::string::npos) << crash.out;
}

TEST(Cli, CompareAcrossLevelsReportsMotionOverGrid) {
  const fs::path out = scratch("levels");
  const Outcome o =
      hexswarm_cli("compare " + kScenarios + "paper_fig4.yaml --strategies parallel_alignment --levels grid,motion " +
         "--runs 3 --out " + out.string());
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(slurp(out / "compare.json"));
  const auto& motion = j["strategies"]["parallel_alignment@motion"];
  EXPECT_EQ(motion["level"], "motion");
  EXPECT_EQ(motion["collisions"]["robot_robot"], 0);
  EXPECT_GT(motion["transit_steps"]["mean"].get<double>(), 1.0);
  // Grid over motion, paired: the motion level is slower, by a few percent for parallel alignment.
  const double ratio = j["ratios"]["parallel_alignment/parallel_alignment@motion"]["mean"].get<double>();
  EXPECT_LT(ratio, 1.0);
  EXPECT_GT(ratio, 0.95);
}

TEST(Cli, VideoWithoutFfmpegSaysSoAndWritesNothing) {
  const fs::path out = scratch("video");
  // Run with a PATH that has no ffmpeg on it.
  const fs::path err = scratch("video_err.txt");
  const int status = std::system(("PATH=/nonexistent " + kBinary + " run " + kScenarios + "paper_fig4.yaml --video " +
                                  (out / "x.mp4").string() + " --out " + out.string() + " >/dev/null 2>" + err.string())
                                     .c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(slurp(err).find("ffmpeg is not installed"), std::string::npos) << slurp(err);
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, HelpForEveryVerb) {
  EXPECT_EQ(hexswarm_cli("--help").code, 0);
  EXPECT_EQ(hexswarm_cli("run --help").code, 0);
  EXPECT_EQ(hexswarm_cli("compare --help").code, 0);
  const Outcome validate = hexswarm_cli("validate --help");
  EXPECT_EQ(validate.code, 0);
  EXPECT_NE(validate.out.find("exit 1 on any contact"), std::string::npos) << validate.out;
  EXPECT_NE(validate.out.find("--seed"), std::string::npos) << validate.out;
  // run --help names every registered strategy.
  const Outcome run = hexswarm_cli("run --help");
  for (const auto& name : hexswarm::testing::components().strategy_names())
    EXPECT_NE(run.out.find(name), std::string::npos) << name;
}

TEST(Cli, TheDefaultOutputDirectoriesAreTheOnesTheHelpNames) {
  const fs::path cwd = scratch("default_out");
  fs::create_directories(cwd);
  auto in_cwd = [&](const std::string& args) {
    return std::system(("cd " + cwd.string() + " && " + kBinary + " " + args + " >/dev/null 2>&1").c_str());
  };
  EXPECT_NE(hexswarm_cli("run --help").out.find("(default: out/<scenario file stem>)"), std::string::npos);
  EXPECT_EQ(in_cwd("run " + kScenarios + "paper_fig4.yaml"), 0);
  EXPECT_TRUE(fs::exists(cwd / "out/paper_fig4/summary.json"));
  EXPECT_NE(hexswarm_cli("compare --help").out.find("(default: out/<scenario file stem>-compare)"), std::string::npos);
  EXPECT_EQ(in_cwd("compare " + kScenarios + "paper_fig4.yaml --runs 1 --strategies frontier"), 0);
  EXPECT_TRUE(fs::exists(cwd / "out/paper_fig4-compare/compare.json"));
}

}  // namespace

namespace {

TEST(Cli, ListAndKeysPrintTheRegistryAndTheSchema) {
  const Outcome list = hexswarm_cli("list");
  EXPECT_EQ(list.code, 0) << list.err;
  EXPECT_EQ(list.out.rfind("strategy  gebea ", 0), 0U) << list.out;
  EXPECT_NE(list.out.find("\nstrategy  parallel_alignment  reconstruction:"), std::string::npos) << list.out;
  const Outcome keys = hexswarm_cli("keys comm");
  EXPECT_EQ(keys.code, 0) << keys.err;
  EXPECT_EQ(keys.out.rfind("comm.range ", 0), 0U) << keys.out;
  EXPECT_NE(keys.out.find("\ncomm.share          choice   network  network|global"), std::string::npos) << keys.out;
  const Outcome bad = hexswarm_cli("keys comn");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("keys: error: no section 'comn'; did you mean 'comm'?"), std::string::npos) << bad.err;
}

TEST(Cli, CompareTakesTheFirstSeedAndBadSeedsAndSectionsAreSaidPlainly) {
  const fs::path out = scratch("compare_seed");
  ASSERT_EQ(hexswarm_cli("compare " + kScenarios + "paper_fig4.yaml --runs 2 --seed 5 --out " + out.string()).code, 0);
  const auto j = nlohmann::json::parse(slurp(out / "compare.json"));
  EXPECT_EQ(j["seeds"]["first"], 5);
  EXPECT_EQ(j["seeds"]["last"], 6);
  const Outcome abc = hexswarm_cli("run " + kScenarios + "paper_fig4.yaml --seed abc");
  EXPECT_EQ(abc.code, 2);
  EXPECT_NE(abc.err.find("'abc' is not a seed: a whole number from 0 to 2^62"), std::string::npos) << abc.err;
  // A registered component without options: said so, not another section suggested.
  const Outcome keys = hexswarm_cli("keys frontier");
  EXPECT_EQ(keys.code, 2);
  EXPECT_NE(keys.err.find("'frontier' has no options"), std::string::npos) << keys.err;
  EXPECT_EQ(keys.err.find("did you mean"), std::string::npos) << keys.err;
  // The importer's help names the starts, not CLI11's mapping.
  const Outcome help = hexswarm_cli("import rcrs --help");
  EXPECT_EQ(help.out.find("ENUM"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("agents|refuges|line|corner|center"), std::string::npos) << help.out;
}

}  // namespace
