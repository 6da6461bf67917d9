#include "scheduler/scope_log_thread.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <exception>
#include <new>
#include <vector>

#include <sys/mman.h>

namespace blocksim {

namespace {
// How often the writer thread makes what it has appended readable in the files (LogWriter::flush) while the
// run goes: often enough that a killed run loses little, rarely enough to cost nothing (a CSV writer also
// writes out every 64 KiB by itself).
constexpr auto kFlushInterval = std::chrono::milliseconds(500);

constexpr size_t kHugePage = size_t{2} << 20;

// Where each scope's blocks start in the ring, in doubles; the last entry is the ring's size.
std::vector<size_t> ring_offsets(const std::vector<ScopeLogThread::Scope>& scopes, size_t rows_per_scope) {
  std::vector<size_t> at(scopes.size() + 1, 0);
  for (size_t k = 0; k < scopes.size(); ++k) at[k + 1] = at[k] + rows_per_scope * scopes[k].columns;
  return at;
}
}  // namespace

ScopeLogThread::Ring::Ring(size_t doubles) {
  const size_t bytes = std::max<size_t>(doubles, 1) * sizeof(double);
  if (bytes >= kHugePage) {
    // A whole number of huge pages on a huge-page boundary: map one page more, unmap what sticks out.
    const size_t want = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = ::mmap(nullptr, want + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p != MAP_FAILED) {
      char* base = static_cast<char*>(p);
      const uintptr_t at = reinterpret_cast<uintptr_t>(base);
      char* aligned = base + ((kHugePage - at % kHugePage) % kHugePage);
      if (aligned > base) ::munmap(base, static_cast<size_t>(aligned - base));
      if (char* end = aligned + want; end < base + want + kHugePage)
        ::munmap(end, static_cast<size_t>(base + want + kHugePage - end));
#ifdef MADV_HUGEPAGE
      ::madvise(aligned, want, MADV_HUGEPAGE);  // a hint: without it (or refused) the pages are 4 KiB ones
#endif
      map_ = aligned;
      map_bytes_ = want;
      data_ = reinterpret_cast<double*>(aligned);
      return;
    }
  }
  data_ = static_cast<double*>(::operator new(bytes));
}

ScopeLogThread::Ring::~Ring() {
  if (map_)
    ::munmap(map_, map_bytes_);
  else
    ::operator delete(data_);
}

ScopeLogThread::ScopeLogThread(std::vector<Scope> scopes, size_t queue_rows)
    : scopes_(std::move(scopes)),
      blocks_(std::clamp<size_t>(queue_rows, 2, kMaxBlocks)),
      rows_per_block_(std::max<size_t>(queue_rows, 2) / blocks_),
      offset_(ring_offsets(scopes_, blocks_ * rows_per_block_)),
      ring_(offset_.back()),
      fill_(scopes_.size()),
      errors_(scopes_.size()),
      unflushed_(scopes_.size(), 0),
      fifo_(scopes_.size() * blocks_),
      written_(scopes_.size(), 0) {
  for (size_t k = 0; k < scopes_.size(); ++k) fill_[k].next = block_data(k, 0);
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
