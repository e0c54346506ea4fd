// An output directory belongs to one process at a time, is checked before anything runs, and holds
// exactly what the last run wrote; hexswarm never deletes what it did not write (docs/outputs.md).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include "helpers.hpp"

namespace hexswarm {
namespace {

const std::string kPaper = std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/paper_fig4.yaml";

TEST(OutputDir, ASecondProcessIsRefusedAtOnceWithTheHoldersPid) {
  const auto dir = testing::scratch("held_out");
  std::filesystem::create_directories(dir);
  // This process holds the directory as a running hexswarm would.
  const int fd = ::open((dir / ".hexswarm.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string pid = std::to_string(::getpid());
  ASSERT_EQ(::pwrite(fd, pid.data(), pid.size(), 0), static_cast<ssize_t>(pid.size()));
  for (const std::string verb : {"run", "compare"}) {
    const testing::Outcome o = testing::hexswarm_cli(verb + " " + kPaper + " --out " + dir.string());
    EXPECT_EQ(o.code, 2) << verb;
    EXPECT_NE(o.err.find("in use by another hexswarm (pid " + pid + ")"), std::string::npos) << o.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "compare.json"));
  ::close(fd);
  EXPECT_EQ(testing::hexswarm_cli("run " + kPaper + " --out " + dir.string()).code, 0);
}

TEST(OutputDir, ARerunRemovesTheOutputsItDidNotWriteThisTime) {
  const auto dir = testing::scratch("rerun_out");
  ASSERT_EQ(testing::hexswarm_cli("run " + kPaper + " --frames --trace --out " + dir.string()).code, 0);
  ASSERT_TRUE(std::filesystem::exists(dir / "frames" / "frame_000000.png"));
  ASSERT_TRUE(std::filesystem::exists(dir / "trace.jsonl.gz"));
  ASSERT_EQ(testing::hexswarm_cli("run " + kPaper + " --out " + dir.string()).code, 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "frames"));
  EXPECT_FALSE(std::filesystem::exists(dir / "trace.jsonl.gz"));
  // compare's traces likewise.
  const auto cmp = testing::scratch("rerun_compare");
  ASSERT_EQ(testing::hexswarm_cli("compare " + kPaper + " --runs 2 --trace --out " + cmp.string()).code, 0);
  ASSERT_TRUE(std::filesystem::exists(cmp / "traces"));
  ASSERT_EQ(testing::hexswarm_cli("compare " + kPaper + " --runs 2 --out " + cmp.string()).code, 0);
  EXPECT_FALSE(std::filesystem::exists(cmp / "traces"));
  for (const char* kept : {"compare.json", "coverage_mean.csv", "coverage.png"})
    EXPECT_TRUE(std::filesystem::exists(cmp / kept)) << kept;
}

TEST(OutputDir, WhatHexswarmDidNotWriteIsNeverDeleted) {
  const auto dir = testing::scratch("users_out");
  std::filesystem::create_directories(dir / "frames");
  {
    std::ofstream f(dir / "frames" / "notes.txt");
    f << "mine\n";
  }
  const testing::Outcome o = testing::hexswarm_cli("run " + kPaper + " --frames --out " + dir.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("holds what hexswarm did not write"), std::string::npos) << o.err;
  EXPECT_EQ(testing::slurp(dir / "frames" / "notes.txt"), "mine\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json"));
  // A file where the directory should be, or under it: refused before any run, with the reason.
  const auto file = testing::scratch("a_file");
  {
    std::ofstream f(file);
    f << "x\n";
  }
  const testing::Outcome c = testing::hexswarm_cli("compare " + kPaper + " --runs 200 --out " + file.string());
  EXPECT_EQ(c.code, 2);
  EXPECT_NE(c.err.find("is a file, not a directory"), std::string::npos) << c.err;
  EXPECT_EQ(c.err.find("compare: 1/"), std::string::npos) << "ran before refusing: " << c.err;
  const testing::Outcome s = testing::hexswarm_cli("run " + kPaper + " --frames --out " + file.string() + "/sub");
  EXPECT_EQ(s.code, 1);
  EXPECT_NE(s.err.find("cannot create the output directory " + file.string() + "/sub: Not a directory"),
            std::string::npos)
      << s.err;
}

}  // namespace
}  // namespace hexswarm
