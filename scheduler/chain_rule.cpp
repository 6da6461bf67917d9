// The chain rule over the blocks' partials, forward through an execution order: each block output's seed
// dY = dy/dx S + sum_i dy/du_i dU_i (S: the block's states among all of them, dU_i: the seed of what input i
// reads), then each stateful block's rows of d xdot, dxdot/dx S + sum_i dxdot/du_i dU_i. Outputs read only
// their feedthrough inputs, so the seeds follow the feedthrough order; the derivatives read any input, so
// those rows come after every seed. A partial matrix is mostly zeros (a gain's diagonal, a mux's identity)
// and so is a seed row: each nonzero partial entry adds one seed row over the span of columns where it is
// nonzero. An injected port adds the identity in its own columns to its seed after its block computed it; a
// held port's seed is cleared first.
#include "scheduler/chain_rule.hpp"

#include <algorithm>

namespace blocksim {

bool ChainRule::set_up(Context& c, const std::vector<OrderEntry>& order, const ChainPoints& points,
                       std::string& why) {
  blocks_.clear();
  const Diagram& d = c.diagram();
  // An enabled subsystem changes what runs, and its held or reset outports, at its transitions; a loop's
  // outputs are Newton's solution z = F(z, v), whose partials need (I - dF/dz)^-1. Both are left to the
  // difference quotients, which see them through the evaluation itself.
  if (!d.groups().empty()) {
    why = "the diagram has enabled or triggered subsystems";
    return false;
  }
  if (!d.loops().empty()) {
    why = "the diagram has algebraic loops";
    return false;
  }
  const size_t n = c.num_blocks();
  nx_ = static_cast<size_t>(c.solver_states());
  cols_ = nx_;
  std::vector<std::vector<size_t>> inject_col(n), held(n);
  for (size_t b = 0; b < n; ++b) {
    inject_col[b].assign(d.compiled(b).out_w.size(), kNoSeed);
    held[b].assign(d.compiled(b).out_w.size(), 0);
  }
  for (const OutputRef& p : points.inject) {
    inject_col[p.block][p.port] = cols_;
    cols_ += static_cast<size_t>(d.compiled(p.block).out_w[p.port]);
  }
  for (const OutputRef& p : points.hold) held[p.block][p.port] = 1;
  std::vector<char> frozen(n, 0);
  for (size_t b : points.frozen) frozen[b] = 1;
  // dep: the block's outputs may depend on the states or an injection (it has states, or a feedthrough
  // input reads such a signal). Sources, and blocks that read only them, and whatever reads states only
  // through non-feedthrough inputs without states of its own contribute nothing.
  std::vector<char> dep(n, 0), needed_flag(n, 0);
  const auto signal_dep = [&](const OutputRef& src) {
    if (!src.valid()) return false;
    if (inject_col[src.block][src.port] != kNoSeed) return true;
    return held[src.block][src.port] == 0 && dep[src.block] != 0;
  };
  std::vector<size_t> needed;
  for (const auto& [b, phase] : order) {
    const Context::Slot& s = c.slot(b);
    const Block& blk = c.block(b);
    bool dv = !s.discrete && !s.io.x().empty();
    const auto& ports = blk.input_ports();
    for (size_t i = 0; i < ports.size(); ++i)
      dv = dv || (ports[i].feedthrough && signal_dep(d.compiled(b).sources[i]));
    if (frozen[b] != 0) dv = false;
    const bool injects = std::any_of(inject_col[b].begin(), inject_col[b].end(),
                                     [](size_t col) { return col != kNoSeed; });
    if (!dv && !injects) continue;
    const std::string& name = d.block(b).name;
    if (dv && !blk.provides_partials()) {
      why = "block '" + name + "' (" + d.compiled(b).def.info->type + ") gives no partials";
      return false;
    }
    // A block with an EarlyOutputs and a LateOutputs entry (Phase) would need its seeds in two places; no
    // block that provides partials has that shape today.
    if (phase == Phase::LateOutputs) {
      why = "block '" + name + "' computes its outputs in two passes";
      return false;
    }
    if (needed_flag[b] != 0) continue;
    dep[b] = dv ? 1 : 0;
    needed_flag[b] = 1;
    needed.push_back(b);
  }
  std::vector<std::vector<size_t>> seed_of(n);
  size_t rows = 0;
  for (size_t b : needed) {
    for (int wo : d.compiled(b).out_w) seed_of[b].push_back(rows), rows += static_cast<size_t>(wo);
  }
  rows_begin_ = rows;
  seed_.assign((rows + nx_) * cols_, 0.0);
  span_.assign(rows + nx_, {cols_, 0});
  blocks_.reserve(needed.size());
  for (size_t b : needed) {
    const CompiledBlock& cb = d.compiled(b);
    const Context::Slot& s = c.slot(b);
    ChainBlock jb{b, !s.discrete && !s.io.x().empty(), dep[b] != 0, Partials(cb.out_w, cb.in_w, static_cast<int>(s.io.x().size())),
                  seed_of[b], {}, inject_col[b], {}, {}};
    for (size_t o = 0; o < cb.out_w.size(); ++o) jb.held.push_back(static_cast<char>(held[b][o]));
    for (const OutputRef& src : cb.sources)
      jb.in_seed.push_back(signal_dep(src) ? seed_of[src.block][src.port] : kNoSeed);
    blocks_.push_back(std::move(jb));
  }
  // A tap of a block that is not here reads a signal that depends on nothing: its rows stay zero.
  tap_begin_.clear();
  size_t tap_rows = 0;
  for (const OutputRef& p : points.taps) {
    tap_begin_.push_back(tap_rows);
    for (ChainBlock& jb : blocks_) {
      if (jb.block == p.block) jb.taps.emplace_back(p.port, tap_rows);
    }
    tap_rows += static_cast<size_t>(d.compiled(p.block).out_w[p.port]);
  }
  tap_.assign(tap_rows * cols_, 0.0);
  return true;
}

void ChainRule::compute(Context& c, double t, double t_major) {
  const size_t nc = cols_;
  const Diagram& dg = c.diagram();
  // Row k of seed_ is zero outside its span [lo, hi) (rows of the rod's seeds hold one to three nonzeros):
  // a row is cleared over its span before it is computed again, and adding a row touches only the other
  // row's span, so the cost follows the seeds' nonzeros rather than the columns per row.
  double* seed = seed_.data();
  const auto clear_row = [&](size_t k) {
    Span& sp = span_[k];
    if (sp.lo < sp.hi) std::fill(seed + k * nc + sp.lo, seed + k * nc + sp.hi, 0.0);
    sp = {nc, 0};
  };
  const auto add_entry = [&](size_t k, size_t col, double v) {
    seed[k * nc + col] += v;
    Span& sp = span_[k];
    sp.lo = std::min(sp.lo, col), sp.hi = std::max(sp.hi, col + 1);
  };
  const auto add_row = [&](size_t k, double v, size_t from) {
    const Span f = span_[from];
    double* row = seed + k * nc;
    const double* src = seed + from * nc;
    for (size_t col = f.lo; col < f.hi; ++col) row[col] += v * src[col];
    Span& sp = span_[k];
    if (f.lo < f.hi) sp.lo = std::min(sp.lo, f.lo), sp.hi = std::max(sp.hi, f.hi);
  };
  // The nonzero entries of a partial matrix, as (row, column, value). Most entries are zero (a gain's
  // partials are a diagonal, a demux's an identity in a wide matrix), so the scan skips four at a time.
  const auto each_nonzero = [](const Partials::Matrix& m, const auto& f) {
    const double* a = m.data();
    const auto rows = static_cast<size_t>(m.rows()), size = rows * static_cast<size_t>(m.cols());
    size_t k = 0;
    const auto one = [&](size_t i) {
      if (a[i] != 0) f(i % rows, i / rows, a[i]);
    };
    for (; k + 4 <= size; k += 4) {
      if ((a[k] != 0) | (a[k + 1] != 0) | (a[k + 2] != 0) | (a[k + 3] != 0)) {
        for (size_t i = k; i < k + 4; ++i) one(i);
      }
    }
    for (; k < size; ++k) one(k);
  };
  for (ChainBlock& jb : blocks_) {
    Context::Slot& s = c.slot(jb.block);
    const Block& blk = c.block(jb.block);
    const auto& outs = blk.output_ports();
    const auto& ins = blk.input_ports();
    const auto& out_w = dg.compiled(jb.block).out_w;
    if (jb.partials) {
      s.io.t = t;
      s.io.t_major = t_major;
      jb.d.clear();
      blk.partials(s.io, jb.d);
    }
    for (size_t o = 0; o < outs.size(); ++o) {
      const size_t first = jb.out_seed[o];
      const auto rows = static_cast<size_t>(out_w[o]);
      for (size_t r = 0; r < rows; ++r) clear_row(first + r);
      if (!jb.partials) continue;
      each_nonzero(jb.d.dy_dx(static_cast<int>(o)),
                   [&](size_t r, size_t col, double v) { add_entry(first + r, s.x_begin + col, v); });
      if (!outs[o].feedthrough) continue;
      for (size_t i = 0; i < ins.size(); ++i) {
        if (!ins[i].feedthrough || jb.in_seed[i] == kNoSeed) continue;
        each_nonzero(jb.d.dy_du(static_cast<int>(o), static_cast<int>(i)),
                     [&](size_t r, size_t col, double v) { add_row(first + r, v, jb.in_seed[i] + col); });
      }
    }
    for (const auto& [o, tap_first] : jb.taps) {
      for (size_t r = 0; r < static_cast<size_t>(out_w[o]); ++r) {
        const size_t k = jb.out_seed[o] + r;
        std::copy(seed + k * nc, seed + (k + 1) * nc, tap_.begin() + static_cast<long>((tap_first + r) * nc));
      }
    }
    for (size_t o = 0; o < outs.size(); ++o) {
      const size_t first = jb.out_seed[o];
      const auto rows = static_cast<size_t>(out_w[o]);
      if (jb.held[o] != 0) {
        for (size_t r = 0; r < rows; ++r) clear_row(first + r);
      }
      if (jb.inject_col[o] != kNoSeed) {
        for (size_t r = 0; r < rows; ++r) add_entry(first + r, jb.inject_col[o] + r, 1.0);
      }
    }
  }
  // The derivatives' rows follow the seeds, at rows_begin_ + state.
  for (size_t r = 0; r < nx_; ++r) clear_row(rows_begin_ + r);
  for (ChainBlock& jb : blocks_) {
    if (!jb.stateful) continue;
    const size_t xb = c.slot(jb.block).x_begin, top = rows_begin_ + xb;
    each_nonzero(jb.d.dxdot_dx(), [&](size_t r, size_t col, double v) { add_entry(top + r, xb + col, v); });
    for (size_t i = 0; i < jb.in_seed.size(); ++i) {
      if (jb.in_seed[i] == kNoSeed) continue;
      each_nonzero(jb.d.dxdot_du(static_cast<int>(i)),
                   [&](size_t r, size_t col, double v) { add_row(top + r, v, jb.in_seed[i] + col); });
    }
  }
}

}  // namespace blocksim
