#include "hexswarm/io/report.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include "provenance_json.hpp"

namespace hexswarm {
namespace {

// The two-sided 95% interval's quantile of Student's t with df degrees of freedom, for every df: a
// table cut off at 30 with the normal 1.96 beyond understated the interval by 2-4% at 32 to 60 runs.
double t975(int df) {
  if (df < 1) return 0;
  return boost::math::quantile(boost::math::students_t_distribution<double>(df), 0.975);
}

nlohmann::ordered_json stat_json(const Stat& s) { return {{"mean", s.mean}, {"std", s.std}, {"ci95", s.ci95}}; }
// A statistic with the runs it is over (compare.json's headline figures).
nlohmann::ordered_json counted_json(const Stat& s) {
  return {{"n", s.n}, {"mean", s.mean}, {"std", s.std}, {"ci95", s.ci95}};
}

std::vector<double> field(const std::vector<RunResult>& runs, double (*get)(const RunResult&)) {
  std::vector<double> v;
  for (const auto& r : runs) v.push_back(get(r));
  return v;
}

double ratio_to_bound(const RunResult& r) { return r.lower_bound > 0 ? completion_steps(r) / r.lower_bound : 0.0; }

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = std::floor(p * static_cast<double>(v.size()));
  return v[static_cast<std::size_t>(std::min(static_cast<double>(v.size() - 1), at))];
}

// Cell-to-cell transit times in steps: how many, their mean and 95th percentile.
nlohmann::ordered_json transit_json(const std::vector<double>& steps) {
  return {{"moves", steps.size()}, {"mean", describe(steps).mean}, {"p95", percentile(steps, 0.95)}};
}

nlohmann::ordered_json motion_json(const MotionResult& m) {
  nlohmann::ordered_json j;
  j["seconds_per_step"] = m.seconds_per_step;
  j["time_step"] = m.time_step;
  j["decisions_per_step"] = m.decisions_per_step;
  j["transit_steps"] = transit_json(m.transit_steps);
  j["driving_steps"] = m.driving_steps;
  j["escapes"] = m.escapes;
  j["rooms_made"] = m.rooms_made;
  j["lost_steps"] = m.lost_steps;
  return j;
}

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

// Steps from `from` to `to` for every task that got to `to`.
std::vector<double> task_spans(const RunResult& r, Tick TaskOutcome::*from, Tick TaskOutcome::*to) {
  std::vector<double> out;
  if (r.tasks)
    for (const TaskOutcome& t : r.tasks->tasks)
      if (t.*to >= 0) out.push_back(static_cast<double>(t.*to - t.*from));
  return out;
}
// From discovery to solution.
std::vector<double> task_latencies(const RunResult& r) {
  return task_spans(r, &TaskOutcome::found_at, &TaskOutcome::solved_at);
}

int tasks_solved(const RunResult& r) { return static_cast<int>(task_latencies(r).size()); }

nlohmann::ordered_json mean_and_max(const std::vector<double>& v) {
  return {{"mean", describe(v).mean}, {"max", v.empty() ? 0.0 : *std::max_element(v.begin(), v.end())}};
}

const char* kind_name(TaskKind k) {
  switch (k) {
    case TaskKind::Rescue:
      return "rescue";
    case TaskKind::Fire:
      return "fire";
    case TaskKind::Listed:
      break;
  }
  return "task";
}

// tasks_total, tasks_solved, task_latency (steps from a task's discovery to its solution),
// task_detection (from its appearance to its discovery) and each task.
void add_tasks(const RunResult& r, nlohmann::ordered_json& j) {
  const TaskResult& t = *r.tasks;
  const std::vector<double> latency = task_latencies(r);
  j["task_allocation"] = t.allocator;
  j["tasks_total"] = t.tasks.size();
  j["tasks_solved"] = latency.size();
  j["tasks_unsolvable"] =
      std::count_if(t.tasks.begin(), t.tasks.end(), [](const TaskOutcome& o) { return o.unsolvable; });
  j["task_latency"] = mean_and_max(latency);
  // From appearance to discovery: how long the search took to notice a task.
  j["task_detection"] = mean_and_max(task_spans(r, &TaskOutcome::appears, &TaskOutcome::found_at));
  j["period_share"] = t.period_share;
  j["approach_connected_fraction"] = t.approach_connected_fraction;
  j["task_messages"] = {{"sent", t.messages.sent},
                        {"delivered", t.messages.delivered},
                        {"lost", t.messages.lost},
                        {"unreachable", t.messages.unreachable},
                        {"hops", t.messages.hops}};
  j["allocation_counters"] = t.counters;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const TaskOutcome& o : t.tasks) {
    list.push_back({{"cell", {o.cell.col, o.cell.row}},
                    {"robots", o.robots},
                    {"duration", o.duration},
                    {"appears", o.appears},
                    {"found_at", o.found_at},
                    {"finder", o.finder},
                    {"solved_at", o.solved_at},
                    {"unsolvable", o.unsolvable}});
    if (r.civilians) list.back()["died_at"] = o.expired_at;
    if (r.buildings) {
      list.back()["kind"] = kind_name(o.kind);
      list.back()["burnt_out_at"] = o.kind == TaskKind::Fire ? o.expired_at : -1;
    }
  }
  j["tasks"] = list;
}

// The buried civilians at the run's end and rcrs-server's score of them.
void add_civilians(const CivilianResult& c, nlohmann::ordered_json& j) {
  j["civilians"] = {{"total", c.total}, {"saved", c.saved}, {"dead", c.dead}, {"hp", c.hp_sum}};
  j["score"] = c.score;
}

// The buildings at the run's end by fire state, and rcrs-server's building damage score.
void add_buildings(const BuildingResult& b, nlohmann::ordered_json& j) {
  j["buildings"] = {{"total", b.total},
                    {"unburnt", b.unburnt},
                    {"burning", b.burning},
                    {"extinguished", b.extinguished},
                    {"burnt_out", b.burnt_out},
                    {"reignited", b.reignited}};
  j["building_score"] = b.score;
}

// Over a motion-level variant's runs: collisions, clearance, transit times and where time was lost.
void add_motion_stats(const std::vector<RunResult>& rs, nlohmann::ordered_json& e) {
  std::uint64_t rr = 0, ro = 0, rw = 0;
  double clearance = std::numeric_limits<double>::infinity();
  std::vector<double> transits;
  std::map<std::string, std::vector<double>> lost;
  std::vector<double> seconds;
  for (const RunResult& r : rs) {
    const MotionResult& m = *r.motion;
    rr += m.robot_robot;
    ro += m.robot_obstacle;
    rw += m.robot_wall;
    clearance = std::min(clearance, m.min_clearance);
    transits.insert(transits.end(), m.transit_steps.begin(), m.transit_steps.end());
    for (const auto& [k, v] : m.lost_steps) lost[k].push_back(v);
    seconds.push_back(m.completion_seconds);
  }
  e["completion_seconds"] = stat_json(describe(seconds));
  e["collisions"] = {{"robot_robot", rr}, {"robot_obstacle", ro}, {"robot_wall", rw}};
  e["min_clearance"] = clearance;
  e["transit_steps"] = transit_json(transits);
  for (const auto& [k, v] : lost) e["lost_steps"][k] = stat_json(describe(v));
  e["seconds_per_step"] = rs.front().motion->seconds_per_step;
}

// Every run's own values, in seed order, so that users can run their own tests or plots.
nlohmann::ordered_json per_seed_json(const std::vector<RunResult>& rs) {
  nlohmann::ordered_json p;
  auto column = [&](const char* name, auto get) {
    nlohmann::ordered_json values = nlohmann::ordered_json::array();
    for (const RunResult& r : rs) values.push_back(get(r));
    p[name] = values;
  };
  column("seed", [](const RunResult& r) { return r.seed; });
  column("completed", [](const RunResult& r) { return r.completed; });
  column("completion_time", [](const RunResult& r) { return completion_steps(r); });
  column("lower_bound", [](const RunResult& r) { return r.lower_bound; });
  column("completion_over_lower_bound", ratio_to_bound);
  column("overlap_cells", [](const RunResult& r) { return r.overlap_cells; });
  column("connected_fraction", [](const RunResult& r) { return r.connected_fraction; });
  column("largest_network_share", [](const RunResult& r) { return r.largest_network_share; });
  column("messages", [](const RunResult& r) { return r.messages; });
  column("robots_failed", [](const RunResult& r) { return r.robots_failed; });
  if (!rs.empty() && rs.front().tasks) column("tasks_solved", tasks_solved);
  if (!rs.empty() && rs.front().civilians) {
    column("civilians_saved", [](const RunResult& r) { return r.civilians->saved; });
    column("score", [](const RunResult& r) { return r.civilians->score; });
  }
  if (!rs.empty() && rs.front().buildings) {
    column("buildings_burnt_out", [](const RunResult& r) { return r.buildings->burnt_out; });
    column("building_score", [](const RunResult& r) { return r.buildings->score; });
  }
  return p;
}

}  // namespace

Stat describe(const std::vector<double>& values) {
  Stat s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) return s;
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  double sq = 0;
  for (double v : values) sq += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(sq / (s.n - 1));
  s.ci95 = t975(s.n - 1) * s.std / std::sqrt(static_cast<double>(s.n));
  return s;
}

Stat describe_sums(int n, double sum, double sum_sq) {
  Stat s;
  s.n = n;
  if (n == 0) return s;
  s.mean = sum / n;
  if (n < 2) return s;
  s.std = std::sqrt(std::max(0.0, (sum_sq - sum * s.mean) / (n - 1)));
  s.ci95 = t975(n - 1) * s.std / std::sqrt(static_cast<double>(n));
  return s;
}

namespace {

nlohmann::ordered_json profile_object(const RunProfile& p) {
  const RadioCensus& c = p.radio;
  return {{"failures_s", p.failures_s},
          {"radio_s", p.radio_s},
          {"decide_s", p.decide_s},
          {"act_s", p.act_s},
          {"observe_s", p.observe_s},
          {"total_s", p.total_s},
          {"radio",
           {{"deliveries", c.deliveries},
            {"entries_received", c.entries_received},
            {"cells_received", c.cells_received},
            {"beliefs_copied", c.beliefs_copied},
            {"merges", c.merges},
            {"peak_in_flight", c.peak_in_flight}}}};
}

}  // namespace

std::string profile_json(const RunResult& r) { return profile_object(r.profile).dump(2) + "\n"; }

std::string summary_json(const RunResult& r, bool with_profile) {
  nlohmann::ordered_json j;
  j["scenario"] = r.scenario;
  j["strategy"] = r.strategy;
  if (!r.strategy_note.empty()) j["strategy_note"] = r.strategy_note;
  j["level"] = r.motion ? "motion" : "grid";
  j["seed"] = r.seed;
  j["comm_share"] = r.share;
  j["completed"] = r.completed;
  j["status"] = r.status;
  j["completion_time"] = r.completion_time;
  j["step_limit"] = r.step_limit;
  if (r.motion) j["completion_seconds"] = r.motion->completion_seconds;
  j["cells_total"] = r.cells_total;
  j["cells_explored"] = r.cells_explored;
  j["lower_bound"] = r.lower_bound;
  j["completion_over_lower_bound"] = ratio_to_bound(r);
  j["connected_fraction"] = r.connected_fraction;
  j["largest_network_share"] = r.largest_network_share;
  j["overlap_cells"] = r.overlap_cells;
  j["messages"] = r.messages;
  j["delistings"] = r.delistings;
  j["false_delistings"] = r.false_delistings;
  j["robots_failed"] = r.robots_failed;
  j["explorations_interrupted"] = r.explorations_interrupted;
  std::vector<double> reconnect(r.reconnect_times.begin(), r.reconnect_times.end());
  j["reconnect_time"] = {{"mean", describe(reconnect).mean},
                         {"max", reconnect.empty() ? 0.0 : *std::max_element(reconnect.begin(), reconnect.end())},
                         {"reconnected", reconnect.size()},
                         {"never", r.never_reconnected}};
  j["strays"] = r.strays;
  j["strays_joined"] = r.strays_joined;
  j["stray_join_times"] = r.stray_join_times;
  j["max_belief_objects"] = r.max_belief_objects;
  j["network_splits"] = r.network_splits;
  j["strategy_counters"] = r.strategy_counters;
  if (r.tasks) add_tasks(r, j);
  if (r.civilians) add_civilians(*r.civilians, j);
  if (r.buildings) add_buildings(*r.buildings, j);
  if (r.motion) {
    const MotionResult& m = *r.motion;
    j["collisions"] = {
        {"robot_robot", m.robot_robot}, {"robot_obstacle", m.robot_obstacle}, {"robot_wall", m.robot_wall}};
    j["min_clearance"] = m.min_clearance;
    j["faults"] = m.fault_count;
    j["motion"] = motion_json(m);
  }
  j["provenance"] = provenance_json(r.provenance);
  if (with_profile) j["profile"] = profile_object(r.profile);
  return j.dump(2) + "\n";
}

double completion_steps(const RunResult& r) {
  return r.motion ? r.motion->completion_seconds / r.motion->seconds_per_step : r.completion_time;
}

std::string coverage_csv(const RunResult& r) {
  // time is in grid steps; at the motion level a step holds several ticks, and seconds are given too.
  std::string out = "time,explored_fraction,networks,largest_network_share";
  if (r.motion) out += ",seconds";
  if (r.civilians) out += ",civilians_saved,civilians_dead";
  out += r.buildings ? ",buildings_burning,buildings_burnt_out\n" : "\n";
  // The rescues' ends, in grid steps, in order: the civilians saved and dead by each sample's time.
  std::vector<Tick> saved, dead;
  if (r.civilians)
    for (const TaskOutcome& t : r.tasks->tasks) {
      if (t.kind != TaskKind::Rescue) continue;
      if (t.expired_at >= 0) dead.push_back(t.expired_at);
      if (t.solved_at >= 0) saved.push_back(t.solved_at);
    }
  std::sort(saved.begin(), saved.end());
  std::sort(dead.begin(), dead.end());
  auto by = [](const std::vector<Tick>& ends, double step) {
    return std::upper_bound(ends.begin(), ends.end(), step, [](double v, Tick e) { return v < static_cast<double>(e); }) -
           ends.begin();
  };
  for (const auto& s : r.coverage) {
    const double step = static_cast<double>(s.time) / r.ticks_per_step;
    out += r.motion ? fixed(step, 3) : std::to_string(s.time);
    out += "," + fixed(s.explored_fraction, 6) + "," + std::to_string(s.networks) + "," +
           fixed(s.largest_network_share, 6);
    if (r.motion) out += "," + fixed(s.time * r.motion->seconds_per_step / r.ticks_per_step, 3);
    if (r.civilians) out += "," + std::to_string(by(saved, step)) + "," + std::to_string(by(dead, step));
    if (r.buildings && !r.buildings->by_step.empty()) {
      // As they stood at the end of the last whole step.
      const auto& counts = r.buildings->by_step;
      const auto at = std::min(counts.size() - 1, static_cast<std::size_t>(std::floor(step)));
      out += "," + std::to_string(counts[at].first) + "," + std::to_string(counts[at].second);
    }
    out += "\n";
  }
  return out;
}

Censored censored_completion(std::vector<double> completions, int runs, double step_limit) {
  Censored c;
  c.step_limit = step_limit;
  std::sort(completions.begin(), completions.end());
  std::vector<double> capped;
  for (double v : completions) capped.push_back(std::min(v, step_limit));
  capped.resize(static_cast<std::size_t>(std::max(runs, 0)), step_limit);
  c.restricted = describe(capped);
  // Kaplan-Meier's median: the first completion by which at least half of all the runs had completed.
  const std::size_t half = (static_cast<std::size_t>(std::max(runs, 0)) + 1) / 2;
  if (half > 0 && half <= completions.size()) c.median = completions[half - 1];
  return c;
}

CompareHeadlines compare_headlines(const std::vector<std::string>& strategies,
                                   const std::vector<std::vector<RunResult>>& runs) {
  CompareHeadlines out;
  for (std::size_t s = 0; s < strategies.size(); ++s) {
    const auto& rs = runs[s];
    VariantHeadline h;
    h.label = strategies[s];
    h.runs = static_cast<int>(rs.size());
    // Completion figures are over the runs that completed (with failures, some may end all_failed).
    std::vector<RunResult> done;
    std::copy_if(rs.begin(), rs.end(), std::back_inserter(done), [](const RunResult& r) { return r.completed; });
    h.completed = static_cast<int>(done.size());
    // In grid steps; at the motion level completion_seconds / seconds_per_step, the timing the grid model assumes.
    for (const RunResult& r : rs)
      if (!r.completed) ++h.not_completed[r.status];
    h.completion = describe(field(done, completion_steps));
    h.over_bound = describe(field(done, ratio_to_bound));
    h.connected = describe(field(rs, [](const RunResult& r) { return r.connected_fraction; }));
    double step_limit = 0;
    for (const RunResult& r : rs) step_limit = std::max(step_limit, static_cast<double>(r.step_limit));
    h.censored = censored_completion(field(done, completion_steps), h.runs, step_limit);
    out.variants.push_back(h);
  }
  for (std::size_t a = 0; a < strategies.size(); ++a) {
    for (std::size_t b = a + 1; b < strategies.size(); ++b) {
      std::vector<double> per_seed;
      double sa = 0, sb = 0;
      for (std::size_t i = 0; i < runs[a].size(); ++i) {
        if (!runs[a][i].completed || !runs[b][i].completed) continue;
        per_seed.push_back(completion_steps(runs[a][i]) / std::max(1.0, completion_steps(runs[b][i])));
        sa += completion_steps(runs[a][i]);
        sb += completion_steps(runs[b][i]);
      }
      out.ratios.push_back({strategies[a] + "/" + strategies[b], describe(per_seed), static_cast<int>(per_seed.size()),
                            sb > 0 ? sa / sb : 0.0});
    }
  }
  return out;
}

std::string compare_json(const std::string& scenario, const std::vector<std::string>& strategies,
                         const std::vector<std::vector<RunResult>>& runs) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario;
  if (!runs.empty() && !runs.front().empty()) j["provenance"] = provenance_json(runs.front().front().provenance);
  j["runs"] = runs.empty() ? 0 : runs.front().size();
  // The paired seeds, every one from first to last.
  if (!runs.empty() && !runs.front().empty())
    j["seeds"] = {{"first", runs.front().front().seed}, {"last", runs.front().back().seed}};
  const CompareHeadlines headlines = compare_headlines(strategies, runs);
  nlohmann::ordered_json per;
  for (std::size_t s = 0; s < strategies.size(); ++s) {
    const auto& rs = runs[s];
    const VariantHeadline& h = headlines.variants[s];
    nlohmann::ordered_json e;
    if (!rs.empty() && !rs.front().strategy_note.empty()) e["note"] = rs.front().strategy_note;
    e["runs"] = h.runs;
    e["completed"] = h.completed;
    nlohmann::ordered_json why = nlohmann::ordered_json::object();
    for (const auto& [status, n] : h.not_completed) why[status] = n;
    e["not_completed"] = why;
    e["level"] = rs.empty() || !rs.front().motion ? "grid" : "motion";
    e["comm_share"] = rs.empty() ? "" : rs.front().share;
    std::vector<RunResult> done;
    std::copy_if(rs.begin(), rs.end(), std::back_inserter(done), [](const RunResult& r) { return r.completed; });
    e["completion_time"] = counted_json(h.completion);
    auto restricted = counted_json(h.censored.restricted);
    restricted["step_limit"] = h.censored.step_limit;
    e["completion_time_restricted"] = restricted;
    e["completion_time_median"] =
        h.censored.median ? nlohmann::ordered_json(*h.censored.median) : nlohmann::ordered_json(nullptr);
    e["lower_bound"] = stat_json(describe(field(rs, [](const RunResult& r) { return double(r.lower_bound); })));
    e["completion_over_lower_bound"] = counted_json(h.over_bound);
    e["runs_below_lower_bound"] =
        std::count_if(done.begin(), done.end(), [](const RunResult& r) { return completion_steps(r) < r.lower_bound; });
    e["robots_failed"] = stat_json(describe(field(rs, [](const RunResult& r) { return double(r.robots_failed); })));
    e["explorations_interrupted"] =
        stat_json(describe(field(rs, [](const RunResult& r) { return double(r.explorations_interrupted); })));
    std::vector<double> reconnects;
    for (const auto& r : rs) reconnects.insert(reconnects.end(), r.reconnect_times.begin(), r.reconnect_times.end());
    e["reconnect_time"] = stat_json(describe(reconnects));  // over every failure of every run that healed
    e["never_reconnected"] =
        stat_json(describe(field(rs, [](const RunResult& r) { return double(r.never_reconnected); })));
    e["delistings"] = stat_json(describe(field(rs, [](const RunResult& r) { return double(r.delistings); })));
    e["false_delistings"] =
        stat_json(describe(field(rs, [](const RunResult& r) { return double(r.false_delistings); })));
    e["overlap_cells"] = stat_json(describe(field(rs, [](const RunResult& r) { return double(r.overlap_cells); })));
    e["connected_fraction"] = stat_json(h.connected);
    e["largest_network_share"] =
        stat_json(describe(field(rs, [](const RunResult& r) { return r.largest_network_share; })));
    e["messages"] = stat_json(describe(field(rs, [](const RunResult& r) { return double(r.messages); })));
    std::map<std::string, std::vector<double>> counters;
    for (const auto& r : rs)
      for (const auto& [k, v] : r.strategy_counters) counters[k].push_back(double(v));
    for (const auto& [k, v] : counters) e["strategy_counters"][k] = stat_json(describe(v));
    if (!rs.empty() && rs.front().motion) add_motion_stats(rs, e);
    e["per_seed"] = per_seed_json(rs);
    if (!rs.empty() && rs.front().tasks) {
      e["tasks_solved"] = stat_json(describe(field(rs, [](const RunResult& r) { return double(tasks_solved(r)); })));
      std::vector<double> latency;
      for (const auto& r : rs) {
        const auto l = task_latencies(r);
        latency.insert(latency.end(), l.begin(), l.end());
      }
      e["task_latency"] = stat_json(describe(latency));  // over every task solved in every run
    }
    if (!rs.empty() && rs.front().civilians) {
      e["civilians_saved"] = stat_json(describe(field(rs, [](const RunResult& r) { return double(r.civilians->saved); })));
      e["civilians_dead"] = stat_json(describe(field(rs, [](const RunResult& r) { return double(r.civilians->dead); })));
      e["score"] = stat_json(describe(field(rs, [](const RunResult& r) { return r.civilians->score; })));
    }
    if (!rs.empty() && rs.front().buildings) {
      e["buildings_burnt_out"] =
          stat_json(describe(field(rs, [](const RunResult& r) { return double(r.buildings->burnt_out); })));
      e["building_score"] = stat_json(describe(field(rs, [](const RunResult& r) { return r.buildings->score; })));
    }
    per[strategies[s]] = e;
  }
  j["strategies"] = per;
  // Paired ratios: per seed a/b over the seeds both completed, then their mean and CI; and the ratio of
  // the means beside it.
  nlohmann::ordered_json ratios;
  for (const PairedRatio& r : headlines.ratios) {
    auto e = stat_json(r.ratio);
    e["pairs"] = r.pairs;
    e["ratio_of_means"] = r.ratio_of_means;
    ratios[r.name] = e;
  }
  j["ratios"] = ratios;
  return j.dump(2) + "\n";
}

std::vector<CoverageBand> coverage_bands(const std::vector<std::vector<RunResult>>& runs) {
  // Sampled once per grid step, so that levels with several ticks per step line up.
  std::size_t longest = 0;
  for (const auto& rs : runs)
    for (const auto& r : rs)
      longest = std::max(longest, (r.coverage.size() - 1) / static_cast<std::size_t>(r.ticks_per_step) + 1);
  std::vector<CoverageBand> bands(runs.size());
  for (std::size_t s = 0; s < runs.size(); ++s) {
    for (std::size_t t = 0; t < longest; ++t) {
      double sum = 0, lo = 1, hi = 0;
      for (const auto& r : runs[s]) {
        const auto at = std::min(t * static_cast<std::size_t>(r.ticks_per_step), r.coverage.size() - 1);
        const double f = r.coverage[at].explored_fraction;
        sum += f;
        lo = std::min(lo, f);
        hi = std::max(hi, f);
      }
      bands[s].mean.push_back(runs[s].empty() ? 0 : sum / static_cast<double>(runs[s].size()));
      bands[s].low.push_back(lo);
      bands[s].high.push_back(hi);
    }
  }
  return bands;
}

std::string compare_coverage_csv(const std::vector<std::string>& strategies, const std::vector<CoverageBand>& bands) {
  std::string out = "time";
  for (const auto& s : strategies) out += "," + s + "_mean," + s + "_min," + s + "_max";
  out += "\n";
  const std::size_t ticks = bands.empty() ? 0 : bands.front().mean.size();
  for (std::size_t t = 0; t < ticks; ++t) {
    out += std::to_string(t);
    for (const auto& b : bands) out += "," + fixed(b.mean[t], 6) + "," + fixed(b.low[t], 6) + "," + fixed(b.high[t], 6);
    out += "\n";
  }
  return out;
}

}  // namespace hexswarm
