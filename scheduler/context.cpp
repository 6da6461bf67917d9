#include "scheduler/context.hpp"

#include <filesystem>

namespace blocksim {

int ScopeLog::column(const std::string& label) const {
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == label) return static_cast<int>(i) + 1;
  }
  return -1;
}

Context::Context(std::shared_ptr<const Diagram> diagram, const ParameterSet& params)
    : diagram_(std::move(diagram)) {
  const Diagram& d = *diagram_;
  blocks_ = d.instantiate(params);
  const int n = d.num_blocks();
  slots_.resize(static_cast<size_t>(n));

  // Signal buffer: every output, then one zero region per unconnected optional input.
  size_t nsig = 0, nin = 0, nout = 0;
  for (int b = 0; b < n; ++b) {
    for (int w : d.output_widths(b)) nsig += static_cast<size_t>(w);
    for (size_t i = 0; i < d.input_widths(b).size(); ++i) {
      if (!d.source(b, static_cast<int>(i)).valid()) nsig += static_cast<size_t>(d.input_widths(b)[i]);
    }
    nin += d.input_widths(b).size();
    nout += d.output_widths(b).size();
  }
  signals_.assign(nsig, 0.0);
  in_ptr_.resize(nin);
  in_w_.resize(nin);
  in_conn_.resize(nin);
  out_ptr_.resize(nout);
  out_w_.resize(nout);

  std::vector<size_t> out_offset;  // per (block, port), flattened
  std::vector<size_t> out_first(static_cast<size_t>(n));
  size_t pos = 0;
  for (int b = 0; b < n; ++b) {
    out_first[static_cast<size_t>(b)] = out_offset.size();
    slots_[static_cast<size_t>(b)].out_begin = static_cast<int>(pos);
    for (int w : d.output_widths(b)) out_offset.push_back(pos), pos += static_cast<size_t>(w);
    slots_[static_cast<size_t>(b)].out_size =
        static_cast<int>(pos) - slots_[static_cast<size_t>(b)].out_begin;
  }

  // States: solver-integrated first, then those of discrete blocks.
  int nx_cont = 0, nx_disc = 0, nz = 0;
  for (int b = 0; b < n; ++b) {
    const bool discrete = d.block(b).sample_time.has_value();
    (discrete ? nx_disc : nx_cont) += blocks_[static_cast<size_t>(b)]->num_continuous_states();
    nz += blocks_[static_cast<size_t>(b)]->num_discrete_states();
  }
  nxc_ = nx_cont;
  x_.assign(static_cast<size_t>(nx_cont + nx_disc), 0.0);
  xdot_.assign(x_.size(), 0.0);
  z_.assign(static_cast<size_t>(nz), 0.0);

  size_t ii = 0, oi = 0;
  int xc = 0, xd = nx_cont, zi = 0;
  for (int b = 0; b < n; ++b) {
    Slot& s = slots_[static_cast<size_t>(b)];
    const Block& blk = *blocks_[static_cast<size_t>(b)];
    const auto& in_w = d.input_widths(b);
    s.io.in_ = in_ptr_.data() + ii;
    s.io.in_w_ = in_w_.data() + ii;
    s.io.in_connected_ = in_conn_.data() + ii;
    for (size_t i = 0; i < in_w.size(); ++i, ++ii) {
      const OutputRef src = d.source(b, static_cast<int>(i));
      in_w_[ii] = in_w[i];
      in_conn_[ii] = src.valid() ? 1 : 0;
      if (src.valid()) {
        in_ptr_[ii] = signals_.data() +
                      out_offset[out_first[static_cast<size_t>(src.block)] + static_cast<size_t>(src.port)];
      } else {
        in_ptr_[ii] = signals_.data() + pos;  // zeros, never written
        pos += static_cast<size_t>(in_w[i]);
      }
    }
    s.io.out_ = out_ptr_.data() + oi;
    s.io.out_w_ = out_w_.data() + oi;
    for (size_t o = 0; o < d.output_widths(b).size(); ++o, ++oi) {
      out_ptr_[oi] = signals_.data() + out_offset[out_first[static_cast<size_t>(b)] + o];
      out_w_[oi] = d.output_widths(b)[o];
    }
    const auto& st = d.block(b).sample_time;
    s.discrete = st.has_value();
    s.period = st ? st->period : 0;
    s.offset = st ? st->offset : 0;
    s.io.period = s.period;
    const int nxb = blk.num_continuous_states();
    int& xpos = s.discrete ? xd : xc;
    s.x_begin = xpos;
    s.io.x_ = x_.data() + xpos;
    s.io.xdot_ = xdot_.data() + xpos;
    s.io.nx_ = nxb;
    xpos += nxb;
    s.io.z_ = z_.data() + zi;
    s.io.nz_ = blk.num_discrete_states();
    zi += s.io.nz_;
    s.io.fault_ = &s.fault;  // slots_ is never resized after this loop
  }

  // Scope logs.
  for (int b = 0; b < n; ++b) {
    if (d.block(b).info->type != "scope") continue;
    ScopeLog log;
    log.block = b;
    const FlatBlock& fb = d.block(b);
    log.file = scope_file(fb);
    std::vector<std::string> given;
    if (auto it = fb.params.find("labels"); it != fb.params.end()) {
      const Value v = evaluate(it->second.expr, ParamType::StringList, {});
      given = v.texts;
    }
    int width = 0;
    for (int w : d.input_widths(b)) width += w;
    log.width = width;
    if (!given.empty()) {
      if (static_cast<int>(given.size()) != width) {
        const SourceLoc loc = fb.params.at("labels").expr.loc;
        throw InputError(loc, "scope '" + fb.name + "' logs " + std::to_string(width) + " columns but has " +
                                  std::to_string(given.size()) + " labels");
      }
      log.labels = given;
    } else {
      for (size_t i = 0; i < d.input_widths(b).size(); ++i) {
        const OutputRef src = d.source(b, static_cast<int>(i));
        const std::string base =
            d.block(src.block).name + "." + d.output_names(src.block)[static_cast<size_t>(src.port)];
        const int w = d.input_widths(b)[i];
        if (w == 1)
          log.labels.push_back(base);
        else
          for (int k = 0; k < w; ++k) log.labels.push_back(base + "[" + std::to_string(k) + "]");
      }
    }
    logs_.push_back(std::move(log));
  }
  reset();
}

void Context::reset() {
  std::fill(signals_.begin(), signals_.end(), 0.0);
  std::fill(x_.begin(), x_.end(), 0.0);
  std::fill(xdot_.begin(), xdot_.end(), 0.0);
  std::fill(z_.begin(), z_.end(), 0.0);
  for (size_t b = 0; b < blocks_.size(); ++b) {
    slots_[b].hit = 0;
    slots_[b].fault = nullptr;
    slots_[b].io.t = slots_[b].io.t_major = 0;
    blocks_[b]->initialize(slots_[b].io);
  }
  for (auto& log : logs_) log.data.clear();
}

const ScopeLog* Context::log(const std::string& scope_block) const {
  for (const auto& l : logs_) {
    const std::string& name = diagram_->block(l.block).name;
    if (name == scope_block || std::filesystem::path(l.file).stem() == scope_block) return &l;
  }
  return nullptr;
}

void Context::reserve_log_rows(size_t rows) {
  for (auto& l : logs_) {
    if (l.enabled) l.data.reserve(rows * static_cast<size_t>(l.width + 1));
  }
}

void Context::record(double t) {
  for (auto& l : logs_) {
    if (!l.enabled) continue;
    const Slot& s = slots_[static_cast<size_t>(l.block)];
    l.data.push_back(t);
    const int ni = static_cast<int>(diagram_->input_widths(l.block).size());
    for (int i = 0; i < ni; ++i) {
      for (double v : s.io.in(i)) l.data.push_back(v);
    }
  }
}

std::vector<std::vector<double>>& Context::work(size_t vectors) {
  if (work_.size() < vectors) work_.resize(vectors);
  for (auto& w : work_) w.resize(x_.size());
  return work_;
}

}  // namespace blocksim
