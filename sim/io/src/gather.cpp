// gather: runs.csv (one row per run) and table.csv (per point, strategy and level), reading the jobs'
// summaries one point at a time; what the charts draw is kept as running sums.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "hexswarm/core/files.hpp"
#include "hexswarm/io/report.hpp"
#include "hexswarm/io/sweep.hpp"

namespace hexswarm::sweep {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMaxHeatMaps = 16;

// Summary keys runs.csv has columns of its own for, or leaves out (text, wall times).
const std::set<std::string> kNotMetrics = {"scenario", "strategy", "strategy_note", "level", "seed", "profile"};

using Flat = std::vector<std::pair<std::string, std::string>>;

// A summary's scalars by dotted path (collisions.robot_robot), as summary.json writes them; lists are left
// out (they are per task or per stray, not per run).
void flatten(const nlohmann::ordered_json& j, const std::string& prefix, Flat& out) {
  for (const auto& [key, value] : j.items()) {
    if (prefix.empty() && kNotMetrics.count(key)) continue;
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object())
      flatten(value, path, out);
    else if (value.is_string())
      out.emplace_back(path, value.get<std::string>());
    else if (!value.is_array())
      out.emplace_back(path, value.dump());
  }
}

nlohmann::ordered_json read_summary(const Plan& plan, const Job& job) {
  std::ifstream in(fs::path(job_dir(plan, job)) / "summary.json");
  try {
    return nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(job_dir(plan, job) + "/summary.json: " + e.what());
  }
}

std::string csv(const std::string& field) {
  if (field.find_first_of(",\"\n") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v) { return std::isnan(v) ? "" : nlohmann::json(v).dump(); }

// The axes' values of a job: the last overrides, one per axis.
std::vector<std::string> axis_values(const Plan& plan, const Job& job) {
  std::vector<std::string> out;
  for (std::size_t i = job.overrides.size() - plan.axes.size(); i < job.overrides.size(); ++i)
    out.push_back(job.overrides[i].value);
  return out;
}

// What table.csv and the charts take from one run.
struct Run {
  std::uint64_t seed = 0;
  bool completed = false;
  double steps = 0;  // completion in grid steps (at the motion level, seconds / seconds per step)
  double step_limit = 0;
  double over_bound = 0, overlap = 0, connected = 0, largest = 0, messages = 0;
};

Run run_of(const nlohmann::ordered_json& s) {
  Run r;
  r.seed = s.at("seed").get<std::uint64_t>();
  r.completed = s.at("completed").get<bool>();
  r.steps = s.contains("completion_seconds")
                ? s.at("completion_seconds").get<double>() / s.at("motion").at("seconds_per_step").get<double>()
                : s.at("completion_time").get<double>();
  r.step_limit = s.at("step_limit").get<double>();
  r.over_bound = s.at("completion_over_lower_bound").get<double>();
  r.overlap = s.at("overlap_cells").get<double>();
  r.connected = s.at("connected_fraction").get<double>();
  r.largest = s.at("largest_network_share").get<double>();
  r.messages = s.at("messages").get<double>();
  return r;
}

struct Metric {
  const char* name;
  double Run::*field;
  bool completed_only;  // completion figures are over the runs that completed, as in compare.json
};
const Metric kMetrics[] = {
    {"completion_time", &Run::steps, true},          {"completion_over_lower_bound", &Run::over_bound, true},
    {"overlap_cells", &Run::overlap, false},         {"connected_fraction", &Run::connected, false},
    {"largest_network_share", &Run::largest, false}, {"messages", &Run::messages, false}};

Stat stat_of(const std::vector<Run>& runs, const Metric& m) {
  std::vector<double> v;
  for (const Run& r : runs)
    if (r.completed || !m.completed_only) v.push_back(r.*m.field);
  return describe(v);
}

// The figures over every run that count those that did not complete (report.hpp's Censored).
Censored censored_of(const std::vector<Run>& runs) {
  std::vector<double> completions;
  double step_limit = 0;
  for (const Run& r : runs) {
    if (r.completed) completions.push_back(r.steps);
    step_limit = std::max(step_limit, r.step_limit);
  }
  return censored_completion(completions, static_cast<int>(runs.size()), step_limit);
}

// Per seed a / b over the seeds both completed, as compare.json's ratios.
Stat paired_ratio(const std::vector<Run>& a, const std::vector<Run>& b) {
  std::map<std::uint64_t, double> by_seed;
  for (const Run& r : b)
    if (r.completed) by_seed[r.seed] = r.steps;
  std::vector<double> ratios;
  for (const Run& r : a)
    if (r.completed && by_seed.count(r.seed)) ratios.push_back(r.steps / std::max(1.0, by_seed[r.seed]));
  return describe(ratios);
}

struct Sums {
  int n = 0;
  double sum = 0, sum_sq = 0;
  void add(double v) {
    ++n;
    sum += v;
    sum_sq += v * v;
  }
};

std::string variant_name(const std::string& strategy, const std::string& level) {
  return Variant{strategy, level}.label();
}

// The runs of one point, by strategy and level.
using PointRuns = std::map<std::pair<std::string, std::string>, std::vector<Run>>;

// What gather builds as it reads the plan's points one at a time: the two tables' text and the sums
// behind the charts.
class Gatherer {
 public:
  explicit Gatherer(const Plan& plan) : plan_(plan) {
    count_jobs_and_columns();
    collect_axis_values();
    for (const auto& s : plan.strategies)
      for (const auto& l : plan.levels) variants_.push_back(variant_name(s, l));
    chart_sums_.resize(plan.axes.size());
    for (std::size_t a = 0; a < plan.axes.size(); ++a)
      chart_sums_[a].assign(values_[a].size(), std::vector<Sums>(variants_.size()));
    write_headers();
  }

  // Pass 2, point by point (the plan lists each point's jobs together).
  void read_points() {
    for (std::size_t begin = 0; begin < plan_.jobs.size();) {
      std::size_t end = begin;
      while (end < plan_.jobs.size() && plan_.jobs[end].point == plan_.jobs[begin].point) ++end;
      const std::vector<std::string> point_values = axis_values(plan_, plan_.jobs[begin]);
      PointRuns runs = read_point(begin, end, point_values);
      add_table_rows(runs, point_values);
      if (plan_.axes.size() >= 2) add_to_heat_map(runs, point_values);
      begin = end;
    }
  }

  const std::string& runs_csv() const { return runs_csv_; }
  const std::string& table_csv() const { return table_csv_; }

  // Completion / lower bound against each axis, per variant.
  std::vector<AxisChart> charts() const {
    std::vector<AxisChart> out;
    for (std::size_t a = 0; a < plan_.axes.size(); ++a) {
      AxisChart c;
      c.axis = plan_.axes[a];
      c.metric = "completion / lower bound";
      c.values = values_[a];
      c.title = c.metric + " against " + c.axis + " (mean" + averaged_over(a) + ", 95% CI)";
      for (std::size_t v = 0; v < variants_.size(); ++v) {
        AxisSeries s{variants_[v], {}, {}};
        for (std::size_t i = 0; i < values_[a].size(); ++i) {
          const Sums& sums = chart_sums_[a][i][v];
          const Stat st = describe_sums(sums.n, sums.sum, sums.sum_sq);
          s.mean.push_back(st.n == 0 ? kNaN : st.mean);
          s.ci95.push_back(st.n == 0 ? kNaN : st.ci95);
        }
        c.series.push_back(std::move(s));
      }
      out.push_back(std::move(c));
    }
    return out;
  }

  // What a one-way chart of axis `a` averages over, said in its title, as each other axis changes the
  // model: " over robots.count in {100, 300} and comm.loss in {0, 0.1}", or nothing for a sweep of one axis.
  std::string averaged_over(std::size_t a) const {
    std::string out;
    for (std::size_t b = 0; b < plan_.axes.size(); ++b) {
      if (b == a) continue;
      out += (out.empty() ? " over " : " and ") + plan_.axes[b] + " in {" + join(values_[b]) + "}";
    }
    return out;
  }

  std::vector<HeatMap> heat_maps() const {
    std::vector<HeatMap> out;
    for (const auto& [rest, h] : heat_) out.push_back(h);
    return out;
  }

  int done = 0, failed = 0, pending = 0;

 private:
  // Pass 1: the jobs' states, and the metrics' columns in the order the summaries first give them.
  void count_jobs_and_columns() {
    std::set<std::string> seen;
    for (const Job& job : plan_.jobs) {
      const JobState state = job_state(plan_, job);
      done += state == JobState::Done;
      failed += state == JobState::Failed;
      pending += state == JobState::Pending;
      if (state != JobState::Done) continue;
      Flat flat;
      flatten(read_summary(plan_, job), "", flat);
      // A summary scalar an axis sets (task_allocation) has the axis's column already.
      for (const auto& [key, value] : flat)
        if (std::find(plan_.axes.begin(), plan_.axes.end(), key) == plan_.axes.end() && seen.insert(key).second)
          columns_.push_back(key);
    }
  }

  // The axes' distinct values, in order, for the charts.
  void collect_axis_values() {
    values_.resize(plan_.axes.size());
    for (const Job& job : plan_.jobs) {
      const auto v = axis_values(plan_, job);
      for (std::size_t a = 0; a < v.size(); ++a)
        if (std::find(values_[a].begin(), values_[a].end(), v[a]) == values_[a].end()) values_[a].push_back(v[a]);
    }
  }

  void write_headers() {
    runs_csv_ = "job,strategy,level,seed";
    for (const auto& a : plan_.axes) runs_csv_ += "," + csv(a);
    for (const auto& c : columns_) runs_csv_ += "," + csv(c);
    runs_csv_ += "\n";
    for (const auto& a : plan_.axes) table_csv_ += csv(a) + ",";
    table_csv_ += "strategy,level,runs,completed";
    for (const Metric& m : kMetrics)
      for (const char* part : {"_mean", "_std", "_ci95"}) table_csv_ += std::string(",") + m.name + part;
    table_csv_ += ",step_limit,completion_time_restricted_mean,completion_time_restricted_ci95,completion_time_median";
    for (const auto& other : plan_.strategies)
      for (const char* part : {"_mean", "_ci95", "_pairs"}) table_csv_ += ",completion_ratio_to_" + other + part;
    table_csv_ += "\n";
  }

  // The finished jobs [begin, end) of one point: a runs.csv row each, and their runs.
  PointRuns read_point(std::size_t begin, std::size_t end, const std::vector<std::string>& point_values) {
    PointRuns runs;
    for (std::size_t k = begin; k < end; ++k) {
      const Job& job = plan_.jobs[k];
      if (job_state(plan_, job) != JobState::Done) continue;
      const auto summary = read_summary(plan_, job);
      Flat flat;
      flatten(summary, "", flat);
      const std::map<std::string, std::string> by_key(flat.begin(), flat.end());
      runs_csv_ += csv(job.id) + "," + csv(job.strategy) + "," + csv(job.level) + "," + std::to_string(job.seed);
      for (const auto& v : point_values) runs_csv_ += "," + csv(v);
      for (const auto& c : columns_) {
        const auto it = by_key.find(c);
        runs_csv_ += "," + (it == by_key.end() ? std::string() : csv(it->second));
      }
      runs_csv_ += "\n";
      runs[{job.strategy, job.level}].push_back(run_of(summary));
    }
    return runs;
  }

  // A table.csv row per strategy and level of the point, and their runs into the charts' sums.
  void add_table_rows(PointRuns& runs, const std::vector<std::string>& point_values) {
    for (std::size_t s = 0; s < plan_.strategies.size(); ++s)
      for (std::size_t l = 0; l < plan_.levels.size(); ++l) {
        const auto& mine = runs[{plan_.strategies[s], plan_.levels[l]}];
        std::string row;
        for (const auto& v : point_values) row += csv(v) + ",";
        const auto completed = std::count_if(mine.begin(), mine.end(), [](const Run& r) { return r.completed; });
        row += csv(plan_.strategies[s]) + "," + csv(plan_.levels[l]) + "," + std::to_string(mine.size()) + "," +
               std::to_string(completed);
        for (const Metric& m : kMetrics) {
          const Stat st = stat_of(mine, m);
          row += st.n == 0 ? ",,," : "," + number(st.mean) + "," + number(st.std) + "," + number(st.ci95);
        }
        const Censored c = censored_of(mine);
        row += mine.empty() ? ",,,,"
                            : "," + number(c.step_limit) + "," + number(c.restricted.mean) + "," +
                                  number(c.restricted.ci95) + "," + (c.median ? number(*c.median) : "");
        for (const auto& other : plan_.strategies) {
          const Stat st = other == plan_.strategies[s] ? Stat{} : paired_ratio(mine, runs[{other, plan_.levels[l]}]);
          row += st.n == 0 ? ",,," : "," + number(st.mean) + "," + number(st.ci95) + "," + std::to_string(st.n);
        }
        table_csv_ += row + "\n";
        const std::size_t variant = s * plan_.levels.size() + l;
        for (std::size_t a = 0; a < plan_.axes.size(); ++a) {
          const std::size_t at = static_cast<std::size_t>(
              std::find(values_[a].begin(), values_[a].end(), point_values[a]) - values_[a].begin());
          for (const Run& r : mine)
            if (r.completed) chart_sums_[a][at][variant].add(r.over_bound);
        }
      }
  }

  // The point's cell of the heat map over the first two axes that the values of the others pick.
  void add_to_heat_map(PointRuns& runs, const std::vector<std::string>& point_values) {
    const std::vector<std::string> rest(point_values.begin() + 2, point_values.end());
    if (!heat_.count(rest) && heat_.size() >= kMaxHeatMaps) return;
    const bool ratio_map = plan_.strategies.size() >= 2;
    HeatMap& h = heat_[rest];
    if (h.cells.empty()) {
      h.x_axis = plan_.axes[0];
      h.y_axis = plan_.axes[1];
      h.x_values = values_[0];
      h.y_values = values_[1];
      h.cells.assign(values_[1].size(), std::vector<double>(values_[0].size(), kNaN));
      h.metric = ratio_map ? "completion, " + plan_.strategies[0] + " / " + plan_.strategies[1] + " (paired)"
                           : "completion / lower bound";
      h.ratio = ratio_map;
      h.title = h.metric + (plan_.levels.size() > 1 ? " at the " + plan_.levels[0] + " level" : "");
      for (std::size_t a = 2; a < plan_.axes.size(); ++a) {
        h.title += ", " + plan_.axes[a] + " = " + rest[a - 2];
        h.fixed.push_back(plan_.axes[a] + "=" + rest[a - 2]);
      }
    }
    const auto& first = runs[{plan_.strategies[0], plan_.levels[0]}];
    const Stat st =
        ratio_map ? paired_ratio(first, runs[{plan_.strategies[1], plan_.levels[0]}]) : stat_of(first, kMetrics[1]);
    const auto x = std::find(values_[0].begin(), values_[0].end(), point_values[0]) - values_[0].begin();
    const auto y = std::find(values_[1].begin(), values_[1].end(), point_values[1]) - values_[1].begin();
    h.cells[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = st.n == 0 ? kNaN : st.mean;
  }

  const Plan& plan_;
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> values_;  // values_[axis]: its distinct values in order
  std::vector<std::string> variants_;
  // chart_sums_[axis][value][variant]: completion / lower bound over the completed runs at that value.
  std::vector<std::vector<std::vector<Sums>>> chart_sums_;
  std::map<std::vector<std::string>, HeatMap> heat_;  // by the values of the axes after the first two
  std::string runs_csv_, table_csv_;
};

}  // namespace

Gathered gather(const Plan& plan) {
  Gatherer gatherer(plan);
  gatherer.read_points();
  write_files_atomically(plan.dir, {{"runs.csv", gatherer.runs_csv()}, {"table.csv", gatherer.table_csv()}});
  Gathered g;
  g.done = gatherer.done;
  g.failed = gatherer.failed;
  g.pending = gatherer.pending;
  g.charts = gatherer.charts();
  g.heat_maps = gatherer.heat_maps();
  return g;
}

}  // namespace hexswarm::sweep
