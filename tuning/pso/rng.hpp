#pragma once
// Random streams for the swarm. Each particle owns one Xoshiro256** stream so that its draws do not depend on
// how evaluations are spread over threads or on what other particles draw.
//
// Derivation (documented because checkpoints and tests rely on it): SplitMix64 seeded with `seed` gives four
// outputs that form the base Xoshiro256** state; particle i's stream is the base state advanced by i jumps of
// 2^128 steps (Xoshiro256**'s jump()), so the streams are disjoint subsequences of one period.
#include <array>
#include <cstdint>

namespace blocksim::pso {

// Steele, Lea & Flood's SplitMix64: used only to expand a 64-bit seed into a well-mixed 256-bit state.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

// Blackman & Vigna's xoshiro256** 1.0. The whole state is four words, which makes it trivial to checkpoint.
class Xoshiro256ss {
 public:
  using State = std::array<std::uint64_t, 4>;

  Xoshiro256ss() = default;
  explicit Xoshiro256ss(const State& s) : s_(s) {}
  static Xoshiro256ss from_seed(std::uint64_t seed);

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1): the top 53 bits, so every value is an exact multiple of 2^-53.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Advances by 2^128 steps.
  void jump();

  const State& state() const { return s_; }
  friend bool operator==(const Xoshiro256ss&, const Xoshiro256ss&) = default;

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  State s_{1, 2, 3, 4};
};

// The stream of particle `index` for `seed` (see the derivation above).
Xoshiro256ss particle_stream(std::uint64_t seed, std::uint64_t index);

}  // namespace blocksim::pso
