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
  std::vector<BlockTiming> timing;
  blocks_ = d.instantiate(params, &timing);
  const size_t n = blocks_.size();
  slots_.resize(n);

  // Signals, as the compiler laid them out; ports are views into them.
  signals_.assign(d.num_signals(), 0.0);
  size_t nin = 0, nout = 0;
  for (const CompiledBlock& cb : d.blocks()) nin += cb.in_w.size(), nout += cb.out_w.size();
  in_ptr_.resize(nin);
  in_w_.resize(nin);
  in_conn_.resize(nin);
  out_ptr_.resize(nout);
  out_w_.resize(nout);

  // States (sized by the block instances): solver-integrated first, then those of discrete blocks.
  size_t nx_cont = 0, nx_disc = 0, nz = 0, nm = 0;
  for (size_t b = 0; b < n; ++b) {
    (d.compiled(b).discrete ? nx_disc : nx_cont) += static_cast<size_t>(blocks_[b]->num_continuous_states());
    nz += static_cast<size_t>(blocks_[b]->num_discrete_states());
    nm += static_cast<size_t>(blocks_[b]->num_modes());
  }
  nxc_ = static_cast<int>(nx_cont);
  x_.assign(nx_cont + nx_disc, 0.0);
  xdot_.assign(x_.size(), 0.0);
  z_.assign(nz, 0.0);
  m_.assign(nm, 0.0);

  size_t ii = 0, oi = 0, xc = 0, xd = nx_cont, zi = 0, mi = 0;
  for (size_t b = 0; b < n; ++b) {
    Slot& s = slots_[b];
    const Block& blk = *blocks_[b];
    const CompiledBlock& cb = d.compiled(b);
    s.io.in_ = in_ptr_.data() + ii;
    s.io.in_w_ = in_w_.data() + ii;
    s.io.in_connected_ = in_conn_.data() + ii;
    for (size_t i = 0; i < cb.in_w.size(); ++i, ++ii) {
      in_w_[ii] = cb.in_w[i];
      in_conn_[ii] = cb.sources[i].valid() ? 1 : 0;
      in_ptr_[ii] = signals_.data() + cb.in_offset[i];
    }
    s.io.out_ = out_ptr_.data() + oi;
    s.io.out_w_ = out_w_.data() + oi;
    for (size_t o = 0; o < cb.out_w.size(); ++o, ++oi) {
      out_ptr_[oi] = signals_.data() + cb.out_offset[o];
      out_w_[oi] = cb.out_w[o];
    }
    s.out_begin = cb.out_begin;
    s.out_size = cb.out_size;
    s.discrete = cb.discrete;
    s.period = timing[b].period;
    s.offset = timing[b].offset;
    s.io.period = s.period;
    const int nxb = blk.num_continuous_states();
    size_t& xpos = s.discrete ? xd : xc;
    s.x_begin = xpos;
    s.io.x_ = x_.data() + xpos;
    s.io.xdot_ = xdot_.data() + xpos;
    s.io.nx_ = nxb;
    xpos += static_cast<size_t>(nxb);
    s.io.z_ = z_.data() + zi;
    s.io.nz_ = blk.num_discrete_states();
    zi += static_cast<size_t>(s.io.nz_);
    s.io.m_ = m_.data() + mi;
    s.io.nm_ = blk.num_modes();
    mi += static_cast<size_t>(s.io.nm_);
    s.io.fault_ = &s.fault;  // slots_ is never resized after this loop
    s.io.fault_value_ = &s.fault_value;
    s.io.memo_ = &memo_;  // the Context is neither copied nor moved
  }

  // Scope logs, as the compiler laid them out.
  for (size_t b = 0; b < n; ++b) {
    const auto& layout = d.compiled(b).scope;
    if (!layout) continue;
    ScopeLog log;
    log.block = b;
    log.file = layout->file;
    log.labels = layout->labels;
    log.width = layout->width;
    log.format = layout->format;
    log.format_given = layout->format_given;
    log.options = layout->options;
    logs_.push_back(std::move(log));
  }
  loops_.reserve(d.loops().size());
  for (const AlgebraicLoop& loop : d.loops()) {
    loops_.emplace_back(d, loop);
    for (const auto& ti : loop.torn_inputs)
      in_ptr_[static_cast<size_t>(slots_[ti.block].io.in_ - in_ptr_.data()) + ti.input] =
          loops_.back().torn_value(ti.tear);
  }
  reset();
}

void Context::reset() {
  memo_.clear();
  std::fill(signals_.begin(), signals_.end(), 0.0);
  std::fill(x_.begin(), x_.end(), 0.0);
  std::fill(xdot_.begin(), xdot_.end(), 0.0);
  std::fill(z_.begin(), z_.end(), 0.0);
  std::fill(m_.begin(), m_.end(), 0.0);
  for (size_t b = 0; b < blocks_.size(); ++b) {
    slots_[b].hit = 0;
    slots_[b].fault = nullptr;
    slots_[b].fault_value = 0;
    slots_[b].io.t = slots_[b].io.t_major = 0;
    blocks_[b]->initialize(slots_[b].io);
  }
  for (auto& log : logs_) log.data.clear();
  for (auto& loop : loops_) loop.reset();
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
    if (l.enabled && l.stream < 0) l.data.reserve(rows * static_cast<size_t>(l.width + 1));
  }
}

bool Context::record(double t) {
  for (auto& l : logs_) {
    if (!l.enabled) continue;
    const Slot& s = slots_[l.block];
    const size_t ni = diagram_->input_widths(l.block).size();
    if (l.stream >= 0) {  // a copy into the writer thread's queue; the text is made there
      const size_t k = static_cast<size_t>(l.stream);
      double* row = log_thread_->row(k);
      *row++ = t;
      for (size_t i = 0; i < ni; ++i) {
        for (double v : s.io.in(static_cast<int>(i))) *row++ = v;
      }
      log_thread_->commit_row(k);
      continue;
    }
    l.data.push_back(t);
    for (size_t i = 0; i < ni; ++i) {
      for (double v : s.io.in(static_cast<int>(i))) l.data.push_back(v);
    }
  }
  return !log_thread_ || !log_thread_->failed();
}

void Context::open_streams(const std::string& dir, size_t queue_rows, const LogWriterFactory& make_writer) {
  close_streams();
  log_thread_.reset();
  std::vector<ScopeLogThread::Scope> scopes;
  for (auto& l : logs_) {
    l.stream = -1;
    if (dir.empty() || !l.enabled) continue;
    ScopeLogThread::Scope scope;
    scope.name = diagram_->block(l.block).name;
    scope.path = (std::filesystem::path(dir) / l.file).string() + ".partial";
    scope.columns = static_cast<size_t>(l.width) + 1;
    scope.writer = make_writer ? make_writer(l) : make_log_writer(l.format, l.options);
    scope.writer->open(scope.path, scope.name, l.labels);  // throws: no log streams, no thread
    scopes.push_back(std::move(scope));
  }
  int k = 0;
  for (auto& l : logs_) {
    if (!dir.empty() && l.enabled) l.stream = k++;
  }
  if (!scopes.empty()) log_thread_ = std::make_unique<ScopeLogThread>(std::move(scopes), queue_rows);
}

void Context::close_streams() {
  if (log_thread_) log_thread_->finish();
}

std::string Context::stream_error(std::string* scope) const {
  if (!log_thread_) return "";
  for (size_t k = 0; k < log_thread_->scopes(); ++k) {
    std::string why = log_thread_->error(k);
    if (why.empty()) continue;
    if (scope) *scope = log_thread_->scope(k).name;
    return "scope '" + log_thread_->scope(k).name + "': " + why;
  }
  return "";
}

std::vector<std::vector<double>>& Context::work(size_t vectors) {
  if (work_.size() < vectors) work_.resize(vectors);
  for (auto& w : work_) w.resize(x_.size());
  return work_;
}

}  // namespace blocksim
