#pragma once
// What a model-based controller's torque leaves for the plant it drives (robot::controller_torque, fdyn in
// robot/dynamics.hpp): h(q, qd) = C qd + g + F and M(q)'s L D L^T factors, computed by generated code, with
// the model (RobotModel::generated_key) and the state (q, qd) they belong to. A model-based controller and
// its plant evaluate the same model at the same state in every solver stage where the controller is
// continuous (and at each sample hit of a sampled one); fdyn() then only solves with the factors.
//
// The memo is explicit storage, never a hidden one: whoever calls the two functions owns it and hands it to
// both (the engine: one per Context, reached by the blocks through BlockIo::dynamics_memo(), so it is used
// by one thread at a time). It is a cache of a pure function keyed to the bit: fdyn() reuses the factors
// only for the same key and the same q and qd to the bit, and a hit gives the very qdd a miss computes
// (GeneratedDynamics::solve), so no result depends on the order of the calls or on what ran before; the
// order only decides whether the work is saved (reuses, misses, taken).
#include <array>
#include <bit>
#include <cstdint>

#include "robot/generated_dynamics.hpp"
#include "robot/types.hpp"

namespace blocksim::robot {

struct FactorsMemo {
  // Forgets what it holds and zeroes the counts (a Context's reset()).
  void clear() { *this = FactorsMemo{}; }
  // The same values to the bit (-0 is not +0; NaN is itself), in a loop: for at most 6 joints a library
  // memcmp costs more than it compares.
  bool holds(unsigned key_now, int n_now, JointIn q_now, JointIn qd_now) const {
    if (key == 0 || key != key_now || n != n_now) return false;
    std::uint64_t differ = 0;
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<size_t>(i);
      differ |= (std::bit_cast<std::uint64_t>(q[k]) ^ std::bit_cast<std::uint64_t>(q_now[i])) |
                (std::bit_cast<std::uint64_t>(qd[k]) ^ std::bit_cast<std::uint64_t>(qd_now[i]));
    }
    return differ == 0;
  }

  // What controller_torque() stored.
  unsigned key = 0;  // the model's generated_key; 0: holds nothing
  int n = 0;
  bool positive_definite = false;
  std::array<double, kMaxJoints> q{}, qd{};
  std::array<double, GeneratedDynamics::kFactors> factors{};
  // What fdyn() did with generated code since the last clear(): the calls that solved with the stored
  // factors and those that computed the forward dynamics in full; taken: whether the latest one reused them.
  std::uint64_t reuses = 0, misses = 0;
  bool taken = false;
};

}  // namespace blocksim::robot
