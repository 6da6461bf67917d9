#pragma once
// The derivative of a diagram's evaluation from its blocks' own partials (Block::partials), by the chain rule
// forward through an execution order: with respect to the continuous states and, for a linearisation, to
// signals injected at output ports; of the derivatives and of signals read at output ports. The CVODE
// solver's Jacobian (Engine::jacobian, scheduler/jacobian.cpp) is the case without injections or reads;
// `blocksim linearize` (design/) adds them.
#include <string>
#include <vector>

#include "scheduler/context.hpp"

namespace blocksim {

// Where a derivative is taken besides the states. An injected port's signal, as its readers see it, gets
// one column per element added after the states (in the order given): the linear model's inputs. A held
// port's readers see a constant (a loop opening: d/d(x, u) is zero, plus its injection if it has one). A
// tapped port's rows are those of what its block computes, before holding or injecting: the model's outputs.
// A frozen block's outputs are constants (a sampled block between its hits): its partials are not asked for,
// and its outputs depend on nothing but the injections there.
struct ChainPoints {
  std::vector<OutputRef> inject, hold, taps;
  std::vector<size_t> frozen;
};

class ChainRule {
 public:
  // Lays out the storage for `order` (entries whose outputs the evaluation computes, in that order), once.
  // False, with `why`, where the blocks' partials cannot give it: a block on a path from a state or an
  // injection to a derivative or a tap gives none, algebraic loops, enabled or triggered subsystems.
  bool set_up(Context& c, const std::vector<OrderEntry>& order, const ChainPoints& points, std::string& why);
  // The derivatives at the point whose outputs the Context holds (every output of `order` computed there):
  // the blocks' partials at io.t = t, io.t_major = t_major, then the chain rule. Allocates nothing.
  void compute(Context& c, double t, double t_major);

  size_t cols() const { return cols_; }  // states, then injected elements
  // Row r of d xdot / d (x, u), cols() doubles, zero outside [lo, hi).
  const double* xdot_row(size_t r, size_t& lo, size_t& hi) const {
    const size_t k = rows_begin_ + r;
    lo = span_[k].lo, hi = span_[k].hi;
    return seed_.data() + k * cols_;
  }
  // Element r of tapped port k (ChainPoints::taps): its row of d y / d (x, u), cols() doubles.
  const double* tap_row(size_t k, size_t r) const { return tap_.data() + (tap_begin_[k] + r) * cols_; }

 private:
  static constexpr size_t kNoSeed = static_cast<size_t>(-1);
  // A block the chain rule reads, in order. A seed is a block output's d y / d (x, u): width rows of cols_
  // doubles each, at row `out_seed` of seed_; `in_seed` the first row of each input's source seed, kNoSeed
  // where the input depends on nothing. `partials`: the block's outputs depend on the states or an injection
  // (a block that is here only for an injection at one of its outputs has none to ask for).
  struct ChainBlock {
    size_t block = 0;
    bool stateful = false, partials = false;
    Partials d;
    std::vector<size_t> out_seed, in_seed;
    std::vector<size_t> inject_col;                   // per output: its first column, or kNoSeed
    std::vector<char> held;                           // per output
    std::vector<std::pair<size_t, size_t>> taps;      // (output, first row in tap_)
  };
  struct Span {
    size_t lo, hi;
  };
  std::vector<ChainBlock> blocks_;
  std::vector<double> seed_, tap_;
  std::vector<Span> span_;
  std::vector<size_t> tap_begin_;
  size_t cols_ = 0, rows_begin_ = 0, nx_ = 0;
};

}  // namespace blocksim
