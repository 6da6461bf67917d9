// The Jacobian J = d f / d x of the derivative function (Engine::eval), from the blocks' own partials
// (Block::partials) by the chain rule, forward through the stage order: each block output's seed
// dY = dy/dx S + sum_i dy/du_i dU_i (S: the block's states among all of them, dU_i: the seed of what input i
// reads), then each stateful block's rows of J, dxdot/dx S + sum_i dxdot/du_i dU_i. Outputs read only
// their feedthrough inputs, so the seeds follow the feedthrough order; the derivatives read any input, so J's
// rows come after every seed. A partial matrix is mostly zeros (a gain's diagonal, a mux's identity) and so
// is a seed row: each nonzero partial entry adds one seed row over the span of columns where it is nonzero.
#include <algorithm>

#include "scheduler/engine.hpp"

namespace blocksim {

bool Engine::set_up_jacobian(std::string& why) {
  jac_blocks_.clear();
  if (s_.jacobian == "dq") {
    why = "solver.jacobian: dq";
    return false;
  }
  // An enabled subsystem changes what runs, and its held or reset outports, at its transitions; a loop's
  // outputs are Newton's solution z = F(z, v), whose partials need (I - dF/dz)^-1. Both are left to the
  // difference quotients, which see them through eval as every solver does.
  if (!d_.groups().empty()) {
    why = "the diagram has enabled or triggered subsystems";
    return false;
  }
  if (!d_.loops().empty()) {
    why = "the diagram has algebraic loops";
    return false;
  }
  const size_t n = c_.num_blocks();
  const auto nx = static_cast<size_t>(c_.solver_states());
  // dep: the block's outputs may depend on the states (it has some, or a feedthrough input reads such an
  // output). Sources, and blocks that read only them, the blocks a stage does not run (discrete ones,
  // constant sources) and whatever reads states only through non-feedthrough inputs without states of its own
  // contribute nothing.
  std::vector<char> dep(n, 0);
  std::vector<size_t> needed;
  for (const auto& [b, phase] : stage_order_) {
    const Context::Slot& s = c_.slot(b);
    const Block& blk = c_.block(b);
    bool d = !s.discrete && s.io.nx_ > 0;
    const auto& ports = blk.input_ports();
    for (size_t i = 0; i < ports.size(); ++i) {
      const OutputRef src = d_.compiled(b).sources[i];
      d = d || (ports[i].feedthrough && src.valid() && dep[src.block]);
    }
    if (!d) continue;
    const std::string& name = d_.block(b).name;
    if (!blk.provides_partials()) {
      why = "block '" + name + "' (" + d_.compiled(b).def.info->type + ") gives no partials";
      return false;
    }
    // A block with an EarlyOutputs and a LateOutputs entry (Phase) would need its seeds in two places; no
    // block that provides partials has that shape today.
    if (phase == Phase::LateOutputs) {
      why = "block '" + name + "' computes its outputs in two passes";
      return false;
    }
    dep[b] = 1;
    needed.push_back(b);
  }
  std::vector<std::vector<size_t>> seed_of(n);
  size_t rows = 0;
  for (size_t b : needed) {
    const auto& w = d_.compiled(b).out_w;
    for (int wo : w) seed_of[b].push_back(rows), rows += static_cast<size_t>(wo);
  }
  jac_rows_begin_ = rows;
  jac_seed_.assign((rows + nx) * nx, 0.0);
  jac_span_.assign(rows + nx, {nx, 0});
  jac_blocks_.reserve(needed.size());
  for (size_t b : needed) {
    const CompiledBlock& cb = d_.compiled(b);
    const Context::Slot& s = c_.slot(b);
    JacobianBlock jb{b, !s.discrete && s.io.nx_ > 0, Partials(cb.out_w, cb.in_w, s.io.nx_), seed_of[b], {}};
    for (const OutputRef& src : cb.sources)
      jb.in_seed.push_back(src.valid() && dep[src.block] ? seed_of[src.block][src.port] : kNoSeed);
    jac_blocks_.push_back(std::move(jb));
  }
  return true;
}

void Engine::jacobian(double t, const double* x, double* J) {
  const auto nx = static_cast<size_t>(c_.solver_states());
  double* cx = c_.x().data();
  if (x != cx) std::copy(x, x + nx, cx);
  run_outputs(run_stage_, t);
  // Row k of jac_seed_ is zero outside its span [lo, hi) (rows of the rod's seeds hold one to three
  // nonzeros): a row is cleared over its span before it is computed again, and adding a row touches only
  // the other row's span, so the cost follows the seeds' nonzeros rather than nx per row.
  double* seed = jac_seed_.data();
  const auto clear_row = [&](size_t k) {
    JacobianSpan& sp = jac_span_[k];
    if (sp.lo < sp.hi) std::fill(seed + k * nx + sp.lo, seed + k * nx + sp.hi, 0.0);
    sp = {nx, 0};
  };
  const auto add_entry = [&](size_t k, size_t col, double v) {
    seed[k * nx + col] += v;
    JacobianSpan& sp = jac_span_[k];
    sp.lo = std::min(sp.lo, col), sp.hi = std::max(sp.hi, col + 1);
  };
  const auto add_row = [&](size_t k, double v, size_t from) {
    const JacobianSpan f = jac_span_[from];
    double* row = seed + k * nx;
    const double* src = seed + from * nx;
    for (size_t c = f.lo; c < f.hi; ++c) row[c] += v * src[c];
    JacobianSpan& sp = jac_span_[k];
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
  for (JacobianBlock& jb : jac_blocks_) {
    Context::Slot& s = c_.slot(jb.block);
    s.io.t = t;
    s.io.t_major = t_;
    jb.d.clear();
    const Block& blk = c_.block(jb.block);
    blk.partials(s.io, jb.d);
    const auto& outs = blk.output_ports();
    const auto& ins = blk.input_ports();
    for (size_t o = 0; o < outs.size(); ++o) {
      const size_t first = jb.out_seed[o];
      const auto rows = static_cast<size_t>(d_.compiled(jb.block).out_w[o]);
      for (size_t r = 0; r < rows; ++r) clear_row(first + r);
      each_nonzero(jb.d.dy_dx(static_cast<int>(o)),
                   [&](size_t r, size_t c, double v) { add_entry(first + r, s.x_begin + c, v); });
      if (!outs[o].feedthrough) continue;
      for (size_t i = 0; i < ins.size(); ++i) {
        if (!ins[i].feedthrough || jb.in_seed[i] == kNoSeed) continue;
        each_nonzero(jb.d.dy_du(static_cast<int>(o), static_cast<int>(i)),
                     [&](size_t r, size_t c, double v) { add_row(first + r, v, jb.in_seed[i] + c); });
      }
    }
  }
  // J's rows follow the seeds in jac_seed_, at jac_rows_begin_ + state.
  for (size_t r = 0; r < nx; ++r) clear_row(jac_rows_begin_ + r);
  for (JacobianBlock& jb : jac_blocks_) {
    if (!jb.stateful) continue;
    const size_t top = jac_rows_begin_ + c_.slot(jb.block).x_begin, xb = c_.slot(jb.block).x_begin;
    each_nonzero(jb.d.dxdot_dx(), [&](size_t r, size_t c, double v) { add_entry(top + r, xb + c, v); });
    for (size_t i = 0; i < jb.in_seed.size(); ++i) {
      if (jb.in_seed[i] == kNoSeed) continue;
      each_nonzero(jb.d.dxdot_du(static_cast<int>(i)),
                   [&](size_t r, size_t c, double v) { add_row(top + r, v, jb.in_seed[i] + c); });
    }
  }
  std::fill(J, J + nx * nx, 0.0);
  for (size_t r = 0; r < nx; ++r) {
    const size_t k = jac_rows_begin_ + r;
    for (size_t c = jac_span_[k].lo; c < jac_span_[k].hi; ++c) J[c * nx + r] = seed[k * nx + c];
  }
}

}  // namespace blocksim
