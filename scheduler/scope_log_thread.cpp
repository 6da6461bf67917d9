#include "scheduler/scope_log_thread.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

namespace blocksim {

namespace {
// How often the writer thread makes what it has appended readable in the files (LogWriter::flush) while the
// run goes: often enough that a killed run loses little, rarely enough to cost nothing (a CSV writer also
// writes out every 64 KiB by itself).
constexpr auto kFlushInterval = std::chrono::milliseconds(500);
}  // namespace

ScopeLogThread::ScopeLogThread(std::vector<Scope> scopes, size_t queue_rows)
    : scopes_(std::move(scopes)),
      blocks_(std::clamp<size_t>(queue_rows, 2, kMaxBlocks)),
      rows_per_block_(std::max<size_t>(queue_rows, 2) / blocks_),
      data_(scopes_.size()),
      fill_(scopes_.size()),
      errors_(scopes_.size()),
      unflushed_(scopes_.size(), 0),
      fifo_(scopes_.size() * blocks_),
      written_(scopes_.size(), 0) {
  for (size_t k = 0; k < scopes_.size(); ++k) {
    data_[k] = std::make_unique_for_overwrite<double[]>(blocks_ * rows_per_block_ * scopes_[k].columns);
    fill_[k].next = block_data(k, 0);
  }
  thread_ = std::thread([this] { run(); });
}

ScopeLogThread::~ScopeLogThread() {
  finish();
}

void ScopeLogThread::push(size_t k, std::unique_lock<std::mutex>&) {
  Fill& f = fill_[k];
  fifo_[(fifo_head_ + fifo_size_) % fifo_.size()] = {k, f.submitted % blocks_, f.in_block};
  ++fifo_size_;
  ++f.submitted;
  f.in_block = 0;
}

void ScopeLogThread::hand_over(size_t k) {
  Fill& f = fill_[k];
  std::unique_lock<std::mutex> lock(m_);
  push(k, lock);
  work_.notify_one();
  // The next block is free once the writer has given back the one handed over blocks_ blocks ago. After a
  // writer error the thread drops blocks without writing them, so this wait always ends.
  if (f.submitted - written_[k] >= blocks_) {
    ++waits_;
    freed_.wait(lock, [&] { return f.submitted - written_[k] < blocks_; });
  }
  f.next = block_data(k, f.submitted % blocks_);
}

void ScopeLogThread::finish() {
  if (finished_) return;
  finished_ = true;
  {
    std::unique_lock<std::mutex> lock(m_);
    // Every hand-over waited for the block after it to be free, so there is room for the last ones.
    for (size_t k = 0; k < scopes_.size(); ++k) {
      if (fill_[k].in_block > 0) push(k, lock);
    }
    finishing_ = true;
  }
  work_.notify_one();
  thread_.join();
  // The thread is gone: what it wrote is ours now, and the writers are closed here.
  for (size_t k = 0; k < scopes_.size(); ++k) {
    LogWriter& w = *scopes_[k].writer;
    try {
      if (!w.close() && errors_[k].empty()) errors_[k] = w.error();
    } catch (const std::exception& e) {
      if (errors_[k].empty()) errors_[k] = e.what();
    }
    if (!errors_[k].empty()) failed_.store(true, std::memory_order_release);
  }
}

void ScopeLogThread::run() {
  for (size_t k = 0; k < scopes_.size() && !failed(); ++k) attempt(k, [](LogWriter& w) { return w.prepare(); });
  auto last_flush = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(m_);
  for (;;) {
    if (fifo_size_ == 0) {
      if (finishing_) return;
      work_.wait_for(lock, kFlushInterval, [&] { return fifo_size_ > 0 || finishing_; });
    } else {
      const Handed h = fifo_[fifo_head_];
      fifo_head_ = (fifo_head_ + 1) % fifo_.size();
      --fifo_size_;
      lock.unlock();
      write(h);
      lock.lock();
      ++written_[h.scope];
      freed_.notify_one();
    }
    if (std::chrono::steady_clock::now() - last_flush >= kFlushInterval) {
      lock.unlock();
      flush_written();
      lock.lock();
      last_flush = std::chrono::steady_clock::now();
    }
  }
}

template <class F>
bool ScopeLogThread::attempt(size_t k, F f) {
  LogWriter& w = *scopes_[k].writer;
  std::string why;
  try {
    if (f(w)) return true;
    why = w.error();
  } catch (const std::exception& e) {
    why = e.what();
  }
  std::lock_guard<std::mutex> lock(m_);
  errors_[k] = why.empty() ? "cannot write '" + scopes_[k].path + "'" : why;
  failed_.store(true, std::memory_order_release);
  return false;
}

void ScopeLogThread::write(const Handed& h) {
  if (failed()) return;  // the run is stopping: the file keeps what its writer wrote
  if (attempt(h.scope, [&](LogWriter& w) { return w.append(block_data(h.scope, h.block), h.rows); }))
    unflushed_[h.scope] = 1;
}

void ScopeLogThread::flush_written() {
  for (size_t k = 0; k < scopes_.size() && !failed(); ++k) {
    if (!unflushed_[k]) continue;
    unflushed_[k] = 0;
    attempt(k, [](LogWriter& w) { return w.flush(); });
  }
}

std::string ScopeLogThread::error(size_t k) const {
  std::lock_guard<std::mutex> lock(m_);
  return errors_[k];
}

size_t ScopeLogThread::queued_doubles() const {
  size_t n = 0;
  for (const Scope& s : scopes_) n += blocks_ * rows_per_block_ * s.columns;
  return n;
}

}  // namespace blocksim
