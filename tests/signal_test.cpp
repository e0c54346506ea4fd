// Stopping and failing cleanly: a signal part-way through a run or a comparison, a file size limit that
// makes writes fail. Either way nothing is half-written, no temporary is left, and a previous complete
// output in the directory stays as it was.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "helpers.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kScenarios = std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/";

// Runs hexswarm with `args`, stderr to `err`; after `after` sends `signal` (0: none). Before exec, the
// child may lower its file size limit (bytes, 0: unchanged). Returns the exit code (-1 if killed).
int spawn(const std::vector<std::string>& args, const fs::path& err, std::chrono::milliseconds after, int signal,
          rlim_t file_limit = 0) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (file_limit > 0) {
      ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG instead of killing
      const rlimit limit{file_limit, file_limit};
      setrlimit(RLIMIT_FSIZE, &limit);
    }
    if (!freopen(err.c_str(), "w", stderr) || !freopen("/dev/null", "w", stdout)) _exit(120);
    std::vector<char*> argv;
    const std::string binary = HEXSWARM_BINARY;
    argv.push_back(const_cast<char*>(binary.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(121);
  }
  if (signal != 0) {
    std::this_thread::sleep_for(after);
    kill(pid, signal);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every path under dir, relative, with each file's size: a fingerprint of a complete output.
std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out.insert(fs::relative(e.path(), dir).string() + (e.is_regular_file() ? ":" + std::to_string(e.file_size()) : ""));
  return out;
}

bool has_temporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp") != std::string::npos || name.find(".new") != std::string::npos) return true;
  }
  return false;
}

// A previous, complete output: the paper scenario with frames.
fs::path complete_output(const std::string& name) {
  const fs::path dir = hexswarm::testing::scratch(name);
  EXPECT_EQ(spawn({"run", kScenarios + "paper_fig4.yaml", "--frames", "--out", dir.string()}, dir.string() + ".err",
                  std::chrono::milliseconds(0), 0),
            0);
  return dir;
}

const std::vector<std::string> kLong = {"--set", "robots.count=1000", "--set", "map.width=600",
                                        "--set", "map.height=600",    "--set", "robots.start=corner"};

TEST(Signals, SigintPartWayThroughARunWithFramesLeavesThePreviousOutput) {
  const fs::path dir = complete_output("sigint_run");
  const auto before = listing(dir);
  const std::string summary = slurp(dir / "summary.json");
  std::vector<std::string> args = {"run", kScenarios + "large.yaml", "--frames", "--out", dir.string()};
  args.insert(args.end(), kLong.begin(), kLong.end());
  const fs::path err = dir.string() + ".sigint";
  EXPECT_EQ(spawn(args, err, std::chrono::milliseconds(1500), SIGINT), 130) << slurp(err);
  EXPECT_NE(slurp(err).find("hexswarm: run stopped by SIGINT; temporary files removed, nothing written"),
            std::string::npos)
      << slurp(err);
  EXPECT_EQ(listing(dir), before);
  EXPECT_EQ(slurp(dir / "summary.json"), summary);
  EXPECT_FALSE(has_temporaries(dir));
}

TEST(Signals, SigtermPartWayThroughACompareWritesNothing) {
  const fs::path dir = hexswarm::testing::scratch("sigterm_compare");
  std::vector<std::string> args = {"compare", kScenarios + "large.yaml", "--runs", "4", "--out", dir.string()};
  args.insert(args.end(), kLong.begin(), kLong.end());
  const fs::path err = dir.string() + ".sigterm";
  EXPECT_EQ(spawn(args, err, std::chrono::milliseconds(1500), SIGTERM), 143) << slurp(err);
  EXPECT_NE(slurp(err).find("compare stopped by SIGTERM"), std::string::npos) << slurp(err);
  EXPECT_FALSE(fs::exists(dir));
}

TEST(WriteFailures, AFileLimitReachedWhileWritingFramesLeavesThePreviousOutput) {
  const fs::path dir = complete_output("file_limit");
  const auto before = listing(dir);
  const fs::path err = dir.string() + ".limit";
  // 16 KiB: well below one frame at 1280 x 720.
  EXPECT_EQ(spawn({"run", kScenarios + "corner.yaml", "--frames", "--out", dir.string()}, err,
                  std::chrono::milliseconds(0), 0, 16 * 1024),
            1);
  EXPECT_NE(slurp(err).find("hexswarm: error: cannot write " + dir.string() + "/.frames.tmp/frame_"), std::string::npos)
      << slurp(err);
  EXPECT_NE(slurp(err).find("File too large"), std::string::npos) << slurp(err);
  EXPECT_EQ(listing(dir), before);
  EXPECT_FALSE(has_temporaries(dir));
}

TEST(WriteFailures, AnOutputDirectoryThatCannotBeMadeIsNamed) {
  const fs::path err = hexswarm::testing::scratch("no_dir.err");
  EXPECT_EQ(
      spawn({"run", kScenarios + "paper_fig4.yaml", "--out", "/dev/null/out"}, err, std::chrono::milliseconds(0), 0),
      1);
  EXPECT_NE(slurp(err).find("cannot create the output directory /dev/null/out"), std::string::npos) << slurp(err);
}

}  // namespace
