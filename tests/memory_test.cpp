// The memory estimate against the peak memory runs really take, and the refusal of work that cannot fit.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "helpers.hpp"
#include "hexswarm/engine/memory_estimate.hpp"

namespace hexswarm {
namespace {

const std::string kScenarios = std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/";

// Peak resident memory of `hexswarm run ARGS`, in bytes, and its exit code.
std::pair<std::uint64_t, int> peak_of(std::vector<std::string> args) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr)) _exit(120);
    const std::string binary = HEXSWARM_BINARY;
    std::vector<char*> argv{const_cast<char*>(binary.c_str())};
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(121);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  return {static_cast<std::uint64_t>(usage.ru_maxrss) * 1024, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

// Not under the sanitizers (.ci/run leaves it out there): their shadow memory is no part of the model.
TEST(MemoryEstimate, IsWithinAFactorOfTwoOfMeasuredPeaks) {
  struct Case {
    std::string file;
    std::vector<Override> sets;
    std::string level;
    bool frames;
  };
  const std::vector<Case> cases = {
      {"paper_fig4.yaml", {}, "grid", false},
      {"large.yaml",
       {{"robots.count", "1000"}, {"map.width", "300"}, {"map.height", "300"}, {"robots.start", "corner"}},
       "grid",
       false},
      {"large.yaml",
       {{"robots.count", "1000"},
        {"map.width", "300"},
        {"map.height", "300"},
        {"robots.start", "corner"},
        {"comm.share", "global"}},
       "grid",
       false},
      {"large.yaml", {{"max_ticks", "100"}}, "grid", true},
      // Hop latency: a belief per robot and the packets in flight, from a corner (the dense worst case).
      {"large.yaml", {{"robots.count", "150"}, {"robots.start", "corner"}, {"comm.hop_latency", "1"}}, "grid", false},
      // Global sharing: three ticks are too few for the beliefs under network sharing to reach the
      // peak the estimate is for (the grid cases above measure that term); this one measures the bodies.
      {"large.yaml", {{"robots.count", "1000"}, {"max_ticks", "3"}, {"comm.share", "global"}}, "motion", false},
  };
  for (const Case& c : cases) {
    const Scenario s = testing::shipped(c.file, c.sets);
    std::vector<std::string> args = {
        "run", kScenarios + c.file, "--level", c.level, "--out", testing::scratch("memory").string()};
    for (const Override& o : c.sets) args.insert(args.end(), {"--set", o.path + "=" + o.value});
    if (c.frames) args.push_back("--frames");
    const auto [measured, code] = peak_of(args);
    const double estimate = static_cast<double>(estimate_peak_memory(s, c.level, c.frames).bytes);
    SCOPED_TRACE(c.file + " " + c.level + ": estimate " + std::to_string(estimate / 1048576) + " MiB, measured " +
                 std::to_string(static_cast<double>(measured) / 1048576.0) + " MiB");
    EXPECT_NE(code, 2);
    EXPECT_LT(estimate, 2.0 * static_cast<double>(measured));
    EXPECT_GT(estimate, 0.5 * static_cast<double>(measured));
  }
}

TEST(MemoryEstimate, WorkThatCannotFitIsRefusedBeforeItStarts) {
  const Scenario s =
      testing::shipped("large.yaml", {{"robots.count", "100000"}, {"map.width", "1000"}, {"map.height", "1000"}});
  ASSERT_GT(estimate_peak_memory(s, "grid", false).bytes, available_memory()) << "this machine has too much memory";
  const std::filesystem::path out = testing::scratch("refused");
  const auto [peak, code] = peak_of({"run", kScenarios + "large.yaml", "--set", "robots.count=100000", "--set",
                                     "map.width=1000", "--set", "map.height=1000", "--out", out.string()});
  EXPECT_EQ(code, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_LT(peak, 200u * 1024 * 1024);  // refused before the map was built
}

TEST(MemoryEstimate, RunsAtOnceEachNeedTheirOwnMemory) {
  // Four runs at once (compare --threads 4) hold four runs' worth; the program's own share is small
  // beside that of 10,000 robots' beliefs.
  const Scenario s =
      testing::shipped("large.yaml", {{"robots.count", "10000"}, {"map.width", "1000"}, {"map.height", "1000"}});
  const std::uint64_t one = estimate_peak_memory(s, "grid", false, 1).bytes;
  const std::uint64_t four = estimate_peak_memory(s, "grid", false, 4).bytes;
  EXPECT_GT(four, 3 * one);
  EXPECT_LT(four, 4 * one);
}

}  // namespace
}  // namespace hexswarm
