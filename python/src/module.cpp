// hexswarm._core: the C++ core for Python (the package python/hexswarm wraps it in Python's idioms).
// Runs release the GIL; a strategy written in Python takes it back for each decision, through a view of
// the robot's own belief and sensors that copies nothing and is valid only during that decision.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hexswarm/behaviors/components.hpp"
#include "hexswarm/engine/grid_run.hpp"
#include "hexswarm/io/report.hpp"
#include "hexswarm/io/scenario_reader.hpp"
#include "hexswarm/usecases/checks.hpp"
#include "hexswarm/usecases/compare.hpp"
#include "hexswarm/usecases/run.hpp"
#include "hexswarm/usecases/sweep.hpp"

namespace py = pybind11;
namespace hs = hexswarm;

namespace {

// The shipped components and the strategies Python registered (hexswarm.register).
hs::Registry& registry() {
  static hs::Registry r = hs::shipped_components();
  return r;
}

std::vector<hs::Override> overrides_of(const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::vector<hs::Override> out;
  for (const auto& [path, value] : pairs) out.push_back({path, value});
  return out;
}

// A view that lives only while the decision it was made for: a Python strategy that keeps it gets an
// error when it uses it later, rather than reading freed memory.
template <class T>
class Scoped {
 public:
  explicit Scoped(const T* target, std::shared_ptr<bool> alive) : target_(target), alive_(std::move(alive)) {}
  const T& get() const {
    if (!*alive_) throw py::value_error("a view is valid only during the decide() call it was given to");
    return *target_;
  }

 private:
  const T* target_;
  std::shared_ptr<bool> alive_;
};

// The map of a run, valid while the run lasts (a strategy may keep it from reset() on).
struct MapView {
  const hs::HexMap* map_;
  std::shared_ptr<hs::PathFinder> paths;
  std::shared_ptr<bool> alive;
  const hs::HexMap* map() const {
    if (!*alive) throw py::value_error("a map is valid only during the run it was given for");
    return map_;
  }
  void check(hs::CellId c) const {
    if (c < 0 || c >= map()->cell_count()) throw py::index_error("no cell " + std::to_string(c));
  }
  std::vector<hs::CellId> neighbours(hs::CellId c) const {
    check(c);
    std::array<hs::CellId, 6> nb{};
    const int n = map()->neighbours(c, nb);
    std::vector<hs::CellId> out;
    for (int k = 0; k < n; ++k)
      if (map()->passable(nb[static_cast<std::size_t>(k)])) out.push_back(nb[static_cast<std::size_t>(k)]);
    return out;
  }
  std::optional<std::vector<hs::CellId>> path(hs::CellId a, hs::CellId b) const {
    check(a);
    check(b);
    if (a == b) return std::vector<hs::CellId>{};
    auto p = paths->path(a, b);
    if (p.empty()) return std::nullopt;
    return p;
  }
};

struct EntryView {
  hs::RobotId robot;
  hs::TableEntry entry;
};

const char* activity_name(hs::Activity a) {
  switch (a) {
    case hs::Activity::Idle:
      return "idle";
    case hs::Activity::Exploring:
      return "exploring";
    case hs::Activity::Moving:
      return "moving";
    case hs::Activity::Waiting:
      return "waiting";
  }
  return "?";
}

struct BeliefView {
  Scoped<hs::Belief> belief;
  MapView map;
};

struct SensorsView {
  Scoped<hs::Sensors> sensors;
  hs::RobotId self;
};

struct View {
  hs::RobotId robot;
  hs::CellId cell;
  bool in_transit;
  BeliefView belief;
  SensorsView sensors;
};

struct Context {
  MapView map;
  std::vector<hs::CellId> starts;
  int ticks_per_step;
  int radio_range;
};

// A strategy written in Python, as the mission loop sees it. Every call into Python holds the GIL.
class PyStrategy final : public hs::Strategy {
 public:
  PyStrategy(py::object impl, std::string name, bool global)
      : impl_(std::move(impl)), name_(std::move(name)), global_(global) {}
  ~PyStrategy() override {
    py::gil_scoped_acquire gil;
    if (map_alive_) *map_alive_ = false;
    impl_ = py::object();
  }
  std::string name() const override { return name_; }
  bool needs_global_knowledge() const override { return global_; }
  void reset(const hs::StrategyContext& context) override {
    py::gil_scoped_acquire gil;
    if (map_alive_) *map_alive_ = false;  // the previous run's
    map_ = &context.map;
    paths_ = std::make_shared<hs::PathFinder>(context.map);
    map_alive_ = std::make_shared<bool>(true);
    call("reset", [&] {
      if (py::hasattr(impl_, "reset"))
        impl_.attr("reset")(
            Context{{map_, paths_, map_alive_}, context.start_cells, context.ticks_per_step, context.radio_range});
    });
  }
  hs::Command decide(const hs::RobotView& v) override {
    py::gil_scoped_acquire gil;
    auto alive = std::make_shared<bool>(true);
    hs::Command out;
    call("decide", [&] {
      const View view{v.self,
                      v.cell,
                      v.in_transit,
                      {Scoped<hs::Belief>(&v.belief, alive), {map_, paths_, map_alive_}},
                      {Scoped<hs::Sensors>(&v.sensors, alive), v.self}};
      const py::object result = impl_.attr("decide")(view);
      *alive = false;
      if (!py::isinstance<hs::Command>(result))
        throw hs::StrategyError("decide returned " + std::string(py::str(py::repr(result))) +
                                ", not a hexswarm.Command");
      out = result.cast<hs::Command>();
    });
    *alive = false;
    return out;
  }

 private:
  // A Python exception becomes a StrategyError with the exception's type and message; the mission loop
  // adds the robot and the tick.
  template <class F>
  void call(const char* method, F&& f) {
    try {
      f();
    } catch (py::error_already_set& e) {
      throw hs::StrategyError(name_ + "." + method + " raised " + e.what());
    }
  }

  py::object impl_;
  std::string name_;
  bool global_;
  const hs::HexMap* map_ = nullptr;
  std::shared_ptr<hs::PathFinder> paths_;
  std::shared_ptr<bool> map_alive_;
};

std::string name_of(const py::object& impl) {
  if (py::hasattr(impl, "name") && !impl.attr("name").is_none()) return py::str(impl.attr("name"));
  return py::str(impl.get_type().attr("__name__"));
}

bool global_of(const py::object& impl) {
  return py::hasattr(impl, "global_knowledge") && impl.attr("global_knowledge").cast<bool>();
}

struct RunOutput {
  std::string summary_json, coverage_csv, profile_json;
  bool completed = false;
  int frames = 0;
};

RunOutput output_of(const hs::RunResult& r) {
  RunOutput out;
  out.summary_json = hs::summary_json(r);
  out.coverage_csv = hs::coverage_csv(r);
  out.profile_json = hs::profile_json(r);
  out.completed = r.completed;
  return out;
}

// The command line's warnings for sections no run uses, as Python warnings.
void warn_unused_sections(const hs::Scenario& sc, const std::vector<std::string>& strategies,
                          const std::vector<std::string>& levels) {
  for (const std::string& w : hs::usecases::unused_sections(registry(), sc, strategies, levels))
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
}

// One run: a registered strategy by name, or a Python strategy object, with the GIL released.
RunOutput run(const hs::LoadedScenario& base, const py::object& strategy, const std::string& level,
              std::optional<std::uint64_t> seed, std::optional<std::string> frames_dir) {
  hs::usecases::check_level("level", level);
  hs::LoadedScenario loaded = base;  // the site is shared: seed and strategy do not change it
  hs::Scenario& sc = loaded.scenario;
  if (seed) sc.seed = *seed;
  std::unique_ptr<PyStrategy> own;
  if (strategy.is_none() || py::isinstance<py::str>(strategy)) {
    if (!strategy.is_none()) sc.strategy = strategy.cast<std::string>();
    hs::usecases::check_strategy(registry(), "strategy", sc.strategy);
  } else {
    own = std::make_unique<PyStrategy>(strategy, name_of(strategy), global_of(strategy));
    sc.strategy = own->name();
  }
  warn_unused_sections(sc, {sc.strategy}, {level});
  hs::usecases::Recording recording;
  if (frames_dir) recording.frames_dir = *frames_dir;
  py::gil_scoped_release release;
  const hs::usecases::RunOutcome o = hs::usecases::run_recorded(registry(), loaded, level, own.get(), recording, {});
  RunOutput out = output_of(o.result);
  out.frames = o.frames;
  return out;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "hexswarm's C++ core; use the package hexswarm";
  py::register_exception<hs::ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  py::register_exception<hs::StrategyError>(m, "StrategyError", PyExc_RuntimeError);

  // A scenario read, with its site: what Python holds is what the command line runs.
  py::class_<hs::LoadedScenario>(m, "Scenario")
      .def_static(
          "load",
          [](const std::string& path, const std::vector<std::pair<std::string, std::string>>& overrides) {
            return hs::load_scenario(path, overrides_of(overrides), registry());
          },
          py::arg("path"), py::arg("overrides"))
      .def_static(
          "parse",
          [](const std::string& text, const std::string& source,
             const std::vector<std::pair<std::string, std::string>>& overrides) {
            return hs::parse_scenario(text, source, overrides_of(overrides), registry());
          },
          py::arg("text"), py::arg("source"), py::arg("overrides"))
      .def_property_readonly("name", [](const hs::LoadedScenario& l) { return l.scenario.name; })
      .def_property_readonly("source", [](const hs::LoadedScenario& l) { return l.scenario.source; })
      .def_property(
          "seed", [](const hs::LoadedScenario& l) { return l.scenario.seed; },
          [](hs::LoadedScenario& l, std::uint64_t seed) { l.scenario.seed = seed; })
      .def_property(
          "strategy", [](const hs::LoadedScenario& l) { return l.scenario.strategy; },
          [](hs::LoadedScenario& l, const std::string& s) { l.scenario.strategy = s; })
      .def_property_readonly("width", [](const hs::LoadedScenario& l) { return l.scenario.width; })
      .def_property_readonly("height", [](const hs::LoadedScenario& l) { return l.scenario.height; })
      .def_property_readonly("robot_count", [](const hs::LoadedScenario& l) { return l.scenario.robot_count(); });

  py::class_<hs::Command>(m, "Command")
      .def_static("explore", &hs::Command::explore, py::arg("cell"))
      .def_static("move", &hs::Command::move, py::arg("cell"), py::arg("path"))
      .def_static(
          "wait", [](std::optional<hs::CellId> keep) { return hs::Command::wait(keep.value_or(hs::kNoCell)); },
          py::arg("keep_claim") = py::none())
      .def_property_readonly("kind",
                             [](const hs::Command& c) {
                               return c.kind == hs::Command::Kind::Explore ? "explore"
                                      : c.kind == hs::Command::Kind::Move  ? "move"
                                                                           : "wait";
                             })
      .def_readonly("target", &hs::Command::target)
      .def_readonly("path", &hs::Command::path)
      .def("__repr__", [](const hs::Command& c) { return "Command(" + c.text() + ")"; });

  py::class_<MapView>(m, "Map")
      .def_property_readonly("width", [](const MapView& v) { return v.map()->width(); })
      .def_property_readonly("height", [](const MapView& v) { return v.map()->height(); })
      .def_property_readonly("cell_count", [](const MapView& v) { return v.map()->cell_count(); })
      .def("passable",
           [](const MapView& v, hs::CellId c) {
             v.check(c);
             return v.map()->passable(c);
           })
      .def("neighbours", &MapView::neighbours, "passable neighbours, in direction order E, NE, NW, W, SW, SE")
      .def("distance",
           [](const MapView& v, hs::CellId a, hs::CellId b) {
             v.check(a);
             v.check(b);
             return v.map()->distance(a, b);
           })
      .def("path", &MapView::path, "shortest path over passable cells, a excluded, b last; None if unreachable")
      .def(
          "path_lengths",
          [](const MapView& v, hs::CellId from) {
            v.check(from);
            const std::vector<int> d = v.paths->distances_from({from});
            return py::array_t<std::int32_t>(static_cast<py::ssize_t>(d.size()), d.data());
          },
          "path length from `from` to every cell over passable cells (-1: unreachable), as a NumPy array: "
          "one call instead of a search in Python")
      .def("offset", [](const MapView& v, hs::CellId c) {
        v.check(c);
        const auto o = v.map()->offset(c);
        return py::make_tuple(o.col, o.row);
      });

  py::class_<EntryView>(m, "Entry")
      .def_readonly("robot", &EntryView::robot)
      .def_property_readonly("cell", [](const EntryView& e) { return e.entry.cell; })
      .def_property_readonly("target", [](const EntryView& e) { return e.entry.target; })
      .def_property_readonly("activity", [](const EntryView& e) { return activity_name(e.entry.activity); })
      .def_property_readonly("heard", [](const EntryView& e) { return e.entry.heard; })
      .def_property_readonly("listed", [](const EntryView& e) { return e.entry.listed; })
      .def("__repr__", [](const EntryView& e) {
        return "Entry(robot=" + std::to_string(e.robot) + ", cell=" + std::to_string(e.entry.cell) +
               ", target=" + std::to_string(e.entry.target) + ", " + activity_name(e.entry.activity) + ")";
      });

  py::class_<BeliefView>(m, "Belief")
      .def("explored",
           [](const BeliefView& b, hs::CellId c) {
             const hs::Belief& belief = b.belief.get();
             b.map.check(c);
             return belief.explored(c);
           })
      .def("claimed_by_other",
           [](const BeliefView& b, hs::CellId c, hs::RobotId self) {
             const hs::Belief& belief = b.belief.get();
             b.map.check(c);
             return belief.claimed_by_other(c, self);
           })
      .def("others_at",
           [](const BeliefView& b, hs::CellId c, hs::RobotId self) {
             const hs::Belief& belief = b.belief.get();
             b.map.check(c);
             return belief.others_at(c, self);
           })
      .def_property_readonly("explored_count", [](const BeliefView& b) { return b.belief.get().explored_count(); })
      .def("entry",
           [](const BeliefView& b, hs::RobotId r) {
             if (r < 0 || r >= b.belief.get().robot_count()) throw py::index_error("no robot " + std::to_string(r));
             return EntryView{r, b.belief.get().entry(r)};
           })
      .def(
          "robots",
          [](const BeliefView& b) {
            std::vector<EntryView> out;
            const hs::Belief& belief = b.belief.get();
            for (hs::RobotId r = 0; r < belief.robot_count(); ++r) {
              const hs::TableEntry e = belief.entry(r);
              if (e.listed) out.push_back({r, e});
            }
            return out;
          },
          "the status table's listed robots")
      .def(
          "free_mask",
          [](const BeliefView& b, hs::RobotId self) {
            const hs::Belief& belief = b.belief.get();
            py::array_t<bool> out(belief.cell_count());
            auto cells = out.mutable_unchecked<1>();
            for (hs::CellId c = 0; c < belief.cell_count(); ++c)
              cells(c) = !belief.explored(c) && !belief.claimed_by_other(c, self) && belief.others_at(c, self) == 0;
            return out;
          },
          "per cell, as a NumPy array: believed unexplored, claimed by no other robot, no other robot on it")
      .def("path", [](const BeliefView& b, hs::CellId a, hs::CellId c) {
        b.belief.get();
        return b.map.path(a, c);
      });

  py::class_<SensorsView>(m, "Sensors")
      .def(
          "cell_taken", [](const SensorsView& s) { return s.sensors.get().cell_taken_by_other(s.self); },
          "another robot is exploring the cell this one stands on (seen)")
      .def(
          "departure_alarm",
          [](const SensorsView& s, std::optional<hs::CellId> destination) {
            return s.sensors.get().departure_alarm(s.self, destination.value_or(hs::kNoCell));
          },
          py::arg("destination") = py::none(), "the router consult");

  py::class_<View>(m, "View")
      .def_readonly("robot", &View::robot)
      .def_readonly("cell", &View::cell)
      .def_readonly("in_transit", &View::in_transit)
      .def_readonly("belief", &View::belief)
      .def_readonly("sensors", &View::sensors);

  py::class_<Context>(m, "Context")
      .def_readonly("map", &Context::map)
      .def_readonly("starts", &Context::starts)
      .def_readonly("ticks_per_step", &Context::ticks_per_step)
      .def_readonly("radio_range", &Context::radio_range);

  py::class_<RunOutput>(m, "RunOutput")
      .def_readonly("summary_json", &RunOutput::summary_json)
      .def_readonly("coverage_csv", &RunOutput::coverage_csv)
      .def_readonly("profile_json", &RunOutput::profile_json)
      .def_readonly("completed", &RunOutput::completed)
      .def_readonly("frames", &RunOutput::frames);

  m.def("run", &run, py::arg("scenario"), py::arg("strategy"), py::arg("level"), py::arg("seed"),
        py::arg("frames_dir"));

  m.def(
      "compare",
      [](const hs::LoadedScenario& sc, const std::vector<std::string>& strategies, const std::vector<std::string>& levels,
         int runs, unsigned threads) {
        hs::usecases::CompareRequest request;
        request.strategies = strategies;
        request.levels = levels;
        request.runs = runs;
        request.threads = threads;
        hs::usecases::check_compare(registry(), request);
        warn_unused_sections(sc.scenario, strategies, levels);
        hs::usecases::Comparison c;
        {
          py::gil_scoped_release release;
          c = hs::usecases::compare(registry(), sc, request);
        }
        return py::make_tuple(c.json, c.coverage_csv);
      },
      py::arg("scenario"), py::arg("strategies"), py::arg("levels"), py::arg("runs"), py::arg("threads"));

  m.def(
      "plan_sweep",
      [](const std::string& file, const std::string& out, bool retry_failed) {
        std::vector<std::string> todo;
        for (const auto& job : hs::usecases::plan_sweep(registry(), file, out, retry_failed).todo)
          todo.push_back(job.id);
        return todo;
      },
      py::arg("file"), py::arg("out"), py::arg("retry_failed"),
      "writes DIR's plan; returns the ids of the jobs to run (as `hexswarm sweep` chooses them)");
  m.def(
      "run_job",
      [](const std::string& dir, const std::string& id) {
        const hs::sweep::Plan plan = hs::sweep::read_plan(dir);
        const hs::sweep::Job& job = hs::sweep::find_job(plan, id);
        py::gil_scoped_release release;
        return hs::usecases::run_planned_job(registry(), plan, job, nullptr) != hs::usecases::JobEnd::Failed;
      },
      py::arg("dir"), py::arg("id"), "runs one job of a planned sweep; False when it failed (see its error.json)");
  m.def(
      "gather",
      [](const std::string& dir) {
        hs::usecases::GatherOutcome o;
        {
          py::gil_scoped_release release;
          o = hs::usecases::gather_into(dir);
        }
        return py::make_tuple(o.gathered.done, o.gathered.failed, o.gathered.pending);
      },
      py::arg("dir"), "writes DIR/runs.csv, DIR/table.csv and DIR/charts/; returns (done, failed, pending)");

  m.def("listing", [] { return registry().listing(); });
  m.def("strategy_names", [] { return registry().strategy_names(); });
  m.def("keys", [] {
    std::vector<std::tuple<std::string, std::string, std::string, std::string, std::string>> out;
    for (const hs::SchemaSection& sec : hs::scenario_schema(registry()))
      for (const hs::OptionSpec& spec : sec.schema.specs())
        if (spec.type != hs::OptionType::Section)
          out.emplace_back(sec.path.empty() ? spec.key : sec.path + "." + spec.key, spec.type_text(),
                           spec.default_as_text(), spec.range_as_text(), spec.doc);
    return out;
  });
  m.def(
      "register_strategy",
      [](const std::string& name, const std::string& description, const py::object& factory, bool global) {
        // Held for the life of the process, as the registry is: never released, so that nothing is
        // released after the interpreter has gone.
        const auto* held = new py::object(factory);
        registry().add(hs::StrategyInfo{name, description, {}, [held, name, global](const hs::Options&) {
                                          py::gil_scoped_acquire gil;
                                          return std::unique_ptr<hs::Strategy>(
                                              std::make_unique<PyStrategy>((*held)(), name, global));
                                        }});
      },
      py::arg("name"), py::arg("description"), py::arg("factory"), py::arg("global_knowledge"));
}
