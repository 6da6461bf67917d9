#pragma once
// A counter-based random generator: the value of draw k is a pure function of (key, k), so a source's whole
// random state is an index and a run restarts its stream exactly (noise, signal_generator's random wave).
#include <cstdint>

namespace blocksim {

// splitmix64's output function (Steele, Lea, Flood 2014): a strong 64-bit mixer. Applied to a counter it is a
// counter-based generator, so the whole stream state is the sample index.
constexpr uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
inline constexpr uint64_t kGolden = 0x9E3779B97F4A7C15ULL;

// The key of a seed, mixed so that neighbouring seeds give unrelated streams.
constexpr uint64_t rng_key(uint64_t seed) {
  return mix64(seed * kGolden + 1);
}

// A uniform number in (0, 1] from the top 53 bits of draw `counter` (never 0, so log() of it is finite).
inline double uniform_draw(uint64_t key, uint64_t counter) {
  return static_cast<double>((mix64(key + counter * kGolden) >> 11) + 1) * 0x1.0p-53;
}

}  // namespace blocksim
