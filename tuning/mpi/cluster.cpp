// The ranks of an MPI job as a tuning::Cluster. Rank 0 hands out one point per free worker thread of another
// rank and a new one as each result comes back, while its own threads claim points from the same counter, so
// a slow rank (long runs, no early stop) holds no one up. Only the main thread of a rank calls MPI
// (MPI_THREAD_FUNNELED): it polls for messages between short sleeps while helper threads evaluate, which
// keeps it free to answer "are you there" even in the middle of a long run.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <exception>
#include <iostream>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "tuning/mpi/launch.hpp"
#include "tuning/mpi/wire.hpp"

namespace blocksim::mpi {

namespace {

using Clock = std::chrono::steady_clock;

// A rank with work out that has said nothing for kQuiet is asked whether it is there; it is lost when the
// question goes unanswered for kPingTimeout. After a stop signal the question goes to every rank at once with
// kUrgentTimeout: under mpirun, the death of a rank is what brings that signal (about 1 s later), and the
// SIGKILL of the whole job follows it by about 1 s more.
constexpr auto kQuiet = std::chrono::seconds(5);
constexpr auto kPingTimeout = std::chrono::seconds(10);
constexpr auto kUrgentTimeout = std::chrono::milliseconds(400);
// Every rank reads the same spec and builds the same evaluator at the same time as rank 0, which takes
// milliseconds; one that has not reported after this long (a file system that hangs) is given up.
constexpr auto kSetupTimeout = std::chrono::seconds(120);

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct Message {
  int source = 0, tag = 0;
  std::vector<char> bytes;
};

// The next message from `source` (or anyone), if one has arrived.
std::optional<Message> poll(int source = MPI_ANY_SOURCE) {
  int flag = 0;
  MPI_Status st;
  if (MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st) != MPI_SUCCESS || !flag)
    return std::nullopt;
  int count = 0;
  MPI_Get_count(&st, MPI_BYTE, &count);
  Message m{st.MPI_SOURCE, st.MPI_TAG, std::vector<char>(static_cast<std::size_t>(count))};
  if (MPI_Recv(m.bytes.data(), count, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE) != MPI_SUCCESS)
    return std::nullopt;
  return m;
}

bool send(int dest, int tag, const wire::Writer& w = {}) {
  return MPI_Send(w.bytes().data(), static_cast<int>(w.bytes().size()), MPI_BYTE, dest, tag,
                  MPI_COMM_WORLD) == MPI_SUCCESS;
}

// Sleeps between polls that found nothing: 20 us, doubling up to a cap (250 us unless told). A result then
// waits 0.1 ms on average for its next point (under 1 % of a 20 ms run), and a poll (a few us) takes about 1
// % of a core from the threads that evaluate.
class Backoff {
 public:
  void idle(int cap_us = 250) {
    std::this_thread::sleep_for(std::chrono::microseconds(std::min(us_, cap_us)));
    us_ = std::min(us_ * 2, cap_us);
  }
  void reset() { us_ = 20; }

 private:
  int us_ = 20;
};

struct Peer {
  bool ready = false, lost = false;
  unsigned threads = 0;
  std::size_t outstanding = 0;  // points handed over, result not yet back
  Clock::time_point last_heard = Clock::now();
  std::optional<Clock::time_point> pinged;
  Clock::duration ping_limit = kPingTimeout;
};

class MpiCluster final : public tuning::Cluster {
 public:
  MpiCluster() {
#if defined(__SANITIZE_ADDRESS__)
    ::setenv("OMPI_MCA_mca_base_component_disable_dlclose", "1", 0);  // see __lsan_default_suppressions
#endif
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    if (provided < MPI_THREAD_FUNNELED) {
      MPI_Finalize();
      throw std::runtime_error("this MPI library cannot run threads beside MPI (MPI_THREAD_FUNNELED)");
    }
    // A failing send or receive returns an error code (handled: the rank is lost) instead of aborting the
    // job.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    peers_.resize(static_cast<std::size_t>(size_));
    MPI_Comm node;  // the ranks that share this node's memory, hence its cores
    int local = 1;
    if (MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node) == MPI_SUCCESS) {
      MPI_Comm_size(node, &local);
      MPI_Comm_free(&node);
    }
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    default_threads_ =
        std::min(std::max(1u, cores / static_cast<unsigned>(std::max(local, 1))), affinity_cores());
  }

  ~MpiCluster() override {
    if (rank_ == 0)
      for (int r = 1; r < size_; ++r)
        if (!peers_[r].lost) send(r, wire::stop);
    // With a rank lost, MPI_Finalize would wait for it forever; the launcher ends the job instead.
    if (!lost_) MPI_Finalize();
  }

  unsigned default_threads() const override {
    return default_threads_;
  }
  int rank() const override {
    return rank_;
  }
  int size() const override {
    return size_;
  }

  void set_loss_note(std::string note) override {
    note_ = std::move(note);
  }
  void watch(const std::atomic<bool>* stop) override {
    stop_ = stop;
  }

  unsigned threads(const tuning::Evaluator& local) override {
    unsigned n = local.threads();
    for (int r = 1; r < size_; ++r)
      if (peers_[r].ready) n += peers_[r].threads;
    return n;
  }

  void evaluate(tuning::Evaluator& local, const tuning::PointMap& map, std::size_t dim,
                std::span<const double> values, std::span<const double> bounds,
                std::span<tuning::PointResult> out) override;
  tuning::Evaluator::Effort remote_effort() override;
  void check_ranks() override;
  void serve(tuning::Evaluator* local, const tuning::PointMap& map, const std::string& setup_error) override;

 private:
  struct Batch;
  void handle(const Message& m, Batch* batch);
  void check_liveness();
  // Handles every message that has arrived, checks the other ranks are alive, and backs off when nothing did.
  void drain(Backoff& backoff);
  void await_ready();
  void ping(int r, Clock::duration limit);
  [[noreturn]] void lose(int r, const std::string& why);

  int rank_ = 0, size_ = 1;
  unsigned default_threads_ = 1;
  std::vector<Peer> peers_;  // by rank; [0] unused
  std::string note_;
  const std::atomic<bool>* stop_ = nullptr;
  bool stop_seen_ = false, lost_ = false, all_ready_ = false;
  std::vector<tuning::Evaluator::Effort> efforts_;
  std::size_t efforts_in_ = 0;
};

struct MpiCluster::Batch {
  std::span<tuning::PointResult> out;
  std::size_t pending = 0;  // points out on other ranks
  std::atomic<std::size_t>* next = nullptr;
};

void MpiCluster::ping(int r, Clock::duration limit) {
  Peer& p = peers_[r];
  if (p.pinged) return;
  p.pinged = Clock::now();
  p.ping_limit = limit;
  if (!send(r, wire::ping)) lose(r, "could not be reached (a message to it failed)");
}

void MpiCluster::lose(int r, const std::string& why) {
  peers_[r].lost = true;
  lost_ = true;
  std::string msg =
      "rank " + std::to_string(r) + " of " + std::to_string(size_) + " " + why + ": the job cannot go on";
  std::cerr << "error: " << msg << "\n";
  if (!note_.empty()) std::cerr << "note: " << note_ << "\n";
  std::cerr.flush();
  throw tuning::ClusterError(msg, true);
}

void MpiCluster::handle(const Message& m, Batch* batch) {
  if (m.source <= 0 || m.source >= size_) return;
  Peer& p = peers_[m.source];
  p.last_heard = Clock::now();
  p.pinged.reset();
  wire::Reader in(m.bytes);
  switch (m.tag) {
    case wire::ready: {
      p.threads = in.get<std::uint32_t>();
      const bool ok = in.get<std::uint8_t>() != 0;
      const std::string error = in.get_string();
      if (!ok) {
        lost_ = true;  // it is waiting to be told to stop, but the job ends here
        p.lost = true;
        send(m.source, wire::stop);
        throw tuning::ClusterError("rank " + std::to_string(m.source) + " could not set up: " + error, false);
      }
      p.ready = p.threads > 0;
      break;
    }
    case wire::result: {
      const auto index = in.get<std::uint64_t>();
      tuning::PointResult r = wire::get_result(in);
      if (batch && index < batch->out.size() && p.outstanding > 0) {
        batch->out[index] = std::move(r);
        --p.outstanding;
        --batch->pending;
      }
      break;
    }
    case wire::effort: {
      tuning::Evaluator::Effort e;
      e.evaluations = in.get<long long>();
      e.stopped = in.get<long long>();
      e.simulated_s = in.get<double>();
      e.full_s = in.get<double>();
      if (static_cast<std::size_t>(m.source) < efforts_.size()) {
        efforts_[m.source] = e;
        ++efforts_in_;
      }
      break;
    }
    default:  // pong: hearing from it was the point
      break;
  }
}

void MpiCluster::check_liveness() {
  if (stop_ && !stop_seen_ && stop_->load()) {
    stop_seen_ = true;
    for (int r = 1; r < size_; ++r)
      if (peers_[r].ready && !peers_[r].lost) ping(r, kUrgentTimeout);
  }
  const auto now = Clock::now();
  for (int r = 1; r < size_; ++r) {
    Peer& p = peers_[r];
    if (!p.ready || p.lost) continue;
    if (!p.pinged && p.outstanding > 0 && now - p.last_heard > kQuiet) ping(r, kPingTimeout);
    if (p.pinged && now - *p.pinged > p.ping_limit)
      lose(r, "stopped answering (no reply in " +
                  std::to_string(static_cast<int>(seconds_since(*p.pinged) * 1000 + 0.5)) +
                  " ms: killed, or its node failed)");
  }
}

// Waits for every rank to have set up, so that each takes part from the first batch on and a rank that
// could not read the spec is reported before any work is done.
void MpiCluster::await_ready() {
  const auto start = Clock::now();
  std::optional<Clock::time_point> stopped_at;  // a stop signal came: a rank lost while setting up?
  Backoff backoff;
  for (;;) {
    int waiting = 0;
    for (int r = size_ - 1; r >= 1; --r)
      if (!peers_[r].ready && !peers_[r].lost) waiting = r;
    if (waiting == 0) break;
    bool heard = false;
    while (auto m = poll()) {
      heard = true;
      handle(*m, nullptr);
    }
    if (heard) continue;
    if (stop_ && stop_->load() && !stopped_at) stopped_at = Clock::now();
    if ((stopped_at && Clock::now() - *stopped_at > kUrgentTimeout) || Clock::now() - start > kSetupTimeout)
      lose(waiting, "did not report after setting up (" +
                        std::to_string(static_cast<int>(seconds_since(start) + 0.5)) + " s)");
    backoff.idle();
  }
  all_ready_ = true;
}

void MpiCluster::evaluate(tuning::Evaluator& local, const tuning::PointMap& map, std::size_t dim,
                          std::span<const double> values, std::span<const double> bounds,
                          std::span<tuning::PointResult> out) {
  if (!all_ready_) await_ready();
  const std::size_t n = out.size();
  const auto bound_of = [&](std::size_t i) {
    return i < bounds.size() ? bounds[i] : std::numeric_limits<double>::infinity();
  };
  std::atomic<std::size_t> next{0};
  std::atomic<bool> local_done{false};
  std::exception_ptr local_error;
  // Rank 0's own threads claim points from `next` like the other ranks do (through this thread).
  std::thread helper([&] {
    try {
      local.on_every_worker([&](unsigned worker) {
        for (std::size_t i; (i = next.fetch_add(1)) < n;)
          out[i] = local.evaluate_on(worker, map(values.subspan(i * dim, dim)), bound_of(i));
      });
    } catch (...) {
      local_error = std::current_exception();
    }
    local_done.store(true);
  });
  struct Join {  // on every way out, a lost rank included: no more claims, then wait for the running ones
    std::thread& t;
    std::atomic<std::size_t>& next;
    std::size_t n;
    ~Join() {
      next.store(n);
      t.join();
    }
  } join{helper, next, n};

  // While many points are left, each thread of another rank gets a second one to start as soon as its first
  // is done: it then never waits for this thread, which can poll ten times less often, sparing the core it
  // shares with this rank's own evaluations. Near the end of the batch, one point per thread, so that no
  // point waits behind another while a thread elsewhere is free.
  std::size_t slots = local.threads();
  for (int r = 1; r < size_; ++r)
    if (peers_[r].ready && !peers_[r].lost) slots += peers_[r].threads;
  Batch batch{out, 0, &next};
  Backoff backoff;
  for (;;) {
    const std::size_t claimed = std::min(next.load(), n);
    const std::size_t depth = n - claimed >= 2 * slots ? 2 : 1;
    for (int r = 1; r < size_; ++r) {
      Peer& p = peers_[r];
      while (p.ready && !p.lost && p.outstanding < p.threads * depth) {
        const std::size_t i = next.fetch_add(1);
        if (i >= n) break;
        wire::Writer w;
        w.put<std::uint64_t>(i);
        w.put(bound_of(i));
        w.put(values.subspan(i * dim, dim));
        if (!send(r, wire::work, w)) lose(r, "could not be sent its work");
        ++p.outstanding;
        ++batch.pending;
      }
    }
    bool heard = false;
    while (auto m = poll()) {
      heard = true;
      handle(*m, &batch);
    }
    if (local_done.load() && batch.pending == 0) break;
    check_liveness();
    if (heard)
      backoff.reset();
    else
      backoff.idle(depth == 2 ? 2500 : 250);
  }
  if (local_error) std::rethrow_exception(local_error);
}

void MpiCluster::drain(Backoff& backoff) {
  bool heard = false;
  while (auto m = poll()) {
    heard = true;
    handle(*m, nullptr);
  }
  check_liveness();
  if (heard)
    backoff.reset();
  else
    backoff.idle();
}

void MpiCluster::check_ranks() {
  if (stop_ && stop_->load()) stop_seen_ = true;
  for (int r = 1; r < size_; ++r)
    if (peers_[r].ready && !peers_[r].lost) ping(r, kUrgentTimeout);
  Backoff backoff;
  for (;;) {
    bool waiting = false;
    for (int r = 1; r < size_; ++r) waiting = waiting || (peers_[r].pinged && !peers_[r].lost);
    if (!waiting) return;
    drain(backoff);
  }
}

tuning::Evaluator::Effort MpiCluster::remote_effort() {
  efforts_.assign(static_cast<std::size_t>(size_), {});
  efforts_in_ = 0;
  std::size_t asked = 0;
  for (int r = 1; r < size_; ++r) {
    if (!peers_[r].ready || peers_[r].lost) continue;
    if (!send(r, wire::effort_ask)) lose(r, "could not be asked for its counts");
    ping(r, kPingTimeout);  // the reply also answers this
    ++asked;
  }
  Backoff backoff;
  while (efforts_in_ < asked) {
    drain(backoff);
  }
  tuning::Evaluator::Effort total;
  for (const auto& e : efforts_) total = total + e;
  return total;
}

void MpiCluster::serve(tuning::Evaluator* local, const tuning::PointMap& map, const std::string& setup_error) {
  {
    wire::Writer w;
    w.put<std::uint32_t>(local ? local->threads() : 0);
    w.put<std::uint8_t>(local ? 1 : 0);
    w.put(setup_error);
    if (!send(0, wire::ready, w)) return;
  }
  struct Item {
    std::uint64_t index = 0;
    double bound = 0;
    std::vector<double> values;
  };
  std::mutex mutex;
  std::condition_variable wake, done_cv;
  std::deque<Item> queue;
  std::deque<std::pair<std::uint64_t, tuning::PointResult>> finished;
  bool closed = false;
  std::thread helper;
  if (local)
    helper = std::thread([&] {
      local->on_every_worker([&](unsigned worker) {
        for (;;) {
          Item it;
          {
            std::unique_lock lock(mutex);
            wake.wait(lock, [&] { return closed || !queue.empty(); });
            if (closed) return;
            it = std::move(queue.front());
            queue.pop_front();
          }
          tuning::PointResult r = local->evaluate_on(worker, map(it.values), it.bound);
          {
            const std::lock_guard lock(mutex);
            finished.emplace_back(it.index, std::move(r));
          }
          done_cv.notify_one();
        }
      });
    });
  struct Close {  // on every way out: wake the workers, let them finish their point, join
    std::mutex& mutex;
    std::condition_variable& wake;
    bool& closed;
    std::thread& helper;
    ~Close() {
      {
        const std::lock_guard lock(mutex);
        closed = true;
      }
      wake.notify_all();
      if (helper.joinable()) helper.join();
    }
  } close{mutex, wake, closed, helper};

  // While every thread has a point, rank 0 sends nothing new but a ping: this thread then sleeps until a
  // result is ready (sent at once), looking for messages every 20 ms, instead of polling beside the
  // evaluations.
  std::size_t busy = 0;  // points received, result not yet sent
  const std::size_t threads = local ? local->threads() : 0;
  Backoff backoff;
  for (;;) {
    bool heard = false;
    while (auto m = poll(0)) {
      heard = true;
      wire::Reader in(m->bytes);
      switch (m->tag) {
        case wire::work: {
          ++busy;
          Item it;
          it.index = in.get<std::uint64_t>();
          it.bound = in.get<double>();
          it.values = in.get_doubles();
          if (!local) break;
          {
            const std::lock_guard lock(mutex);
            queue.push_back(std::move(it));
          }
          wake.notify_one();
          break;
        }
        case wire::ping:
          send(0, wire::pong);
          break;
        case wire::effort_ask: {
          const tuning::Evaluator::Effort e = local ? local->effort() : tuning::Evaluator::Effort{};
          wire::Writer w;
          w.put(e.evaluations);
          w.put(e.stopped);
          w.put(e.simulated_s);
          w.put(e.full_s);
          send(0, wire::effort, w);
          break;
        }
        case wire::stop:
          return;
        default:
          break;
      }
    }
    std::deque<std::pair<std::uint64_t, tuning::PointResult>> done;
    {
      const std::lock_guard lock(mutex);
      done.swap(finished);
    }
    for (const auto& [index, r] : done) {
      wire::Writer w;
      w.put(index);
      wire::put(w, r);
      if (!send(0, wire::result, w)) return;
      --busy;
      heard = true;
    }
    if (heard) {
      backoff.reset();
    } else if (threads > 0 && busy >= threads) {
      std::unique_lock lock(mutex);
      done_cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return !finished.empty(); });
    } else {
      backoff.idle();
    }
  }
}

}  // namespace

// Under AddressSanitizer (make check-sanitize) LeakSanitizer would report what Open MPI keeps until the
// process ends (its components, hwloc's topology, PMIx): not ours to free, so not reported. MPI_Init is told
// not to unload its components at the end, so that their frames can be named here; matching a library needs
// whole stacks (ASAN_OPTIONS=fast_unwind_on_malloc=0, as tests/mpi sets it), since Open MPI has no frame
// pointers.
#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libmpi.so\nleak:libopen-pal.so\nleak:libopen-rte.so\nleak:libpmix.so\nleak:libhwloc.so\n"
         "leak:libevent\nleak:mca_\n";
}
#endif

bool built_with_mpi() {
  return true;
}

void hand_over_if_launched(char** /*argv*/) {}  // this is the program with MPI

std::unique_ptr<tuning::Cluster> join_if_launched() {
  if (launched_size() == 0) return nullptr;
  return std::make_unique<MpiCluster>();
}

}  // namespace blocksim::mpi
