#include "tuning/pso/rng.hpp"

namespace blocksim::pso {

Xoshiro256ss Xoshiro256ss::from_seed(std::uint64_t seed) {
  SplitMix64 sm(seed);
  State s{};
  for (auto& w : s) w = sm.next();
  return Xoshiro256ss(s);  // SplitMix64 never yields four zero words in a row, so the state is valid
}

void Xoshiro256ss::jump() {
  // The jump polynomial published with the reference implementation.
  static constexpr std::uint64_t kJump[] = {0x180ec6d33cfd0abaULL, 0xd5a61266f0c9392cULL,
                                            0xa9582618e03fc9aaULL, 0x39abdc4529b1661cULL};
  State acc{};
  for (const std::uint64_t word : kJump) {
    for (int b = 0; b < 64; ++b) {
      if (word & (std::uint64_t{1} << b)) {
        for (int k = 0; k < 4; ++k) acc[k] ^= s_[k];
      }
      next();
    }
  }
  s_ = acc;
}

Xoshiro256ss particle_stream(std::uint64_t seed, std::uint64_t index) {
  Xoshiro256ss rng = Xoshiro256ss::from_seed(seed);
  for (std::uint64_t i = 0; i < index; ++i) rng.jump();
  return rng;
}

}  // namespace blocksim::pso
