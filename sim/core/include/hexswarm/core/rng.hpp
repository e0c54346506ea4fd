#pragma once
// Named random streams derived from the scenario seed (as ARGoS does): one stream per purpose, so that
// drawing more numbers for one part of the model never reshuffles another. Everything here is our own
// arithmetic (SplitMix64), not <random>'s distributions, whose output differs between standard libraries
// and would break byte-identical results across machines.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

namespace hexswarm {

constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

constexpr std::uint64_t hash_name(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a
  for (char ch : name) h = (h ^ static_cast<unsigned char>(ch)) * 0x100000001b3ULL;
  return h;
}

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::string_view name, std::uint64_t index = 0)
      : state_(splitmix64(splitmix64(seed ^ hash_name(name)) + index)) {}

  std::uint64_t next() { return splitmix64(state_++); }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform integer in [lo, hi], by rejection so that every value is exactly equally likely.
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi) {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
    const std::uint64_t limit = span == 0 ? 0 : (~std::uint64_t{0} / span) * span;
    std::uint64_t x = next();
    while (span != 0 && x >= limit) x = next();
    return lo + static_cast<std::int64_t>(span == 0 ? x : x % span);
  }
  bool chance(double p) { return p > 0.0 && uniform() < p; }
  // Gaussian by Box-Muller, two uniforms a draw; 1 - u keeps the logarithm finite.
  double normal(double mean, double sd) {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  // Poisson by Knuth's product of uniforms (fine for the small means it is used with).
  int poisson(double mean) {
    if (mean <= 0) return 0;
    const double limit = std::exp(-mean);
    int k = 0;
    for (double p = uniform(); p > limit; p *= uniform()) ++k;
    return k;
  }

 private:
  std::uint64_t state_;
};

}  // namespace hexswarm
