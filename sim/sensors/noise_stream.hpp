// Independent, reproducible random streams for sensor noise that can be drawn in any order or in
// parallel: each stream (e.g. one depth-image row of one frame) starts from a seed mixed from
// (sensor seed, frame, row) and runs SplitMix64 (Steele, Lea & Flood, "Fast splittable
// pseudorandom number generators", OOPSLA 2014; passes BigCrush), a UniformRandomBitGenerator.
// The same (seed, frame, row) always gives the same numbers, whichever thread draws them.
#pragma once

#include <cstdint>
#include <limits>

namespace bipednav::sim {

class SplitMix64 {
 public:
  using result_type = std::uint64_t;
  explicit SplitMix64(std::uint64_t state) : state_(state) {}
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

/// Seed of stream (a, b) of a sensor seeded with `seed`: two rounds of SplitMix64 mixing.
inline std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  SplitMix64 first(seed ^ (a * 0xD1B54A32D192ED03ull));
  SplitMix64 second(first() ^ (b * 0x8CB92BA72F3D8DD7ull));
  return second();
}

}  // namespace bipednav::sim
