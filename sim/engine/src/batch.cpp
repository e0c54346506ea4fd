#include "hexswarm/engine/batch.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace hexswarm {

std::vector<std::vector<RunResult>> run_paired(const Scenario& base, const std::vector<Variant>& variants, int runs,
                                               const VariantRunner& run, unsigned threads,
                                               const std::function<void(int, int)>& progress) {
  std::vector<std::vector<RunResult>> out(variants.size(), std::vector<RunResult>(static_cast<std::size_t>(runs)));
  const int total = static_cast<int>(variants.size()) * runs;
  std::atomic<int> next{0};
  std::mutex lock;
  int done = 0;
  std::exception_ptr failure;
  auto worker = [&] {
    for (int job = next++; job < total; job = next++) {
      const auto s = static_cast<std::size_t>(job / runs);
      const int i = job % runs;
      try {
        Scenario sc = base;
        sc.seed = base.seed + static_cast<std::uint64_t>(i);
        sc.strategy = variants[s].strategy;
        out[s][static_cast<std::size_t>(i)] = run(sc, variants[s]);
      } catch (...) {
        std::lock_guard<std::mutex> g(lock);
        if (!failure) failure = std::current_exception();
      }
      std::lock_guard<std::mutex> g(lock);
      ++done;
      if (progress) progress(done, total);
    }
  };
  std::vector<std::thread> pool;
  const unsigned n = std::max(1U, std::min<unsigned>(threads, static_cast<unsigned>(total)));
  for (unsigned k = 1; k < n; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return out;
}

}  // namespace hexswarm
