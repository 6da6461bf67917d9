#pragma once
// Everything that changes during one run of a Diagram: block instances built from this run's parameters, one
// contiguous buffer for all signals (ports are views into it), continuous and discrete states, sample-hit
// counters and the scope logs. One Context per thread; reset() restores the initial state exactly.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "robot/factors_memo.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/scope_log_thread.hpp"

namespace blocksim {

// RunOptions::log_queue_rows, `blocksim run --log-queue-rows`: rows each streamed scope may have queued for
// its writer thread before the simulation waits.
inline constexpr size_t kDefaultLogQueueRows = size_t{1} << 14;

struct ScopeLog {
  size_t block = 0;
  std::string file;                 // relative to the run's output directory
  std::vector<std::string> labels;  // one per logged column (after t)
  int width = 0;                    // columns after t
  LogFormat format = LogFormat::Csv;  // as the compiler laid it out (ScopeLayout), or `run --log-format`
  bool format_given = false;          // the scope's own `format:`, which `--log-format` leaves as it is
  LogOptions options;                 // the binary formats' MAT version and compression
  std::vector<double> data;         // row-major: t, values…; capacity reserved for the whole run
  bool enabled = true;              // record() fills it (simulate() sets this from RunOptions::scopes)
  // While a run streams this log to its file (RunOptions::stream_dir): its index in the Context's
  // ScopeLogThread, where record() copies the rows (`data` stays empty); -1 otherwise. write_scopes()
  // finishes the file.
  int stream = -1;
  size_t rows() const { return width + 1 > 0 ? data.size() / static_cast<size_t>(width + 1) : 0; }
  double at(size_t row, int col) const {
    return data[row * static_cast<size_t>(width + 1) + static_cast<size_t>(col)];
  }
  int column(const std::string& label) const;  // 1-based column of a label (0 is t), -1 if none
};

class Context {
 public:
  explicit Context(std::shared_ptr<const Diagram> diagram, const ParameterSet& params = {});
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const Diagram& diagram() const { return *diagram_; }
  std::shared_ptr<const Diagram> diagram_ptr() const { return diagram_; }

  // Back to t = 0: initial states, sample-hit counters and empty logs (capacity kept). Same parameters give
  // bit-identical runs after a reset.
  void reset();
  // Every output computed again, whichever a past run left out as unread (BlockIo::output_read): for a tool
  // that evaluates the blocks itself after a run (`blocksim linearize --at T`).
  void read_every_output() {
    for (auto& s : slots_) s.io.out_read_ = ~std::uint64_t{0};
  }

  // --- used by simulate() and its step loop ---
  struct Slot {
    BlockIo io;
    bool discrete = false;
    double period = 0, offset = 0;
    long long hit = 0;                   // index of the next sample hit
    size_t x_begin = 0;                  // offset of the block's continuous states in x()
    size_t out_begin = 0, out_size = 0;  // its outputs in signals()
    const char* fault = nullptr;         // set through BlockIo::fault(), cleared by reset()
    double fault_value = 0;              // the number fault(why, value) gave, written where why has "{}"
  };
  Block& block(size_t b) { return *blocks_[b]; }
  Slot& slot(size_t b) { return slots_[b]; }
  const Slot& slot(size_t b) const { return slots_[b]; }
  size_t num_blocks() const { return blocks_.size(); }
  std::vector<double>& x() { return x_; }        // [0, solver_states) integrated by the solver; the rest
  std::vector<double>& xdot() { return xdot_; }  // belongs to discrete blocks and advances at their hits
  int solver_states() const { return nxc_; }
  std::vector<double>& signals() { return signals_; }
  std::vector<double>& z() { return z_; }
  std::vector<double>& modes() { return m_; }
  std::vector<ScopeLog>& logs() { return logs_; }
  const std::vector<ScopeLog>& logs() const { return logs_; }
  const ScopeLog* log(const std::string& scope_block) const;  // by block name (or file stem), null if none
  void reserve_log_rows(size_t rows);
  // Appends one row to every enabled scope log (or its stream). False once a stream's writer has failed
  // (stream_error() says why): the run must stop.
  bool record(double t);
  // Makes the LogWriter of a streamed log (tests decorate the CSV one); empty: make_log_writer(Csv).
  using LogWriterFactory = std::function<std::unique_ptr<LogWriter>(const ScopeLog&)>;
  // Streams every enabled log to DIR/FILE.partial through one writer thread (ScopeLogThread, at most
  // `queue_rows` rows queued per log); the others, and every log when `dir` is empty, record in memory and no
  // thread is started. Throws std::runtime_error when a file cannot be created.
  void open_streams(const std::string& dir, size_t queue_rows = kDefaultLogQueueRows,
                    const LogWriterFactory& make_writer = {});
  // Writes out what is queued, closes the files and joins the writer thread; the results stay for
  // write_scopes (log_thread()). Never throws.
  void close_streams();
  const ScopeLogThread* log_thread() const { return log_thread_.get(); }  // null when nothing streams
  // "scope 'NAME': WHY" of the first streamed log whose writer failed, its block's name in `scope` if
  // given; "" while none did.
  std::string stream_error(std::string* scope = nullptr) const;

  // Solver scratch space, allocated once here so the step loop never allocates.
  std::vector<std::vector<double>>& work(size_t vectors);
  // The Newton solver of each of the diagram's algebraic loops (Diagram::loops()).
  LoopSolver& loop(size_t k) { return loops_[k]; }
  // What a model-based controller leaves for the plant it drives (robot/factors_memo.hpp): the one memo of
  // this run, which every block reaches through BlockIo::dynamics_memo(); reset() clears it.
  robot::FactorsMemo& dynamics_memo() { return memo_; }
  const robot::FactorsMemo& dynamics_memo() const { return memo_; }

 private:
  std::shared_ptr<const Diagram> diagram_;
  std::vector<std::unique_ptr<Block>> blocks_;
  std::vector<Slot> slots_;
  std::vector<double> signals_, x_, xdot_, z_, m_;
  int nxc_ = 0;
  std::vector<const double*> in_ptr_;
  std::vector<int> in_w_;
  std::vector<char> in_conn_;
  std::vector<double*> out_ptr_;
  std::vector<int> out_w_;
  std::vector<ScopeLog> logs_;
  std::vector<std::vector<double>> work_;
  std::vector<LoopSolver> loops_;
  robot::FactorsMemo memo_;
  std::unique_ptr<ScopeLogThread> log_thread_;  // last member: joined before the rest goes
};

}  // namespace blocksim
