// The random numbers of the scenario generators: std::mt19937_64 (its output sequence is fixed by
// the C++ standard) turned into numbers by our own arithmetic, never by the library's
// distributions (whose algorithms differ between standard libraries), so the same seed gives
// byte-identical scenario files everywhere.
#pragma once

#include <cstdint>
#include <random>

namespace bipednav::sim {

/// SplitMix64's finaliser (Steele, Lea, Flood 2014): mixes one 64-bit value into another.
inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

class GeneratorRng {
 public:
  explicit GeneratorRng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [lo, hi): 53 random bits scaled.
  double Uniform(double lo, double hi) {
    const double u = static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
    return lo + (hi - lo) * u;
  }
  /// Uniform integer in [lo, hi] (hi >= lo), by rejection (no modulo bias).
  int Int(int lo, int hi) {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
    std::uint64_t x = engine_();
    while (x >= limit) x = engine_();
    return lo + static_cast<int>(x % span);
  }
  /// True with probability p.
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace bipednav::sim
