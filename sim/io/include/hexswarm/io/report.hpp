#pragma once
// Output files (docs/outputs.md): summary.json and coverage.csv for a run, compare.json for a
// batch of paired runs. Everything is rendered to text first and written only once all of it exists, so
// a failure never leaves half an output behind.
#include <map>
#include <string>
#include <vector>

#include "hexswarm/engine/run_result.hpp"
#include "hexswarm/api/series.hpp"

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
// compare.json's text (indented, with a final newline).
std::string compare_json(const std::string& scenario, const std::vector<std::string>& strategies,
                         const std::vector<std::vector<RunResult>>& runs);
// Coverage per grid step over each strategy's runs. All bands of one comparison run to its longest run's
// end (a finished run stays at its final coverage).
std::vector<CoverageBand> coverage_bands(const std::vector<std::vector<RunResult>>& runs);
// One row per tick: time, then mean, min and max for each strategy.
std::string compare_coverage_csv(const std::vector<std::string>& strategies, const std::vector<CoverageBand>& bands);

// Writes every (name, text) into dir, creating dir; each file goes to a temporary name first and is
// renamed into place, so readers never see a partial file.
void write_outputs(const std::string& dir, const std::map<std::string, std::string>& files);

}  // namespace hexswarm
