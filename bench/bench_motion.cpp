// Motion-level real-time factor: N robots under the reactive pilot, each driving to a new random nearby
// cell centre whenever it reaches one, on a map with four cells per robot and rubble in a third of them,
// for a fixed stretch of simulated time. Reports simulated seconds per wall second, contacts, the setup
// (time step, sensing every k steps, rays), and the census of a step: wall seconds in sensing, in
// steering, in applying the commands, in Box2D's own step and in the contact events, with the whole
// step over Box2D's (the engine alone bounds the real-time factor at sim_s / box2d_s), and the bodies
// Box2D kept awake on average. With STANDING (a share, 0 to 1) that share of the robots stands still
// from the start, as explorers do most of a mission. With LATENCY 1 (motion.actuation_latency) sensing
// and steering run beside Box2D's step: sense_s and steer_s are then thread-seconds, overlapped_s the
// wall seconds of the three together, and step_s, the wall seconds of the whole step, is what holds
// against box2d_s.
// With WORKLOAD (or "-" for none), the run is also written there for the engine replays
// (engine_workload.hpp); ENGINE is motion.engine (box2d_v2, the default, or box2d_v3).
// Usage: hexswarm_bench_motion [ROBOTS [SIM_SECONDS [SENSE_EVERY [THREADS [STANDING [LATENCY [WORKLOAD [ENGINE]]]]]]]]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "hexswarm/behaviors/reactive_pilot.hpp"
#include "hexswarm/engine/motion_run.hpp"
#include "hexswarm/engine/motion_world.hpp"
#include "hexswarm/core/rng.hpp"
#include "engine_workload.hpp"

namespace hs = hexswarm;

int main(int argc, char** argv) {
  const int robots = argc > 1 ? std::atoi(argv[1]) : 1000;
  const double seconds = argc > 2 ? std::atof(argv[2]) : 60;
  const int sense_every = argc > 3 ? std::atoi(argv[3]) : 1;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 1;
  const double standing = argc > 5 ? std::atof(argv[5]) : 0.0;
  const int latency = argc > 6 ? std::atoi(argv[6]) : 0;
  const std::string workload_file = argc > 7 && std::string(argv[7]) != "-" ? argv[7] : "";
  hs::Scenario s;
  s.width = s.height = static_cast<int>(std::ceil(std::sqrt(4.0 * robots)));
  s.groups = {{"robot", robots}};
  s.motion.rubble_density = 0.3;
  s.motion.sense_every = sense_every;
  s.motion.actuation_latency = latency;
  if (argc > 8) s.motion.engine = argv[8];
  const hs::HexMap map = hs::build_map(s);
  const hs::MetricLayout layout(s.motion.cell_radius);
  const hs::ReactivePilot pilot(hs::pilot_params(s.motion));
  const std::vector<hs::Obstacle> obstacles = hs::static_obstacles(s, map);
  hs::MotionWorld world(s.motion, obstacles, pilot, s.seed);
  hs::bench::Workload workload;
  workload.time_step = static_cast<float>(s.motion.time_step);
  workload.robot_radius = static_cast<float>(s.motion.robot_radius);
  for (const hs::Obstacle& o : obstacles) {
    std::vector<float> polygon;
    for (const Eigen::Vector2d& c : o.corners) polygon.insert(polygon.end(), {static_cast<float>(c.x()), static_cast<float>(c.y())});
    workload.statics.push_back(std::move(polygon));
  }
  world.set_threads(threads);
  hs::RandomStream rng(s.seed, "bench");
  std::vector<Eigen::Vector2d> goals;
  auto new_goal = [&](hs::RobotId r, hs::Offset from) {
    const hs::Offset to{std::clamp(from.col + static_cast<int>(rng.uniform_int(-2, 2)), 0, s.width - 1),
                        std::clamp(from.row + static_cast<int>(rng.uniform_int(-2, 2)), 0, s.height - 1)};
    goals[r] = layout.centre(to);
    world.drive(r, goals[r], true);
  };
  // Every other cell of every other row: robots start spread out, a cell apart. Robot r stands still
  // when r % 100 < 100 x STANDING.
  auto stands = [&](hs::RobotId r) { return r % 100 < std::lround(100 * standing); };
  for (hs::RobotId r = 0; r < robots; ++r) {
    const int per_row = (s.width + 1) / 2;
    const hs::Offset start{2 * (r % per_row), 2 * (r / per_row) % s.height};
    world.add_robot(layout.centre(start), 0);
    const Eigen::Vector2d at = layout.centre(start);
    workload.starts.insert(workload.starts.end(), {static_cast<float>(at.x()), static_cast<float>(at.y()), 0.0f});
    goals.emplace_back();
    if (!stands(r)) new_goal(r, start);
  }
  long arrivals = 0;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> headings(static_cast<std::size_t>(robots));
  while (world.time() < seconds) {
    // What the step gives each body: its twist along the heading it had when the step began.
    if (!workload_file.empty())
      for (hs::RobotId r = 0; r < robots; ++r) headings[r] = world.pose(r).heading;
    world.step();
    if (!workload_file.empty())
      for (hs::RobotId r = 0; r < robots; ++r) {
        const hs::Twist& t = world.twist(r);
        workload.velocities.insert(workload.velocities.end(),
                                   {static_cast<float>(t.x() * std::cos(headings[r])),
                                    static_cast<float>(t.x() * std::sin(headings[r])), static_cast<float>(t.y())});
      }
    for (hs::RobotId r = 0; r < robots; ++r) {
      if (stands(r)) continue;
      const hs::Pose p = world.pose(r);
      if ((p.position - goals[r]).norm() < 0.4 && std::abs(world.twist(r).x()) < 0.05) {
        ++arrivals;
        new_goal(r, layout.cell_at(p.position));
      }
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!workload_file.empty()) hs::bench::save(workload, workload_file);
  std::printf(
      "robots,standing,map,time_step_s,sense_every,actuation_latency,rays,threads,sim_s,wall_s,real_time_factor,"
      "arrivals,contacts,min_clearance_m,sense_s,steer_s,act_s,box2d_s,contacts_s,overlapped_s,step_s,step_over_box2d,"
      "box2d_bound_rtf,awake_bodies,engine\n");
  const hs::MotionWorld::StepCensus& c = world.census();
  const double steps = std::round(world.time() / s.motion.time_step);
  std::printf("%d,%.2f,%dx%d,%.3f,%d,%d,%d,%d,%.1f,%.2f,%.1f,%ld,%llu,%.4f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.1f,%.0f,%s\n",
              robots, standing, s.width, s.height, s.motion.time_step, sense_every, latency, s.motion.rays, threads,
              world.time(), wall, world.time() / wall, arrivals, static_cast<unsigned long long>(world.contacts().total()),
              world.min_clearance(), c.sense, c.steer, c.act, c.box2d, c.contacts, c.overlapped, c.step, c.step / c.box2d,
              world.time() / c.box2d, static_cast<double>(c.awake_body_steps) / steps,
              s.motion.engine.empty() ? "box2d_v2" : s.motion.engine.c_str());
  return 0;
}
