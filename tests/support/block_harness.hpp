#pragma once
// Drives one block outside any diagram, for the per-block unit tests: fixed input widths, then
// outputs()/derivatives()/update() by hand, with the same BlockIo the simulator uses.
#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "blocks/framework/block.hpp"
#include "blocks/framework/registry.hpp"

namespace blocksim::testing {

// Params for a block built by hand: p.set("k", Value::scalar(2)).
inline Params make_params(const std::string& block_name = "blk") {
  return Params(block_name, {"test.yaml", 1, 1}, "", nullptr);
}

// A block, the Params it was built from (its finalize() reads them) and its type's BlockInfo (nullptr for
// a block built by hand): what make_block() returns.
struct MadeBlock {
  std::unique_ptr<Block> block;
  Params params;
  const BlockInfo* info = nullptr;
  Block* operator->() const { return block.get(); }
  Block& operator*() const { return *block; }
};

class BlockHarness {
 public:
  // input_widths: width of each wired input; 0 leaves an optional input unconnected. period > 0: the block
  // runs as with that sample_time (BlockIo::period, and Block::check_period as the compiler calls it).
  BlockHarness(MadeBlock made, std::vector<int> input_widths, double period = 0)
      : block_(std::move(made.block)),
        params_(std::move(made.params)),
        info_(made.info),
        in_w_(std::move(input_widths)) {
    const size_t ni = block_->input_ports().size(), no = block_->output_ports().size();
    if (in_w_.size() != ni) throw std::logic_error("BlockHarness: wrong number of input widths");
    out_w_.assign(no, 0);
    for (int round = 0; round < 4; ++round) block_->infer_widths(in_w_, out_w_);
    for (size_t i = 0; i < ni; ++i) connected_.push_back(in_w_[i] > 0 ? 1 : 0);
    block_->finalize(in_w_, out_w_, params_);
    if (period > 0) block_->check_period(period, params_);  // as the compiler does for a sampled block
    inputs_.resize(ni);
    for (size_t i = 0; i < ni; ++i) inputs_[i].assign(static_cast<size_t>(in_w_[i]), 0.0);
    outputs_.resize(no);
    for (size_t i = 0; i < no; ++i) outputs_[i].assign(static_cast<size_t>(out_w_[i]), 0.0);
    x_.assign(static_cast<size_t>(block_->num_continuous_states()), 0.0);
    xdot_ = x_;
    z_.assign(static_cast<size_t>(block_->num_discrete_states()), 0.0);
    m_.assign(static_cast<size_t>(block_->num_modes()), 0.0);
    for (auto& v : inputs_) in_ptr_.push_back(v.data());
    for (auto& v : outputs_) out_ptr_.push_back(v.data());
    io_.in_ = in_ptr_.data();
    io_.in_w_ = in_w_.data();
    io_.in_connected_ = connected_.data();
    io_.out_ = out_ptr_.data();
    io_.out_w_ = out_w_.data();
    io_.x_ = x_.data();
    io_.xdot_ = xdot_.data();
    io_.nx_ = static_cast<int>(x_.size());
    io_.z_ = z_.data();
    io_.nz_ = static_cast<int>(z_.size());
    io_.m_ = m_.data();
    io_.nm_ = static_cast<int>(m_.size());
    io_.period = period;
    block_->initialize(io_);
  }

  Block& block() { return *block_; }
  // The registry's entry of the block's type (its sample-time kind, say).
  const BlockInfo& info() const {
    if (!info_) throw std::logic_error("BlockHarness: a block built by hand has no BlockInfo");
    return *info_;
  }
  int output_width(int i) const { return out_w_[static_cast<size_t>(i)]; }
  void set_input(int i, std::vector<double> v) {
    auto& dst = inputs_.at(static_cast<size_t>(i));
    if (v.size() != dst.size()) throw std::logic_error("BlockHarness: input width mismatch");
    dst = std::move(v);
    in_ptr_[static_cast<size_t>(i)] = dst.data();
  }
  const std::vector<double>& output(int i = 0) const { return outputs_.at(static_cast<size_t>(i)); }
  std::vector<double>& x() { return x_; }
  std::vector<double>& z() { return z_; }
  std::vector<double>& modes() { return m_; }
  // As under a variable-step solver (true) or a fixed-step one (false, the default): BlockIo::locates_events.
  void set_locates_events(bool on) { io_.locates_events = on; }
  // The memo BlockIo::dynamics_memo() hands the block, as a Context hands one to all its blocks; none by
  // default. Two harnesses given one memo share it as a controller and its plant do in a run.
  void set_dynamics_memo(robot::FactorsMemo* memo) { io_.memo_ = memo; }

  // t_major defaults to t. A major step by default: io.major is true (a block with modes decides them);
  // major = false computes as a solver stage does, with the modes held.
  const std::vector<double>& outputs(double t, double t_major = -1, bool major = true) {
    set_time(t, t_major);
    io_.major = major;
    block_->outputs(io_);
    io_.major = false;
    return outputs_[0];
  }
  // The values of the block's zero-crossing surfaces at t (Block::zero_crossings).
  std::vector<double> zero_crossings(double t) {
    set_time(t, -1);
    std::vector<double> g(static_cast<size_t>(block_->num_zero_crossings()), 0.0);
    block_->zero_crossings(io_, g);
    return g;
  }
  // An event at t in which the surfaces `fired` crossed (+1 rising, -1 falling, 0 not), as the engine makes
  // it: the left-limit outputs (modes held), event(), then a major step's outputs (the right limit).
  // Returns what event() returned.
  bool event(double t, std::vector<signed char> fired) {
    if (fired.size() != static_cast<size_t>(block_->num_zero_crossings()))
      throw std::logic_error("BlockHarness: one fired entry per zero-crossing surface");
    outputs(t, -1, false);
    set_time(t, -1);
    const bool changed = block_->event(io_, fired);
    outputs(t);
    return changed;
  }
  const std::vector<double>& derivatives(double t, double t_major = -1) {
    set_time(t, t_major);
    block_->derivatives(io_);
    return xdot_;
  }
  void update(double t) {
    set_time(t, -1);
    block_->update(io_);
  }
  // One sample hit as the simulator makes it: outputs at t, then update(t). Returns output 0 of the hit.
  std::vector<double> hit(double t) {
    std::vector<double> y = outputs(t);
    update(t);
    return y;
  }
  void constrain() { block_->constrain(io_); }
  bool start(double t) {
    set_time(t, -1);
    return block_->start(io_);
  }
  // The block's partials (Block::partials) at t from the inputs, states and modes as they are, the modes held
  // as in a solver stage; valid until the next call.
  Partials& partials(double t) {
    set_time(t, -1);
    io_.major = false;
    partials_ = Partials(out_w_, in_w_, static_cast<int>(x_.size()));
    block_->partials(io_, partials_);
    return partials_;
  }
  // Central differences, step h, of output o (modes held) and of the derivatives (o = -1) in input i, or in
  // the states (i = -1): what partials() must give. Inputs and states are left as they were.
  Eigen::MatrixXd central_difference(int o, int i, double t, double h) {
    std::vector<double>& v = i < 0 ? x_ : inputs_.at(static_cast<size_t>(i));
    const auto rows =
        static_cast<Eigen::Index>(o < 0 ? xdot_.size() : outputs_.at(static_cast<size_t>(o)).size());
    Eigen::MatrixXd d(rows, static_cast<Eigen::Index>(v.size()));
    const auto value = [&] {
      if (o < 0) return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(derivatives(t).data(), rows));
      outputs(t, -1, false);
      return Eigen::VectorXd(
          Eigen::Map<const Eigen::VectorXd>(outputs_[static_cast<size_t>(o)].data(), rows));
    };
    for (size_t c = 0; c < v.size(); ++c) {
      const double keep = v[c];
      v[c] = keep + h;
      const Eigen::VectorXd up = value();
      v[c] = keep - h;
      const Eigen::VectorXd down = value();
      v[c] = keep;
      d.col(static_cast<Eigen::Index>(c)) = (up - down) / (2 * h);
    }
    return d;
  }

  std::vector<double> breakpoints(double t_end) const {
    std::vector<double> out;
    block_->breakpoints(t_end, out);
    return out;
  }

 private:
  void set_time(double t, double t_major) {
    io_.t = t;
    io_.t_major = t_major < 0 ? t : t_major;
  }
  std::unique_ptr<Block> block_;
  Params params_;
  const BlockInfo* info_;
  std::vector<int> in_w_, out_w_;
  std::vector<char> connected_;
  std::vector<std::vector<double>> inputs_, outputs_;
  std::vector<const double*> in_ptr_;
  std::vector<double*> out_ptr_;
  std::vector<double> x_, xdot_, z_, m_;
  BlockIo io_;
  Partials partials_;
};

// The first component of output 0 at each time t (a major step there) is exactly `want`:
// expect_output_at(h, {{0.0, 0}, {0.5, 2}}).
inline void expect_output_at(BlockHarness& h, std::initializer_list<std::pair<double, double>> at) {
  for (const auto& [t, want] : at) EXPECT_EQ(h.outputs(t)[0], want) << "at t = " << t;
}

// Every partial the engine reads (Block::partials: d y / d u only between feedthrough ports) equals the
// central difference of the block's outputs or derivatives at the inputs and states as set, to `tol`.
inline void expect_partials_match_central_differences(BlockHarness& h, double t = 0, double step = 1e-6,
                                                      double tol = 1e-8) {
  Block& b = h.block();
  ASSERT_TRUE(b.provides_partials());
  const auto& outs = b.output_ports();
  const auto& ins = b.input_ports();
  const int no = static_cast<int>(outs.size()), ni = static_cast<int>(ins.size());
  const auto expect_near = [&](const Eigen::MatrixXd& got, const Eigen::MatrixXd& want,
                               const std::string& what) {
    ASSERT_EQ(got.rows(), want.rows()) << what;
    ASSERT_EQ(got.cols(), want.cols()) << what;
    EXPECT_LE((got - want).cwiseAbs().maxCoeff() / std::max(1.0, want.cwiseAbs().maxCoeff()), tol)
        << what << ": partials\n"
        << got << "\ncentral differences\n"
        << want;
  };
  for (int o = 0; o < no; ++o) {
    if (b.num_continuous_states() > 0)
      expect_near(Eigen::MatrixXd(h.partials(t).dy_dx(o)), h.central_difference(o, -1, t, step),
                  "dy" + std::to_string(o) + "/dx");
    for (int i = 0; i < ni; ++i) {
      if (!outs[static_cast<size_t>(o)].feedthrough || !ins[static_cast<size_t>(i)].feedthrough) continue;
      expect_near(Eigen::MatrixXd(h.partials(t).dy_du(o, i)), h.central_difference(o, i, t, step),
                  "dy" + std::to_string(o) + "/du" + std::to_string(i));
    }
  }
  if (b.num_continuous_states() == 0) return;
  expect_near(Eigen::MatrixXd(h.partials(t).dxdot_dx()), h.central_difference(-1, -1, t, step), "dxdot/dx");
  for (int i = 0; i < ni; ++i)
    expect_near(Eigen::MatrixXd(h.partials(t).dxdot_du(i)), h.central_difference(-1, i, t, step),
                "dxdot/du" + std::to_string(i));
}

// Builds a block through the library registry, so tests also exercise the registered factory.
inline MadeBlock make_block(const std::string& type, const Params& p) {
  const BlockInfo* info = builtin_registry().find(type);
  if (!info) throw std::logic_error("no block type " + type);
  return {info->make(p), p, info};
}

}  // namespace blocksim::testing

#include "scheduler/param_eval.hpp"
#include "util/input_error.hpp"

namespace blocksim::testing {
// The usual way in tests: parameters as the YAML a user would write, defaults and bounds applied by the
// loader's own code. make_block("gain", "{k: [1, 2]}").
inline MadeBlock make_block(const std::string& type, const std::string& params_yaml) {
  const BlockInfo* info = builtin_registry().find(type);
  if (!info) throw std::logic_error("no block type " + type);
  Params p = params_from_yaml(*info, params_yaml, "blk");
  auto block = info->make(p);
  return {std::move(block), std::move(p), info};
}

// A `type` block built from `params_yaml` and wired with these input widths is refused with an InputError
// whose message contains `says`: EXPECT_TRUE(refused_with("gain", "{k: [1, 2]}", {3}, "has width 3")).
inline ::testing::AssertionResult refused_with(const std::string& type, const std::string& params_yaml,
                                               std::vector<int> input_widths, const std::string& says) {
  try {
    BlockHarness h(make_block(type, params_yaml), std::move(input_widths));
  } catch (const InputError& e) {
    if (std::string(e.what()).find(says) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "the InputError does not say \"" << says << "\": " << e.what();
  }
  return ::testing::AssertionFailure() << "expected an InputError saying \"" << says << "\"";
}

// Each of the parameter sets is refused with an InputError when a block of `type` is built from it.
inline void expect_input_errors(const std::string& type, std::initializer_list<const char*> params_yaml) {
  for (const char* yaml : params_yaml)
    EXPECT_THROW(make_block(type, yaml), InputError) << type << " " << yaml;
}
}  // namespace blocksim::testing
