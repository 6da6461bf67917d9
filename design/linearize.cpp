#include "design/linearize.hpp"

#include <algorithm>
#include <stdexcept>

#include "design/central_differences.hpp"
#include "design/sampling.hpp"
#include "scheduler/simulator.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim::design {

namespace {

SourceLoc command_line() { return {"<command line>", 0, 0}; }

std::string port_name(const Diagram& d, const OutputRef& p) {
  return d.block(p.block).name + "." + d.output_names(p.block)[p.port];
}

// Left out of a sampled model, as they are no part of its dynamics: continuous states a sampled block declares
// for an unsampled run and keeps still (pid_controller: x[k+1] = x[k], no input moves them, no output sees
// them), and discrete states nothing reads (a block's scratch for its next state: discrete_state_space).
// Neither changes the response from the inputs to the outputs, and the poles left are the loop's.
void drop_inert(LinearModel& m) {
  std::vector<long> keep;
  const long n = m.A.rows();
  for (long i = 0; i < n; ++i) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e[i] = 1;
    const bool still = m.A.row(i).transpose() == e && m.A.col(i) == e && m.B.row(i).isZero(0) && m.C.col(i).isZero(0);
    const bool unread = m.A.col(i).isZero(0) && m.C.col(i).isZero(0);
    if (!still && !unread) keep.push_back(i);
  }
  if (static_cast<long>(keep.size()) == n) return;
  LinearModel r = m;
  const auto k = static_cast<long>(keep.size());
  r.A.resize(k, k), r.B.resize(k, m.B.cols()), r.C.resize(m.C.rows(), k);
  r.states.clear();
  for (long i = 0; i < k; ++i) {
    for (long j = 0; j < k; ++j) r.A(i, j) = m.A(keep[i], keep[j]);
    r.B.row(i) = m.B.row(keep[i]);
    r.C.col(i) = m.C.col(keep[i]);
    r.states.push_back(m.states[static_cast<size_t>(keep[i])]);
  }
  r.method_note += "; " + std::to_string(n - k) + " states of sampled blocks that nothing reads or moves left out";
  m = std::move(r);
}

}  // namespace

DiagramFunction::DiagramFunction(std::shared_ptr<const Diagram> d, const LinearizeOptions& o, const SolverSpec& solver)
    : d_(std::move(d)), o_(o) {
  const Diagram& dg = *d_;
  if (!dg.groups().empty())
    throw InputError(command_line(), "linearising a diagram with enabled or triggered subsystems is not supported");
  if (!dg.loops().empty())
    throw InputError(command_line(), "linearising a diagram with algebraic loops is not supported");
  if (o.in.empty() && !o.trim) throw InputError(command_line(), "name at least one input point with --in block.port");
  if (o.out.empty() && !o.trim) throw InputError(command_line(), "name at least one output point with --out block.port");
  if (!(o.step > 0)) throw InputError(command_line(), "--step must be > 0, got " + format_number(o.step));
  ctx_ = std::make_unique<Context>(d_);
  const auto n = static_cast<size_t>(dg.num_blocks());
  special_of_.assign(n, {});
  const auto special = [&](const OutputRef& p) -> Special& {
    for (int k : special_of_[p.block]) {
      if (special_[static_cast<size_t>(k)].port.port == p.port) return special_[static_cast<size_t>(k)];
    }
    special_of_[p.block].push_back(static_cast<int>(special_.size()));
    special_.push_back({p, -1, false, {}, {}});
    return special_.back();
  };
  std::vector<OutputRef> opens;
  for (const auto& text : o.open) {
    const SignalPoint p = parse_point(dg, text, "--open");
    if (!in_loop(dg, p.port))
      throw InputError(command_line(), "--open '" + text + "' is in no loop: nothing that signal drives feeds back to it; "
                                       "open a signal of a feedback loop, or leave --open out");
    opens.push_back(p.port);
  }
  ChainPoints points;
  for (const auto& text : o.in) {
    in_.push_back(parse_point(dg, text, "--in"));
    Special& s = special(in_.back().port);
    if (s.u_begin < 0) {
      s.u_begin = full_nu_;
      full_nu_ += dg.output_width(in_.back().port.block, in_.back().port.port);
      points.inject.push_back(s.port);
    }
    for (int e : elements(dg, in_.back())) u_cols_.push_back(s.u_begin + e);
    for (const auto& name : element_names(dg, in_.back())) u_names_.push_back(name);
  }
  for (const auto& text : o.out) {
    out_.push_back(parse_point(dg, text, "--out"));
    const SignalPoint& p = out_.back();
    const bool reached = std::any_of(in_.begin(), in_.end(), [&](const SignalPoint& i) { return reaches(dg, i.port, p.port, opens); });
    if (!reached && !o.trim)
      throw InputError(command_line(), "--out '" + text + "' is not reachable from any --in: no path leads there from " + o.in.front() +
                                           (o.in.size() > 1 ? " or the others" : "") + (opens.empty() ? "" : " with the loop opened") +
                                           ", so its model would be zero; name a signal downstream of an input");
    for (int e : elements(dg, p)) y_src_.emplace_back(p.port, e);
    for (const auto& name : element_names(dg, p)) y_names_.push_back(name);
    points.taps.push_back(p.port);
  }
  for (const OutputRef& p : opens) special(p).held = true, points.hold.push_back(p);

  // Which states: continuous ones, and sampled ones of one rate; nothing else is linearised.
  std::vector<std::pair<double, std::string>> rates;  // each rate, with the blocks that sample at it
  for (size_t b = 0; b < n; ++b) {
    const Context::Slot& s = ctx_->slot(b);
    const std::string& name = dg.block(b).name;
    const int nx = static_cast<int>(s.io.x().size()), nz = static_cast<int>(s.io.z().size());
    // A block with discrete states and no sample time updates at every major step (memory, the transport
    // delays): no rate to linearise at. One with continuous states too (pid_controller) declares both sets
    // and, unsampled, never updates the discrete ones.
    if (!s.discrete && nz > 0 && nx == 0)
      throw InputError(command_line(), "block '" + name + "' (" + dg.compiled(b).def.info->type +
                                           ") has discrete states without a sample time (memory, delays): linearize does not support it");
    if (s.discrete) {
      const auto same = [&](const auto& r) { return std::abs(r.first - s.period) <= 1e-12 * s.period; };
      const auto it = std::find_if(rates.begin(), rates.end(), same);
      if (it == rates.end()) rates.emplace_back(s.period, "'" + name + "'");
      else if (it->second.size() < 60) it->second += ", '" + name + "'";
      if (!sampled_.empty() && std::abs(s.offset - offset_) > 1e-12 * s.period)
        throw InputError(command_line(), "block '" + name + "' samples at offset " + format_number(s.offset) + " s and '" +
                                             dg.block(sampled_.front()).name + "' at " + format_number(offset_) +
                                             " s: linearising sampled blocks with different offsets is not supported");
      period_ = s.period, offset_ = s.offset;
      sampled_.push_back(b);
    }
    if (!s.discrete && nx > 0) stateful_.push_back(b);
  }
  if (rates.size() > 1) {
    std::string list;
    for (const auto& [period, blocks] : rates) list += (list.empty() ? "" : "; ") + format_number(period) + " s (" + blocks + ")";
    throw InputError(command_line(), "the diagram samples at " + std::to_string(rates.size()) + " rates: " + list +
                                         "; linearize handles one rate: give the sampled blocks one sample_time");
  }
  discrete_ = !sampled_.empty();
  hybrid_ = discrete_ && !stateful_.empty();
  // The state vector: the continuous states, then each sampled block's discrete states and the continuous
  // ones it runs at its rate (forward Euler at its hits, as the engine does).
  const auto add = [&](size_t b, std::span<double> v, const char* kind) {
    for (size_t i = 0; i < v.size(); ++i) {
      state_ptr_.push_back(&v[i]);
      state_block_.push_back(b);
      state_names_.push_back(dg.block(b).name + kind + (v.size() == 1 ? "" : "[" + std::to_string(i) + "]"));
    }
  };
  for (size_t b : stateful_) add(b, ctx_->slot(b).io.x_mut(), ".x");
  nc_ = static_cast<long>(state_ptr_.size());
  for (size_t b : sampled_) add(b, ctx_->slot(b).io.z(), ".z"), add(b, ctx_->slot(b).io.x_mut(), ".x");
  // What a sampled loop's continuous part sees of the sampled blocks between hits: their outputs, held.
  for (size_t b : sampled_) {
    for (int p = 0; p < static_cast<int>(dg.output_names(b).size()); ++p) {
      held_ports_.push_back({{b, static_cast<size_t>(p)}, nv_});
      nv_ += dg.output_width(b, static_cast<size_t>(p));
    }
  }
  if (!hybrid_) nc_ = 0, held_ports_.clear(), nv_ = 0;
  order_ = dg.order();

  // The operating point.
  ufull_ = Eigen::VectorXd::Zero(full_nu_);
  for (Special& s : special_) {
    s.raw.assign(static_cast<size_t>(dg.output_width(s.port.block, s.port.port)), 0.0);
    s.held = false;  // the openings hold once the point's values are known
  }
  if (!o.op_file.empty()) {
    const OperatingPoint op = read_operating_point(o.op_file);
    t_ = op.t;
    ctx_->reset();
    for (const auto& [block, values] : op.states) {
      const int b = dg.find_block(block);
      if (b < 0) throw InputError({o.op_file, 0, 0}, "states of '" + block + "': no such block in the diagram");
      std::vector<double*> x;
      for (size_t i = 0; i < state_ptr_.size(); ++i) {
        if (state_block_[i] == static_cast<size_t>(b)) x.push_back(state_ptr_[i]);
      }
      if (x.size() != values.size())
        throw InputError({o.op_file, 0, 0}, "states of '" + block + "': " + std::to_string(values.size()) + " values for " +
                                                std::to_string(x.size()) + " states");
      for (size_t i = 0; i < x.size(); ++i) *x[i] = values[i];
    }
    for (const auto& [signal, values] : op.signals) {
      const SignalPoint p = parse_point(dg, signal, o.op_file + ": signals");
      Special& s = special(p.port);
      s.raw.assign(static_cast<size_t>(dg.output_width(p.port.block, p.port.port)), 0.0);
      if (values.size() != s.raw.size())
        throw InputError({o.op_file, 0, 0}, "signal '" + signal + "': " + std::to_string(values.size()) + " values for width " +
                                                std::to_string(s.raw.size()));
      s.held = true, s.value = values;
    }
    outputs(true);
  } else if (o.at > 0) {
    SolverSpec sp = solver;
    sp.t_end = o.at;
    RunOptions ro;
    ro.record = false;
    const RunResult r = simulate(*ctx_, sp, ro);
    if (!r.ok) throw std::runtime_error("the simulation to t=" + format_number(o.at) + " failed: " + r.message);
    ctx_->read_every_output();
    t_ = o.at;
    outputs(true);
  } else {
    ctx_->reset();
    outputs(true);
    bool changed = false;
    for (const OrderEntry& e : order_) {
      if (e.phase != Phase::LateOutputs) changed = ctx_->block(e.block).start(ctx_->slot(e.block).io) || changed;
    }
    if (changed) outputs(true);
  }
  for (const OutputRef& p : opens) {
    Special& s = special(p);
    s.held = true, s.value = s.raw;
  }
  x0_.resize(static_cast<long>(state_ptr_.size()));
  for (size_t i = 0; i < state_ptr_.size(); ++i) x0_[static_cast<long>(i)] = *state_ptr_[i];

  // The blocks' partials need every block between the states and injections and the derivatives and taps:
  // the blocks the stateful and tapped ones read, without a plant's second pass that nothing reads.
  std::vector<char> needed(n, 0), read(n * 64, 0);
  std::vector<size_t> stack;
  for (size_t b : stateful_) needed[b] = 1, stack.push_back(b);
  for (const auto& p : points.taps) {
    read[p.block * 64 + std::min<size_t>(p.port, 63)] = 1;
    if (!needed[p.block]) needed[p.block] = 1, stack.push_back(p.block);
  }
  while (!stack.empty()) {
    const size_t b = stack.back();
    stack.pop_back();
    for (const OutputRef& src : dg.compiled(b).sources) {
      if (!src.valid()) continue;
      read[src.block * 64 + std::min<size_t>(src.port, 63)] = 1;
      if (!needed[src.block]) needed[src.block] = 1, stack.push_back(src.block);
    }
  }
  for (const OrderEntry& e : order_) {
    if (!needed[e.block]) continue;
    if (e.phase == Phase::LateOutputs) {
      const auto& outs = ctx_->block(e.block).output_ports();
      bool any = false;
      for (size_t i = 0; i < outs.size(); ++i) any = any || (outs[i].feedthrough && read[e.block * 64 + std::min<size_t>(i, 63)]);
      if (!any) continue;
    }
    chain_order_.push_back(e);
  }
  if (hybrid_) {
    // The flow's partials: the sampled blocks frozen, their outputs held and injected (the columns of v),
    // then the --in ports that are not theirs.
    ChainPoints flow;
    for (const HeldPort& h : held_ports_) flow.inject.push_back(h.port), flow.hold.push_back(h.port);
    for (size_t b : sampled_) flow.frozen.push_back(b);
    for (const OutputRef& p : opens) flow.hold.push_back(p);
    std::vector<long> col_of(special_.size(), -1);
    long next = nc_ + nv_;
    for (size_t k = 0; k < special_.size(); ++k) {
      const Special& sp = special_[k];
      if (sp.u_begin < 0) continue;
      for (const HeldPort& h : held_ports_) {
        if (h.port.block == sp.port.block && h.port.port == sp.port.port) col_of[k] = nc_ + h.begin;
      }
      if (col_of[k] < 0) col_of[k] = next, next += dg.output_width(sp.port.block, sp.port.port), flow.inject.push_back(sp.port);
    }
    for (long c : u_cols_) {
      for (size_t k = 0; k < special_.size(); ++k) {
        const Special& sp = special_[k];
        const long w = dg.output_width(sp.port.block, sp.port.port);
        if (sp.u_begin >= 0 && c >= sp.u_begin && c < sp.u_begin + w) flow_u_col_.push_back(static_cast<size_t>(col_of[k] + c - sp.u_begin));
      }
    }
    std::string why;
    flow_exact_ = !o.force_differences && flow_chain_.set_up(*ctx_, chain_order_, flow, why);
    why_not_exact_ = "a sampled loop at T = " + format_number(period_) + " s: the hit differenced, the continuous flow " +
                     (flow_exact_ ? std::string("by the blocks' partials") : "differenced (" + (o.force_differences ? std::string("asked for") : why) + ")") +
                     " and discretised exactly by zero-order hold";
  } else if (discrete_) {
    why_not_exact_ = "sampled blocks are differenced at their rate";
  } else if (o.force_differences) {
    why_not_exact_ = "asked for (--differences)";
  } else {
    exact_ = chain_.set_up(*ctx_, chain_order_, points, why_not_exact_);
  }
}

void DiagramFunction::set_state(const Eigen::VectorXd& x) {
  for (size_t i = 0; i < state_ptr_.size(); ++i) *state_ptr_[i] = x[static_cast<long>(i)];
}

void DiagramFunction::outputs(bool major, const Eigen::VectorXd* held) {
  for (const OrderEntry& e : order_) {
    Context::Slot& s = ctx_->slot(e.block);
    if (held && s.discrete) {
      // Between hits a sampled block's outputs are what it gave at the last hit; readers see them plus
      // the injections there (the inputs are held too).
      for (const HeldPort& h : held_ports_) {
        if (h.port.block != e.block) continue;
        const auto out = s.io.out(static_cast<int>(h.port.port));
        for (size_t i = 0; i < out.size(); ++i) out[i] = (*held)[h.begin + static_cast<long>(i)];
      }
      for (int k : special_of_[e.block]) {
        Special& sp = special_[static_cast<size_t>(k)];
        const auto out = s.io.out(static_cast<int>(sp.port.port));
        std::copy(out.begin(), out.end(), sp.raw.begin());
        if (sp.u_begin < 0) continue;
        for (size_t i = 0; i < out.size(); ++i) out[i] += ufull_[sp.u_begin + static_cast<long>(i)];
      }
      continue;
    }
    // A second pass of a block may leave an output as it was: it must find what its block computed there.
    for (int k : special_of_[e.block]) {
      const Special& sp = special_[static_cast<size_t>(k)];
      std::copy(sp.raw.begin(), sp.raw.end(), s.io.out(static_cast<int>(sp.port.port)).begin());
    }
    s.io.t = t_;
    s.io.t_major = t_;
    s.io.major = major;
    ctx_->block(e.block).outputs(s.io);
    s.io.major = false;
    for (int k : special_of_[e.block]) {
      Special& sp = special_[static_cast<size_t>(k)];
      const auto out = s.io.out(static_cast<int>(sp.port.port));
      std::copy(out.begin(), out.end(), sp.raw.begin());
      for (size_t i = 0; i < out.size(); ++i) {
        out[i] = (sp.held ? sp.value[i] : sp.raw[i]) + (sp.u_begin >= 0 ? ufull_[sp.u_begin + static_cast<long>(i)] : 0.0);
      }
    }
  }
  ++evaluations_;
}

Eigen::VectorXd DiagramFunction::full_u(const Eigen::VectorXd& u) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(full_nu_);
  for (size_t j = 0; j < u_cols_.size(); ++j) f[u_cols_[j]] += u[static_cast<long>(j)];
  return f;
}

void DiagramFunction::eval(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f, Eigen::VectorXd& y) {
  if (hybrid_) {
    Eigen::VectorXd next, v, xdot;
    hit(x, u, next, v, y);
    flow(x, v, u, xdot);
    f.resize(nx());
    f << xdot, next;
    return;
  }
  set_state(x);
  ufull_ = full_u(u);
  outputs(false);
  f.resize(nx());
  long k = 0;
  if (discrete_) {
    update_sampled();
    for (double* p : state_ptr_) f[k++] = *p;
    set_state(x);
  } else {
    for (size_t b : stateful_) {
      Context::Slot& s = ctx_->slot(b);
      s.io.t = s.io.t_major = t_;
      ctx_->block(b).derivatives(s.io);
      for (double v : s.io.xdot()) f[k++] = v;
    }
  }
  read_outputs(y);
}

void DiagramFunction::update_sampled() {
  // One hit, as Engine::major takes it: the update, then forward Euler of the block's continuous states.
  for (size_t b : sampled_) {
    Context::Slot& s = ctx_->slot(b);
    s.io.t = s.io.t_major = t_;
    ctx_->block(b).update(s.io);
    if (s.io.x().empty()) continue;
    ctx_->block(b).derivatives(s.io);
    const auto xs = s.io.x_mut();
    const auto xd = s.io.xdot();
    for (size_t i = 0; i < xs.size(); ++i) xs[i] += s.period * xd[i];
  }
}

void DiagramFunction::read_outputs(Eigen::VectorXd& y) const {
  y.resize(ny());
  for (size_t r = 0; r < y_src_.size(); ++r) {
    const auto& [port, e] = y_src_[r];
    double v = ctx_->slot(port.block).io.out(static_cast<int>(port.port))[static_cast<size_t>(e)];
    for (int s : special_of_[port.block]) {
      const Special& sp = special_[static_cast<size_t>(s)];
      if (sp.port.port == port.port) v = sp.raw[static_cast<size_t>(e)];
    }
    y[static_cast<long>(r)] = v;
  }
}

void DiagramFunction::hit(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& next, Eigen::VectorXd& v,
                          Eigen::VectorXd& y) {
  set_state(x);
  ufull_ = full_u(u);
  outputs(false);
  read_outputs(y);
  v.resize(nv_);
  for (const HeldPort& h : held_ports_) {
    const auto out = ctx_->slot(h.port.block).io.out(static_cast<int>(h.port.port));
    for (size_t i = 0; i < out.size(); ++i) v[h.begin + static_cast<long>(i)] = out[i];
    for (int k : special_of_[h.port.block]) {  // what readers see, less the injection (held with u)
      const Special& sp = special_[static_cast<size_t>(k)];
      if (sp.port.port != h.port.port || sp.u_begin < 0) continue;
      for (size_t i = 0; i < out.size(); ++i) v[h.begin + static_cast<long>(i)] -= ufull_[sp.u_begin + static_cast<long>(i)];
    }
  }
  update_sampled();
  next.resize(nx() - nc_);
  for (long i = nc_; i < nx(); ++i) next[i - nc_] = *state_ptr_[static_cast<size_t>(i)];
  set_state(x);
}

void DiagramFunction::flow(const Eigen::VectorXd& x, const Eigen::VectorXd& v, const Eigen::VectorXd& u, Eigen::VectorXd& xdot) {
  set_state(x);
  ufull_ = full_u(u);
  outputs(false, &v);
  xdot.resize(nc_);
  long k = 0;
  for (size_t b : stateful_) {
    Context::Slot& s = ctx_->slot(b);
    s.io.t = s.io.t_major = t_;
    ctx_->block(b).derivatives(s.io);
    for (double d : s.io.xdot()) xdot[k++] = d;
  }
}

void DiagramFunction::linearize_hybrid(const Eigen::VectorXd& x, const Eigen::VectorXd& u, LinearModel& m) {
  const long n = nx(), nd = n - nc_, nu_ = nu(), nyl = ny();
  // The hit: (x, u) -> (sampled x[k+1], held v, y); the flow: (continuous x, v, u) -> x'.
  Eigen::MatrixXd Hx(nd + nv_ + nyl, n), Hu(nd + nv_ + nyl, nu_), Fx(nc_, nc_), Fv(nc_, nv_), Fu(nc_, nu_);
  Eigen::VectorXd a, b, c, v0, y0, next0;
  Eigen::VectorXd xs = x, us = u;
  const auto at_hit = [&](Eigen::VectorXd& r) {
    hit(xs, us, a, b, c);
    r.resize(nd + nv_ + nyl);
    r << a, b, c;
  };
  central_differences(xs, o_.step, Hx, at_hit);
  central_differences(us, o_.step, Hu, at_hit);
  hit(x, u, next0, v0, y0);
  if (flow_exact_) {
    flow(x, v0, u, a);
    flow_chain_.compute(*ctx_, t_, t_);
    for (long r = 0; r < nc_; ++r) {
      size_t lo = 0, hi = 0;
      const double* row = flow_chain_.xdot_row(static_cast<size_t>(r), lo, hi);
      for (long c2 = 0; c2 < nc_; ++c2) Fx(r, c2) = row[c2];
      for (long j = 0; j < nv_; ++j) Fv(r, j) = row[nc_ + j];
      for (long j = 0; j < nu_; ++j) Fu(r, j) = row[flow_u_col_[static_cast<size_t>(j)]];
    }
  }
  if (!flow_exact_) {
    Eigen::VectorXd vs = v0;
    const auto rate = [&](Eigen::VectorXd& r) { flow(xs, vs, us, r); };
    central_differences(xs, o_.step, Fx, rate);  // the continuous states, x's first nc_
    central_differences(vs, o_.step, Fv, rate);
    central_differences(us, o_.step, Fu, rate);
  }
  Eigen::MatrixXd Fin(nc_, nv_ + nu_);
  Fin << Fv, Fu;
  Eigen::MatrixXd Phi, Gamma;
  zero_order_hold(Fx, Fin, period_, Phi, Gamma);
  const Eigen::MatrixXd Gv = Gamma.leftCols(nv_), Gu = Gamma.rightCols(nu_);
  // x_c[k+1] = Phi x_c + Gv v + Gu u, with v = Vx x + Vu u from the hit.
  const auto Vx = Hx.middleRows(nd, nv_), Vu = Hu.middleRows(nd, nv_);
  m.A.topRows(nc_) = Gv * Vx;
  m.A.topLeftCorner(nc_, nc_) += Phi;
  m.B.topRows(nc_) = Gv * Vu + Gu;
  m.A.bottomRows(nd) = Hx.topRows(nd);
  m.B.bottomRows(nd) = Hu.topRows(nd);
  m.C = Hx.bottomRows(nyl);
  m.D = Hu.bottomRows(nyl);
  flow(x, v0, u, a);
  hit(x, u, next0, v0, y0);  // leaves the diagram at the point
}

LinearModel DiagramFunction::linearize(const Eigen::VectorXd& x, const Eigen::VectorXd& u, bool reduce) {
  LinearModel m;
  m.states = state_names_, m.inputs = u_names_, m.outputs = y_names_;
  m.sample_time = period_;
  m.t = t_;
  const long nxl = nx(), nul = nu(), nyl = ny();
  m.A.setZero(nxl, nxl), m.B.setZero(nxl, nul), m.C.setZero(nyl, nxl), m.D.setZero(nyl, nul);
  const long long before = evaluations_;
  Eigen::VectorXd f, y;
  if (hybrid_) {
    linearize_hybrid(x, u, m);
    m.method = flow_exact_ ? "exact flow, differenced hit" : "central differences";
    m.method_note = why_not_exact_ + "; step " + format_number(o_.step) + " * max(1, |value|)";
  } else if (exact_) {
    eval(x, u, f, y);
    chain_.compute(*ctx_, t_, t_);
    const auto nxs = static_cast<size_t>(nxl);
    for (long r = 0; r < nxl; ++r) {
      size_t lo = 0, hi = 0;
      const double* row = chain_.xdot_row(static_cast<size_t>(r), lo, hi);
      for (long c = 0; c < nxl; ++c) m.A(r, c) = row[c];
      for (long j = 0; j < nul; ++j) m.B(r, j) = row[nxs + static_cast<size_t>(u_cols_[static_cast<size_t>(j)])];
    }
    size_t tap = 0, row_i = 0;
    for (const SignalPoint& p : out_) {
      for (int e : elements(*d_, p)) {
        const double* row = chain_.tap_row(tap, static_cast<size_t>(e));
        for (long c = 0; c < nxl; ++c) m.C(static_cast<long>(row_i), c) = row[c];
        for (long j = 0; j < nul; ++j) m.D(static_cast<long>(row_i), j) = row[nxs + static_cast<size_t>(u_cols_[static_cast<size_t>(j)])];
        ++row_i;
      }
      ++tap;
    }
    m.method = "exact";
    m.method_note = "the blocks' partials, by the chain rule";
  } else {
    // f and y stacked, each column then split between A and C (B and D)
    Eigen::VectorXd xs = x, us = u, fs, ys;
    const auto stacked = [&](Eigen::VectorXd& r) {
      eval(xs, us, fs, ys);
      r.resize(fs.size() + ys.size());
      r << fs, ys;
    };
    Eigen::MatrixXd in_x(nxl + nyl, nxl), in_u(nxl + nyl, nul);
    central_differences(xs, o_.step, in_x, stacked);
    central_differences(us, o_.step, in_u, stacked);
    m.A = in_x.topRows(nxl), m.C = in_x.bottomRows(nyl);
    m.B = in_u.topRows(nxl), m.D = in_u.bottomRows(nyl);
    eval(x, u, f, y);  // leaves the diagram at the point
    m.method = "central differences";
    m.method_note = why_not_exact_ + "; step " + format_number(o_.step) + " * max(1, |value|)";
  }
  m.evaluations = evaluations_ - before;
  if (discrete_ && reduce) drop_inert(m);
  return m;
}

std::vector<std::pair<std::string, std::vector<double>>> DiagramFunction::block_states(const Eigen::VectorXd& x) const {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  for (size_t i = 0; i < state_ptr_.size(); ++i) {
    if (i == 0 || state_block_[i] != state_block_[i - 1]) out.emplace_back(d_->block(state_block_[i]).name, std::vector<double>{});
    out.back().second.push_back(x[static_cast<long>(i)]);
  }
  return out;
}

std::vector<std::pair<std::string, std::vector<double>>> DiagramFunction::held_signals(const Eigen::VectorXd& u) const {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  const Eigen::VectorXd f = full_u(u);
  for (const Special& s : special_) {
    if (s.u_begin < 0) continue;
    std::vector<double> v = s.held ? s.value : s.raw;
    for (size_t i = 0; i < v.size(); ++i) v[i] += f[s.u_begin + static_cast<long>(i)];
    out.emplace_back(port_name(*d_, s.port), v);
  }
  return out;
}

}  // namespace blocksim::design
