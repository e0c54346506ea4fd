// The guides' code works as it stands on their pages: the own strategy compiled from
// docs/guide-own-strategy.md (tests/CMakeLists.txt extracts it), registered, selected by the guide's
// scenario, validated and compared.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "helpers.hpp"
#include "hexswarm/engine/batch.hpp"

namespace hexswarm {

StrategyInfo nearest_unexplored_info();  // from the guide

namespace {

// The ```yaml block of a guide whose first line is "# file: NAME". (Plain finds, not std::regex: GCC 12
// warns inside <regex> under the sanitizer build's -O1.)
std::string guide_file(const std::string& guide, const std::string& name) {
  std::ifstream in(std::string(HEXSWARM_SOURCE_DIR) + "/docs/" + guide);
  std::stringstream text;
  text << in.rdbuf();
  const std::string page = text.str(), opening = "```yaml\n";
  const std::size_t start = page.find(opening + "# file: " + name + "\n");
  if (start == std::string::npos) return "";
  const std::size_t end = page.find("```", start + opening.size());
  return page.substr(start + opening.size(), end - start - opening.size());
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(Guides, OwnStrategyGuideBuildsRunsAndValidates) {
  Registry registry = testing::components();
  registry.add(nearest_unexplored_info());
  // hexswarm list and keys, as the guide shows them.
  EXPECT_NE(registry.listing().find("strategy  nearest_unexplored  every robot to its nearest"), std::string::npos)
      << registry.listing();
  EXPECT_EQ(keys_listing(registry, "nearest_unexplored").rfind("nearest_unexplored.reach  integer  64  1..4096", 0), 0U)
      << keys_listing(registry, "nearest_unexplored");
  // The guide's scenario selects it and sets its option.
  const std::string yaml = guide_file("guide-own-strategy.md", "mine.yaml");
  ASSERT_FALSE(yaml.empty());
  const LoadedScenario loaded = parse_scenario(yaml, "mine.yaml", {}, registry);
  const Scenario& s = loaded.scenario;
  EXPECT_EQ(s.strategy, "nearest_unexplored");
  EXPECT_EQ(s.options("nearest_unexplored").integer("reach"), 12);
  // run, then compare with gebea over paired seeds.
  const auto runs = run_paired(
      s, {{"nearest_unexplored"}, {"gebea"}}, 3,
      [&](const Scenario& sc, const Variant& v) {
        return run_grid(sc, *loaded.site, *make_strategy(registry, sc, v.strategy));
      },
      2);
  for (const RunResult& r : runs[0]) {
    EXPECT_TRUE(r.completed) << r.status;
    EXPECT_GE(r.completion_time, r.lower_bound);
  }
  // Its option is validated like any key.
  try {
    parse_scenario(yaml + "nearest_unexplored: {reach: 0}\n", "mine.yaml", {}, registry);
    FAIL() << "a section given twice was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("nearest_unexplored: given twice"), std::string::npos) << e.what();
  }
  try {
    parse_scenario(replaced(yaml, "reach: 12", "reach: 0"), "mine.yaml", {}, registry);
    FAIL() << "reach 0 accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("nearest_unexplored.reach: must be between 1 and 4096, got 0"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hexswarm
