#pragma once
// A motion-level workload for a physics engine alone: the static shapes, the robots' bodies and, for
// every physics step, the velocity each body was given. hexswarm_bench_motion writes one (its 7th
// argument) from a run under the reactive pilot; engine_replay_v2 (Debian's Box2D 2.4.1, as the motion
// level uses it) and engine_replay_v3 (the vendored Box2D v3.1.1) replay it, so that both engines step
// exactly the same world with exactly the same commands and only the engine differs.
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace hexswarm::bench {

struct Workload {
  float time_step = 0.05f;
  float robot_radius = 0.15f;
  std::vector<std::vector<float>> statics;  // convex polygons, x0 y0 x1 y1 ...
  std::vector<float> starts;                // per robot x y heading
  std::vector<float> velocities;            // per step, per robot vx vy w
  int robots() const { return static_cast<int>(starts.size() / 3); }
  int steps() const { return robots() ? static_cast<int>(velocities.size() / (3 * starts.size() / 3)) : 0; }
  const float* step(int k) const { return velocities.data() + static_cast<std::size_t>(k) * 3 * robots(); }
};

namespace detail {
template <class T>
void put(std::FILE* f, const T& v) {
  if (std::fwrite(&v, sizeof v, 1, f) != 1) throw std::runtime_error("cannot write the workload");
}
template <class T>
void get(std::FILE* f, T& v) {
  if (std::fread(&v, sizeof v, 1, f) != 1) throw std::runtime_error("the workload file is cut short");
}
inline void put_floats(std::FILE* f, const std::vector<float>& v) {
  put(f, static_cast<std::uint64_t>(v.size()));
  if (!v.empty() && std::fwrite(v.data(), sizeof(float), v.size(), f) != v.size())
    throw std::runtime_error("cannot write the workload");
}
inline void get_floats(std::FILE* f, std::vector<float>& v) {
  std::uint64_t n = 0;
  get(f, n);
  v.resize(n);
  if (n && std::fread(v.data(), sizeof(float), n, f) != n) throw std::runtime_error("the workload file is cut short");
}
}  // namespace detail

inline void save(const Workload& w, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot open " + path);
  detail::put(f, w.time_step);
  detail::put(f, w.robot_radius);
  detail::put(f, static_cast<std::uint64_t>(w.statics.size()));
  for (const auto& s : w.statics) detail::put_floats(f, s);
  detail::put_floats(f, w.starts);
  detail::put_floats(f, w.velocities);
  std::fclose(f);
}

inline Workload load(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot open " + path);
  Workload w;
  detail::get(f, w.time_step);
  detail::get(f, w.robot_radius);
  std::uint64_t n = 0;
  detail::get(f, n);
  w.statics.resize(n);
  for (auto& s : w.statics) detail::get_floats(f, s);
  detail::get_floats(f, w.starts);
  detail::get_floats(f, w.velocities);
  std::fclose(f);
  return w;
}

}  // namespace hexswarm::bench
