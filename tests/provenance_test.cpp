// Every output says what made it: the program's version, the scenario file and its content, the
// overrides as given and the scenario they resolve to (docs/outputs.md).
#include <gtest/gtest.h>
#include <zlib.h>

#include <nlohmann/json.hpp>

#include "helpers.hpp"

namespace hexswarm {
namespace {

const std::string kPaper = std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/paper_fig4.yaml";

// SHA-256 as coreutils' sha256sum computes it: a second implementation for the test.
std::string sha256sum(const std::filesystem::path& file) {
  const auto out = testing::scratch("sha256sum.txt");
  EXPECT_EQ(std::system(("sha256sum '" + file.string() + "' > " + out.string()).c_str()), 0);
  return testing::slurp(out).substr(0, 64);
}

std::string version() {
  const testing::Outcome v = testing::hexswarm_cli("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.out.rfind("hexswarm ", 0), 0U) << v.out;
  return v.out.substr(9, v.out.find('\n') - 9);
}

TEST(Provenance, SummaryNamesTheProgramTheFileItsOverridesAndWhatTheyResolveTo) {
  const auto dir = testing::scratch("provenance_run");
  ASSERT_EQ(
      testing::hexswarm_cli("run " + kPaper + " --set robots.count=8 --set comm.range=2 --out " + dir.string()).code,
      0);
  const auto p = nlohmann::json::parse(testing::slurp(dir / "summary.json"))["provenance"];
  EXPECT_EQ(p["version"], version());
  EXPECT_EQ(p["scenario_path"], kPaper);
  EXPECT_EQ(p["scenario_sha256"], sha256sum(kPaper));
  EXPECT_EQ(p["overrides"], nlohmann::json::array({"robots.count=8", "comm.range=2"}));
  // The resolved scenario is what --print-scenario prints, and it reads as the same scenario.
  const auto printed = testing::scratch("provenance_resolved.yaml");
  const testing::Outcome print =
      testing::hexswarm_cli("run " + kPaper + " --set robots.count=8 --set comm.range=2 --print-scenario");
  ASSERT_EQ(print.code, 0) << print.err;
  {
    std::ofstream f(printed);
    f << print.out;
  }
  EXPECT_EQ(p["resolved_sha256"], sha256sum(printed));
  EXPECT_FALSE(std::filesystem::exists(dir / "frames"));
  const auto again = testing::scratch("provenance_resolved_run");
  ASSERT_EQ(testing::hexswarm_cli("run " + printed.string() + " --out " + again.string()).code, 0);
  const auto a = nlohmann::json::parse(testing::slurp(dir / "summary.json"));
  auto b = nlohmann::json::parse(testing::slurp(again / "summary.json"));
  EXPECT_EQ(b["provenance"]["resolved_sha256"], p["resolved_sha256"]);
  EXPECT_EQ(b["completion_time"], a["completion_time"]);
  // Without the overrides, the resolved scenario is another.
  const auto plain = testing::scratch("provenance_plain");
  ASSERT_EQ(testing::hexswarm_cli("run " + kPaper + " --out " + plain.string()).code, 0);
  const auto q = nlohmann::json::parse(testing::slurp(plain / "summary.json"))["provenance"];
  EXPECT_EQ(q["overrides"], nlohmann::json::array());
  EXPECT_NE(q["resolved_sha256"], p["resolved_sha256"]);
  EXPECT_EQ(q["scenario_sha256"], p["scenario_sha256"]);
}

TEST(Provenance, CompareSweepAndTraceCarryItToo) {
  const auto cmp = testing::scratch("provenance_compare");
  ASSERT_EQ(testing::hexswarm_cli("compare " + kPaper + " --runs 2 --set robots.count=8 --out " + cmp.string()).code,
            0);
  const auto c = nlohmann::json::parse(testing::slurp(cmp / "compare.json"))["provenance"];
  EXPECT_EQ(c["scenario_sha256"], sha256sum(kPaper));
  EXPECT_EQ(c["overrides"], nlohmann::json::array({"robots.count=8"}));
  EXPECT_EQ(c["version"], version());

  const auto dir = testing::scratch("provenance_sweep");
  std::filesystem::create_directories(dir);
  const auto file = dir / "s.yaml";
  {
    std::ofstream f(file);
    f << "sweep:\n  scenario: " << kPaper << "\n  axes: {robots.count: [5, 10]}\n  set: {comm.range: 2}\n  runs: 1\n";
  }
  ASSERT_EQ(testing::hexswarm_cli("sweep " + file.string() + " --out " + (dir / "out").string()).code, 0);
  const auto s = nlohmann::json::parse(testing::slurp(dir / "out" / "sweep.json"))["provenance"];
  EXPECT_EQ(s["sweep_sha256"], sha256sum(file));
  EXPECT_EQ(s["scenario_sha256"], sha256sum(kPaper));
  EXPECT_EQ(s["overrides"], nlohmann::json::array({"comm.range=2"}));
  // A job's summary: the sweep's set, then the point's axis.
  for (const auto& e : std::filesystem::directory_iterator(dir / "out" / "runs")) {
    const auto j = nlohmann::json::parse(testing::slurp(e.path() / "summary.json"))["provenance"];
    EXPECT_EQ(j["overrides"][0], "comm.range=2");
    EXPECT_EQ(j["overrides"][1].get<std::string>().rfind("robots.count=", 0), 0U);
  }

  const auto traced = testing::scratch("provenance_trace");
  ASSERT_EQ(testing::hexswarm_cli("run " + kPaper + " --trace --out " + traced.string()).code, 0);
  gzFile gz = gzopen((traced / "trace.jsonl.gz").c_str(), "rb");
  ASSERT_NE(gz, nullptr);
  std::string line;
  char buf[4096];
  while (line.find('\n') == std::string::npos) {
    const int n = gzread(gz, buf, sizeof buf);
    if (n <= 0) break;
    line.append(buf, static_cast<std::size_t>(n));
  }
  gzclose(gz);
  const auto h = nlohmann::json::parse(line.substr(0, line.find('\n')));
  EXPECT_EQ(h["provenance"]["scenario_sha256"], sha256sum(kPaper));
  EXPECT_EQ(h["provenance"]["version"], version());
}

}  // namespace
}  // namespace hexswarm
