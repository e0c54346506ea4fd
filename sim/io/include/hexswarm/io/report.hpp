#pragma once
// Output files (docs/outputs.md): summary.json and coverage.csv for a run, compare.json for a
// batch of paired runs, each rendered to text (io/files.hpp writes them).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hexswarm/api/series.hpp"
#include "hexswarm/engine/run_result.hpp"

namespace hexswarm {

struct Stat {
  int n = 0;
  double mean = 0;
  double std = 0;   // sample standard deviation
  double ci95 = 0;  // half-width of the 95% confidence interval of the mean (Student's t)
};
Stat describe(const std::vector<double>& values);
// The same from running sums (n values, their sum and the sum of their squares), for streams.
Stat describe_sums(int n, double sum, double sum_sq);

// summary.json's text (indented, with a final newline). Without its wall-time `profile`, it is the same
// byte for byte for a scenario and seed wherever and however it runs (a sweep's jobs write it so).
std::string summary_json(const RunResult& r, bool with_profile = true);
// The wall time of each phase: summary.json's `profile`, on its own.
std::string profile_json(const RunResult& r);
// Completion in grid steps: completion_time at the grid level, completion_seconds / seconds_per_step at the
// motion level (what the grid model's one step per move predicts it to be).
double completion_steps(const RunResult& r);
std::string coverage_csv(const RunResult& r);

// runs[s][i] is variant s (named strategies[s]) on seed base + i: pairs share an index.

// A run that did not complete is right-censored: it had not finished by its step limit (one whose robots
// all failed never would). Beside the figures over the runs that completed stand two over every run
// (docs/outputs.md says why these): the restricted mean, each run's completion capped at the step limit
// and a run that did not complete counted at it, which with the one limit all runs share is the area
// under the Kaplan-Meier curve up to it; and Kaplan-Meier's median, the first completion by which at
// least half of all the runs had completed (none when fewer than half did).
struct Censored {
  double step_limit = 0;
  Stat restricted;
  std::optional<double> median;
};
// From the completion (steps) of each run that completed, the number of runs in all and the step limit.
Censored censored_completion(std::vector<double> completions, int runs, double step_limit);

// A comparison's headline figures, as compare.json holds them and the console prints them.
struct VariantHeadline {
  std::string label;
  int runs = 0;
  int completed = 0;
  std::map<std::string, int> not_completed;  // by status: tick_limit, all_failed, unsolvable_tasks
  Stat completion;  // grid steps (completion_steps), over the runs that completed
  Stat over_bound;  // completion / lower bound, over the runs that completed
  Stat connected;   // connected_fraction, over every run
  Censored censored;  // over every run, at the largest of the runs' step limits
};
// a/b per seed over the seeds where both completed, and the ratio of the means over the same seeds.
struct PairedRatio {
  std::string name;  // "a/b"
  Stat ratio;
  int pairs = 0;
  double ratio_of_means = 0;
};
struct CompareHeadlines {
  std::vector<VariantHeadline> variants;
  std::vector<PairedRatio> ratios;  // every pair a/b with a listed before b
};
CompareHeadlines compare_headlines(const std::vector<std::string>& strategies,
                                   const std::vector<std::vector<RunResult>>& runs);

// compare.json's text (indented, with a final newline).
std::string compare_json(const std::string& scenario, const std::vector<std::string>& strategies,
                         const std::vector<std::vector<RunResult>>& runs);
// Coverage per grid step over each strategy's runs. All bands of one comparison run to its longest run's
// end (a finished run stays at its final coverage).
std::vector<CoverageBand> coverage_bands(const std::vector<std::vector<RunResult>>& runs);
// One row per tick: time, then mean, min and max for each strategy.
std::string compare_coverage_csv(const std::vector<std::string>& strategies, const std::vector<CoverageBand>& bands);

}  // namespace hexswarm
