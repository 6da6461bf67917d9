// The Jacobian J = d f / d x of the derivative function (Engine::eval), from the blocks' own partials
// (Block::partials) by the chain rule, forward through the stage order: each block output's seed
// dY = dy/dx S + sum_i dy/du_i dU_i (S: the block's states among all of them, dU_i: the seed of what input i
// reads), then each stateful block's rows of J, dxdot/dx S + sum_i dxdot/du_i dU_i. Outputs read only
// their feedthrough inputs, so the seeds follow the feedthrough order; the derivatives read any input, so J's
// rows come after every seed. A partial matrix is mostly zeros (a gain's diagonal, a mux's identity), so each
// nonzero entry adds one row of nx() doubles: the cost is the partials' nonzeros times nx().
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
  std::vector<char> dep(n, 0), seen(n, 0);
  std::vector<size_t> needed;
  for (size_t b : stage_order_) {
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
    // A block listed twice (its state outputs early, the rest after its inputs) would need its seeds in two
    // places; no block that provides partials has that shape today.
    if (seen[b]) {
      why = "block '" + name + "' computes its outputs in two passes";
      return false;
    }
    seen[b] = 1;
    dep[b] = 1;
    needed.push_back(b);
  }
  std::vector<std::vector<size_t>> seed_of(n);
  size_t rows = 0;
  for (size_t b : needed) {
    const auto& w = d_.compiled(b).out_w;
    for (int wo : w) seed_of[b].push_back(rows), rows += static_cast<size_t>(wo);
  }
  jac_seed_.assign(rows * nx, 0.0);
  jac_rows_.assign(nx * nx, 0.0);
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

namespace {
// row += v * from, over n doubles.
void axpy(double* row, double v, const double* from, size_t n) {
  for (size_t k = 0; k < n; ++k) row[k] += v * from[k];
}
}  // namespace

void Engine::jacobian(double t, const double* x, double* J) {
  const auto nx = static_cast<size_t>(c_.solver_states());
  double* cx = c_.x().data();
  if (x != cx) std::copy(x, x + nx, cx);
  run_outputs(run_stage_, t);
  double* seed = jac_seed_.data();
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
      double* dy = seed + jb.out_seed[o] * nx;
      const auto rows = static_cast<size_t>(d_.compiled(jb.block).out_w[o]);
      std::fill(dy, dy + rows * nx, 0.0);
      const auto p = jb.d.dy_dx(static_cast<int>(o));
      for (Eigen::Index c = 0; c < p.cols(); ++c) {
        for (Eigen::Index r = 0; r < p.rows(); ++r)
          dy[static_cast<size_t>(r) * nx + s.x_begin + static_cast<size_t>(c)] += p(r, c);
      }
      if (!outs[o].feedthrough) continue;
      for (size_t i = 0; i < ins.size(); ++i) {
        if (!ins[i].feedthrough || jb.in_seed[i] == kNoSeed) continue;
        const double* du = seed + jb.in_seed[i] * nx;
        const auto q = jb.d.dy_du(static_cast<int>(o), static_cast<int>(i));
        for (Eigen::Index c = 0; c < q.cols(); ++c) {
          for (Eigen::Index r = 0; r < q.rows(); ++r) {
            if (const double v = q(r, c); v != 0)
              axpy(dy + static_cast<size_t>(r) * nx, v, du + static_cast<size_t>(c) * nx, nx);
          }
        }
      }
    }
  }
  double* rows = jac_rows_.data();
  std::fill(jac_rows_.begin(), jac_rows_.end(), 0.0);
  for (JacobianBlock& jb : jac_blocks_) {
    if (!jb.stateful) continue;
    const Context::Slot& s = c_.slot(jb.block);
    double* top = rows + s.x_begin * nx;
    const auto p = jb.d.dxdot_dx();
    for (Eigen::Index c = 0; c < p.cols(); ++c) {
      for (Eigen::Index r = 0; r < p.rows(); ++r)
        top[static_cast<size_t>(r) * nx + s.x_begin + static_cast<size_t>(c)] += p(r, c);
    }
    for (size_t i = 0; i < jb.in_seed.size(); ++i) {
      if (jb.in_seed[i] == kNoSeed) continue;
      const double* du = seed + jb.in_seed[i] * nx;
      const auto q = jb.d.dxdot_du(static_cast<int>(i));
      for (Eigen::Index c = 0; c < q.cols(); ++c) {
        for (Eigen::Index r = 0; r < q.rows(); ++r) {
          if (const double v = q(r, c); v != 0)
            axpy(top + static_cast<size_t>(r) * nx, v, du + static_cast<size_t>(c) * nx, nx);
        }
      }
    }
  }
  for (size_t r = 0; r < nx; ++r) {
    for (size_t c = 0; c < nx; ++c) J[c * nx + r] = rows[r * nx + c];
  }
}

}  // namespace blocksim
