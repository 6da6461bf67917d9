#include "tuning/pso/thread_pool.hpp"

#include <algorithm>
#include <utility>

namespace blocksim::pso {

ThreadPool::ThreadPool(unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  workers_.reserve(threads - 1);
  for (unsigned id = 1; id < threads; ++id)
    workers_.emplace_back([this, id](std::stop_token stop) { worker_main(stop, id); });
}

ThreadPool::~ThreadPool() {
  for (auto& w : workers_) w.request_stop();
  // Take the lock so no worker can miss the stop between checking it and going to sleep.
  { std::lock_guard lock(mutex_); }
  wake_.notify_all();
  workers_.clear();  // joins
}

void ThreadPool::drain(unsigned id) {
  for (std::size_t i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) {
    try {
      (*task_)(i, id);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }
}

void ThreadPool::worker_main(std::stop_token stop, unsigned id) {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      if (!wake_.wait(lock, stop, [&] { return generation_ != seen; })) return;  // stop requested
      seen = generation_;
    }
    drain(id);
    std::lock_guard lock(mutex_);
    if (--busy_ == 0) finished_.notify_one();
  }
}

void ThreadPool::parallel_for(std::size_t n, const Task& task) {
  if (n == 0) return;
  {
    std::lock_guard lock(mutex_);
    task_ = &task;
    count_ = n;
    next_.store(0);
    error_ = nullptr;
    busy_ = workers_.size();
    ++generation_;
  }
  wake_.notify_all();
  drain(0);
  std::exception_ptr error;
  {
    // Every worker must check in, even one that woke too late to find work, before task_ may change again.
    std::unique_lock lock(mutex_);
    finished_.wait(lock, [&] { return busy_ == 0; });
    task_ = nullptr;
    error = std::exchange(error_, nullptr);
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace blocksim::pso
