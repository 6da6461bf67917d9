#pragma once
// The scope rows of one streamed run (`blocksim run`) on their way to their files, written on a thread of
// their own so that turning numbers into text does not cost the simulation thread (README, "Scopes").
//
// Each streamed scope has a ring of preallocated blocks of rows. The simulation thread copies a row's doubles
// (t and the values) into the block it is filling; a full block goes to the one writer thread of the run,
// which hands it to the scope's LogWriter (the bytes) and gives it back. The writer thread starts by preparing
// every writer (LogWriter::prepare: HDF5 creates its files there), while the simulation runs. The simulation
// waits only when the scope's every block is full. Its memory is fixed when the run starts: at most
// `queue_rows` rows per scope (RunOptions::log_queue_rows), whatever the run's length; nothing is allocated
// per row or per block.
//
// An error of a writer (a full disk) stops taking rows: failed() turns true and the run stops at its next row
// (Engine::log_row); the blocks still queued are dropped, the file keeps what its writer wrote.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "scheduler/log_writer.hpp"

namespace blocksim {

class ScopeLogThread {
 public:
  struct Scope {
    std::string name;                   // the scope block's, for messages
    std::string path;                   // the file its writer has open
    size_t columns = 0;                 // t and the values
    std::unique_ptr<LogWriter> writer;  // opened already
  };
  static constexpr size_t kMaxBlocks = 8;  // per scope: fewer blocks are larger ones, fewer hand-overs

  // Starts the writer thread. queue_rows >= 2.
  ScopeLogThread(std::vector<Scope> scopes, size_t queue_rows);
  ~ScopeLogThread();  // finish() if it was not called
  ScopeLogThread(const ScopeLogThread&) = delete;
  ScopeLogThread& operator=(const ScopeLogThread&) = delete;

  // --- the simulation thread ---
  // Where scope k's next row goes (columns doubles); commit_row makes it part of the log, waiting for a free
  // block when this one is full. No allocation, and a lock only once per block.
  double* row(size_t k) { return fill_[k].next; }
  void commit_row(size_t k) {
    Fill& f = fill_[k];
    f.last = f.next;
    f.next += scopes_[k].columns;
    ++f.rows;
    if (++f.in_block == rows_per_block_) hand_over(k);
  }
  bool failed() const { return failed_.load(std::memory_order_acquire); }

  // Hands over the blocks being filled, waits until the writer thread has written everything, closes every
  // writer and joins the thread. Idempotent; never throws.
  void finish();

  // --- after finish() ---
  size_t scopes() const { return scopes_.size(); }
  const Scope& scope(size_t k) const { return scopes_[k]; }
  size_t rows(size_t k) const { return fill_[k].rows; }  // rows recorded (all in the file unless an error)
  const double* last_row(size_t k) const { return fill_[k].last; }  // t, values; null before the first row
  std::string error(size_t k) const;                                // "" if scope k's writer never failed
  long long waits() const { return waits_; }  // times the simulation waited for a free block

  // The preallocated memory, for checks that it is bounded by the setting: blocks per scope, rows per block.
  size_t blocks_per_scope() const { return blocks_; }
  size_t rows_per_block() const { return rows_per_block_; }
  size_t queued_doubles() const;  // doubles held by every block of every scope

 private:
  struct Fill {                    // the simulation thread's own
    double* next = nullptr;        // where the next row goes
    const double* last = nullptr;  // the last committed row
    size_t in_block = 0, rows = 0;
    size_t submitted = 0;  // blocks handed over (block `submitted % blocks_` is the one being filled)
  };
  struct Handed {  // one full block in the writer thread's first-in-first-out list
    size_t scope = 0, block = 0, rows = 0;
  };

  void hand_over(size_t k);                            // the block being filled, then waits for the next one
  void push(size_t k, std::unique_lock<std::mutex>&);  // into the list, under the lock
  void run();                                          // the writer thread
  // Runs f(scope k's writer); when it returns false or throws, keeps the writer's error and fails the run.
  template <class F>
  bool attempt(size_t k, F f);
  void write(const Handed& h);
  void flush_written();
  double* block_data(size_t k, size_t b) {
    return ring_.data() + offset_[k] + b * rows_per_block_ * scopes_[k].columns;
  }

  // The blocks of every scope in one piece of memory, left uninitialised (every row is written before it is
  // read), so that a run pays for the pages it touches only. A large one is mapped in 2 MiB pages where the
  // kernel allows it (transparent huge pages on madvise): the simulation thread, which touches every page
  // first, takes a few page faults rather than one per 4 KiB (the 16384-row default of the six-joint ISMC:
  // 3.5 MB, ~870 faults of ~6 us each on a 2-core VM, 5 ms of a 0.1 s run; README "Scopes").
  class Ring {
   public:
    explicit Ring(size_t doubles);
    ~Ring();
    Ring(const Ring&) = delete;
    Ring& operator=(const Ring&) = delete;
    double* data() { return data_; }

   private:
    double* data_ = nullptr;
    void* map_ = nullptr;  // the mapping, when mapped
    size_t map_bytes_ = 0;
  };

  std::vector<Scope> scopes_;
  size_t blocks_ = 0, rows_per_block_ = 0;
  std::vector<size_t> offset_;  // per scope: where its blocks_ blocks of rows_per_block_ rows start in ring_
  Ring ring_;
  std::vector<Fill> fill_;
  std::vector<std::string> errors_;  // per scope, set under m_
  std::vector<char> unflushed_;      // per scope: rows appended since its last flush (the writer thread's)

  mutable std::mutex m_;
  std::condition_variable work_, freed_;
  std::vector<Handed> fifo_;  // a ring of every block of every scope: never more can be handed over
  size_t fifo_head_ = 0, fifo_size_ = 0;
  std::vector<size_t> written_;  // per scope, blocks the writer thread has given back
  bool finishing_ = false;
  std::atomic<bool> failed_{false};
  long long waits_ = 0;
  bool finished_ = false;
  std::thread thread_;
};

}  // namespace blocksim
