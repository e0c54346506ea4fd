#include "worker_pool.hpp"

#include <immintrin.h>

namespace hexswarm {

// Some 10-30 microseconds of pause instructions: about the gap between a step's loops on a quiet
// machine, and short enough that on a busy one a waiting thread soon gives its core away.
constexpr int kSpins = 4000;

template <class Done>
bool WorkerPool::spin_until(Done&& done) {
  for (int i = 0; i < kSpins; ++i) {
    if (done()) return true;
    _mm_pause();
  }
  return done();
}

WorkerPool::WorkerPool(int threads) {
  for (int k = 1; k < threads; ++k) workers_.emplace_back([this, k] { work(k); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
    epoch_.fetch_add(1, std::memory_order_release);
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::run(const std::function<void(int)>& part) {
  {
    const std::lock_guard lock(mutex_);
    job_ = &part;
    pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
    epoch_.fetch_add(1, std::memory_order_release);
  }
  start_.notify_all();
  part(0);
  auto finished = [this] { return pending_.load(std::memory_order_acquire) == 0; };
  if (spin_until(finished)) return;
  std::unique_lock lock(mutex_);
  done_.wait(lock, finished);
}

void WorkerPool::work(int part) {
  std::uint64_t seen = 0;
  for (;;) {
    spin_until([&] { return epoch_.load(std::memory_order_acquire) != seen; });
    const std::function<void(int)>* job = nullptr;
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return epoch_.load(std::memory_order_relaxed) != seen; });
      if (stop_) return;
      seen = epoch_.load(std::memory_order_relaxed);
      job = job_;
    }
    (*job)(part);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      { const std::lock_guard lock(mutex_); }  // the caller is waiting or will see the count
      done_.notify_one();
    }
  }
}

}  // namespace hexswarm
