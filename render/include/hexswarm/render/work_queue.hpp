#pragma once
// One worker thread taking items in order from a bounded queue: what makes frames beside a run (the
// drawing, the encoding). The producer waits while `capacity` items wait; the first failure of the work is
// rethrown to the producer at its next push or at finish(). Closing (the destructor) lets the worker
// finish what is queued.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

namespace hexswarm::render {

template <class T>
class WorkQueue {
 public:
  // `start` runs first on the worker thread (state that belongs to it, such as a GL context), then
  // `work` on each item.
  WorkQueue(std::size_t capacity, std::function<void(T&)> work, std::function<void()> start = {})
      : capacity_(capacity), work_(std::move(work)), start_(std::move(start)), worker_([this] { run(); }) {}
  ~WorkQueue() {
    {
      std::lock_guard<std::mutex> g(lock_);
      closing_ = true;
    }
    changed_.notify_all();
    worker_.join();
  }
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;

  void push(T item) {
    std::unique_lock<std::mutex> g(lock_);
    changed_.wait(g, [this] { return waiting_.size() < capacity_ || failure_; });
    if (failure_) std::rethrow_exception(failure_);
    waiting_.push_back(std::move(item));
    changed_.notify_all();
  }
  // Waits until every item pushed is done; rethrows the first failure.
  void finish() {
    std::unique_lock<std::mutex> g(lock_);
    changed_.wait(g, [this] { return (waiting_.empty() && !busy_) || failure_; });
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  void run() {
    try {
      if (start_) start_();
      for (;;) {
        T item;
        {
          std::unique_lock<std::mutex> g(lock_);
          changed_.wait(g, [this] { return !waiting_.empty() || closing_; });
          if (waiting_.empty()) return;
          item = std::move(waiting_.front());
          waiting_.pop_front();
          busy_ = true;
        }
        changed_.notify_all();
        work_(item);
        {
          std::lock_guard<std::mutex> g(lock_);
          busy_ = false;
        }
        changed_.notify_all();
      }
    } catch (...) {
      std::lock_guard<std::mutex> g(lock_);
      failure_ = std::current_exception();
      busy_ = false;
      changed_.notify_all();
    }
  }

  std::size_t capacity_;
  std::function<void(T&)> work_;
  std::function<void()> start_;
  std::mutex lock_;
  std::condition_variable changed_;
  std::deque<T> waiting_;
  bool busy_ = false;
  bool closing_ = false;
  std::exception_ptr failure_;
  std::thread worker_;  // last: it starts once everything above is made
};

}  // namespace hexswarm::render
