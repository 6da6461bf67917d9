#pragma once
// A small fork-join pool: parallel_for(n, fn) runs fn(index, worker) for every index in [0, n) and returns
// when all have finished. The calling thread works too (as worker 0), so a pool of size 1 starts no thread at
// all. Indices are handed out dynamically (an atomic counter), because objective run times vary a lot (a
// diverging simulation stops early); callers that need determinism must make results depend on the index,
// never on the worker or the order of completion.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace blocksim::pso {

class ThreadPool {
 public:
  using Task = std::function<void(std::size_t index, unsigned worker)>;

  // threads == 0 means std::thread::hardware_concurrency() (at least 1).
  explicit ThreadPool(unsigned threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // Number of threads that run tasks, the caller included; worker ids are 0 .. size()-1.
  unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }

  // Not reentrant: one parallel_for at a time per pool. If tasks throw, every index still runs and the first
  // exception is rethrown here.
  void parallel_for(std::size_t n, const Task& task);

 private:
  void worker_main(std::stop_token stop, unsigned id);
  void drain(unsigned id);

  std::mutex mutex_;
  std::condition_variable_any wake_;
  std::condition_variable_any finished_;
  std::uint64_t generation_ = 0;  // bumped for every parallel_for; workers run once per generation
  std::size_t busy_ = 0;          // workers that have not finished the current generation
  const Task* task_ = nullptr;
  std::size_t count_ = 0;
  std::atomic<std::size_t> next_{0};
  std::exception_ptr error_;
  std::vector<std::jthread> workers_;  // last member: threads stop and join before the rest is destroyed
};

}  // namespace blocksim::pso
