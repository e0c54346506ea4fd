#pragma once
// Threads that run the parts of a loop beside the calling thread, then sleep until the next one. The
// motion level splits a few loops a physics step between them; what matters is how they wait between
// loops. OpenMP's libgomp spins some 300,000 rounds before it sleeps, and its wait policy can be set
// only from the environment before the program starts: on a machine whose cores run other work the
// spinning threads take the cores the others need, and 2 threads ran at a quarter of their quiet speed
// (docs/benchmarks.md, "A busy machine"). These threads spin a few microseconds (the
// next loop of a step often follows that soon), then sleep on a condition variable, so a waiting thread
// gives its core away and is woken by the kernel as soon as there is work. Not std::atomic::wait:
// libstdc++ 12 spins on sched_yield first, and a yield on a busy core hands it to the other work for a
// whole time slice (the busy bench ran slower with it than with libgomp).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace hexswarm {

class WorkerPool {
 public:
  explicit WorkerPool(int threads);  // in all, the calling thread's included
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls part(k) for every k in [0, size()), part 0 on the calling thread; returns when all have returned.
  void run(const std::function<void(int)>& part);

  // Calls f(i) for every i in [0, n): part k takes the k-th of size() equal slices, so that the calls
  // must not depend on which thread makes them. On the calling thread alone unless `split`.
  template <class F>
  void for_each(int n, bool split, F&& f) {
    if (!split || size() == 1) {
      for (int i = 0; i < n; ++i) f(i);
      return;
    }
    const int parts = size();
    run([&](int k) {
      const int first = static_cast<int>(static_cast<std::int64_t>(n) * k / parts);
      const int last = static_cast<int>(static_cast<std::int64_t>(n) * (k + 1) / parts);
      for (int i = first; i < last; ++i) f(i);
    });
  }

 private:
  void work(int part);
  // Spins for a few microseconds until done() is true; returns whether it became so.
  template <class Done>
  static bool spin_until(Done&& done);

  std::vector<std::thread> workers_;
  // The loop's job, the count and the flag change under the mutex, so that a sleeper cannot miss a
  // wake-up; they are atomic so that a spinning thread may read them without it.
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* job_ = nullptr;
  std::atomic<std::uint64_t> epoch_{0};  // bumped for every loop
  std::atomic<int> pending_{0};          // workers still running the current loop
  bool stop_ = false;
};

}  // namespace hexswarm
