// A workload (engine_workload.hpp) replayed in Box2D v3.1.1 (vendored, third_party/box2d-v3), set up as
// near the motion level's use of 2.4.1 as v3 allows: no gravity, no continuous collision, circles of
// density 1 and no friction, begin-contact events read after each step, and every body's position,
// velocity, rotation and sleep read back. v3 solves with sub-steps (4 by default, kept) instead of
// 2.4.1's iterations. With THREADS > 1 its solver runs on a task system of that many workers (the
// calling thread one of them, as with enkiTS, which Box2D's samples use).
// Usage: engine_replay_v3 WORKLOAD [THREADS [REPEATS [SUBSTEPS]]]   Prints CSV as engine_replay_v2.
#include <box2d/box2d.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <immintrin.h>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "engine_workload.hpp"

namespace {

// A parallel-for for Box2D: enqueueTask splits a task's items into ranges that the workers take from a
// queue; finishTask has the calling thread (worker 0) take ranges too until that task is done.
class Tasks {
 public:
  explicit Tasks(int workers) {
    for (int k = 1; k < workers; ++k) threads_.emplace_back([this, k] { work(static_cast<std::uint32_t>(k)); });
    workers_ = workers;
  }
  ~Tasks() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    ready_.notify_all();
    for (auto& t : threads_) t.join();
  }
  static void* enqueue(b2TaskCallback* task, int items, int min_range, void* context, void* self) {
    return static_cast<Tasks*>(self)->add(task, items, min_range, context);
  }
  static void finish(void* job, void* self) { static_cast<Tasks*>(self)->wait(static_cast<Job*>(job)); }

 private:
  struct Job {
    std::atomic<int> left{0};
  };
  struct Range {
    b2TaskCallback* task;
    int begin, end;
    void* context;
    Job* job;
  };
  Job* add(b2TaskCallback* task, int items, int min_range, void* context) {
    auto* job = new Job;
    const int parts = std::max(1, std::min(workers_, items / std::max(1, min_range)));
    job->left = parts;
    {
      const std::lock_guard lock(mutex_);
      for (int p = 0; p < parts; ++p)
        queue_.push_back({task, items * p / parts, items * (p + 1) / parts, context, job});
      queued_.fetch_add(parts, std::memory_order_release);
    }
    ready_.notify_all();
    return job;
  }
  bool take(Range& r) {
    const std::lock_guard lock(mutex_);
    if (queue_.empty()) return false;
    r = queue_.front();
    queue_.pop_front();
    queued_.fetch_sub(1, std::memory_order_relaxed);
    return true;
  }
  static void run(const Range& r, std::uint32_t worker) {
    r.task(r.begin, r.end, worker, r.context);
    r.job->left.fetch_sub(1, std::memory_order_acq_rel);
  }
  void wait(Job* job) {
    for (Range r; job->left.load(std::memory_order_acquire) > 0;) {
      if (take(r))
        run(r, 0);
      else
        _mm_pause();
    }
    delete job;
  }
  // A worker spins a while for the next range (a step enqueues a task every few microseconds), then
  // sleeps until one comes.
  void work(std::uint32_t worker) {
    for (;;) {
      for (int i = 0; i < 20000 && queued_.load(std::memory_order_acquire) == 0; ++i) _mm_pause();
      Range r;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return stop_ || !queue_.empty(); });
        if (stop_) return;
        r = queue_.front();
        queue_.pop_front();
        queued_.fetch_sub(1, std::memory_order_relaxed);
      }
      run(r, worker);
    }
  }
  std::vector<std::thread> threads_;
  int workers_ = 1;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Range> queue_;
  std::atomic<int> queued_{0};  // the queue's length, for spinning without the lock
  bool stop_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: engine_replay_v3 WORKLOAD [THREADS [REPEATS [SUBSTEPS]]]\n");
    return 2;
  }
  const hexswarm::bench::Workload w = hexswarm::bench::load(argv[1]);
  const int threads = argc > 2 ? std::max(1, std::atoi(argv[2])) : 1;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
  const int substeps = argc > 4 ? std::atoi(argv[4]) : 4;
  double best = 1e30;
  long contacts = 0;
  double awake = 0;
  for (int rep = 0; rep < repeats; ++rep) {
    Tasks tasks(threads);
    b2WorldDef wd = b2DefaultWorldDef();
    wd.gravity = b2Vec2{0, 0};
    wd.enableContinuous = false;
    if (threads > 1) {
      wd.workerCount = threads;
      wd.enqueueTask = &Tasks::enqueue;
      wd.finishTask = &Tasks::finish;
      wd.userTaskContext = &tasks;
    }
    const b2WorldId world = b2CreateWorld(&wd);
    b2BodyDef gd = b2DefaultBodyDef();
    const b2BodyId ground = b2CreateBody(world, &gd);
    for (const auto& p : w.statics) {
      std::vector<b2Vec2> pts;
      for (std::size_t i = 0; i + 1 < p.size(); i += 2) pts.push_back(b2Vec2{p[i], p[i + 1]});
      const b2Hull hull = b2ComputeHull(pts.data(), static_cast<int>(pts.size()));
      const b2Polygon polygon = b2MakePolygon(&hull, 0);
      b2ShapeDef sd = b2DefaultShapeDef();
      b2CreatePolygonShape(ground, &sd, &polygon);
    }
    std::vector<b2BodyId> bodies;
    for (int r = 0; r < w.robots(); ++r) {
      b2BodyDef bd = b2DefaultBodyDef();
      bd.type = b2_dynamicBody;
      bd.position = b2Vec2{w.starts[3 * r], w.starts[3 * r + 1]};
      bd.rotation = b2MakeRot(w.starts[3 * r + 2]);
      const b2BodyId b = b2CreateBody(world, &bd);
      b2ShapeDef sd = b2DefaultShapeDef();
      sd.density = 1;
      sd.material.friction = 0;
      const b2Circle circle{{0, 0}, w.robot_radius};
      b2CreateCircleShape(b, &sd, &circle);
      bodies.push_back(b);
    }
    std::vector<float> state(4 * bodies.size());
    long awake_steps = 0, begun = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < w.steps(); ++k) {
      const float* v = w.step(k);
      for (std::size_t r = 0; r < bodies.size(); ++r) {
        b2Body_SetLinearVelocity(bodies[r], b2Vec2{v[3 * r], v[3 * r + 1]});
        b2Body_SetAngularVelocity(bodies[r], v[3 * r + 2]);
      }
      b2World_Step(world, w.time_step, substeps);
      begun += b2World_GetContactEvents(world).beginCount;
      for (std::size_t r = 0; r < bodies.size(); ++r) {
        const b2Vec2 p = b2Body_GetPosition(bodies[r]), u = b2Body_GetLinearVelocity(bodies[r]);
        state[4 * r] = p.x + u.x;
        state[4 * r + 1] = p.y + u.y;
        state[4 * r + 2] = b2Rot_GetAngle(b2Body_GetRotation(bodies[r]));
        awake_steps += b2Body_IsAwake(bodies[r]) ? 1 : 0;
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    b2DestroyWorld(world);
    if (wall < best) best = wall, contacts = begun, awake = static_cast<double>(awake_steps) / w.steps();
  }
  std::printf("engine,threads,robots,steps,wall_s,ms_per_step,contacts,awake_bodies\n");
  std::printf("box2d-3.1.1,%d,%d,%d,%.3f,%.4f,%ld,%.0f\n", threads, w.robots(), w.steps(), best, 1000 * best / w.steps(),
              contacts, awake);
  return 0;
}
