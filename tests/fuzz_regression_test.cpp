// Replays every input that ever made the scenario fuzzer fail (tests/fuzz/regressions/), and the
// shipped scenarios it is seeded with, through the same function: each must end in a clear error or a
// scenario ready to run, never in another exception or a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz/scenario_input.hpp"

namespace fs = std::filesystem;

namespace {

void replay_all(const fs::path& dir) {
  int replayed = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(hexswarm::fuzz::scenario_input(bytes.data(), bytes.size()));
    ++replayed;
  }
  EXPECT_GT(replayed, 0) << dir;
}

TEST(Fuzz, EveryInputThatOnceFailedIsHandled) { replay_all(fs::path(HEXSWARM_SOURCE_DIR) / "tests/fuzz/regressions"); }

TEST(Fuzz, TheSeedCorpusIsHandled) { replay_all(fs::path(HEXSWARM_SOURCE_DIR) / "scenarios"); }

}  // namespace
