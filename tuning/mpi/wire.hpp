#pragma once
// The messages between rank 0 and the other ranks, as bytes. Numbers travel as their bytes (the ranks of a
// job run the same binary on the same architecture), so a value comes back bit for bit as it was computed.
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "tuning/evaluator.hpp"

namespace blocksim::mpi::wire {

// MPI tags, one per kind of message.
enum Tag : int {
  ready = 1,   // other rank -> 0 once set up: u32 threads, u8 ok, string error
  work,        // 0 -> other: u64 index, f64 bound, u64 n, n x f64 values
  result,      // other -> 0: u64 index, PointResult
  ping,        // 0 -> other: are you there (answered by the rank's main thread, even mid-evaluation)
  pong,        // other -> 0
  effort_ask,  // 0 -> other: send your Effort
  effort,      // other -> 0: i64 evaluations, i64 stopped, f64 simulated_s, f64 full_s
  stop,        // 0 -> other: the job is over
};

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof v);
  }
  void put(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void put(std::span<const double> v) {
    put<std::uint64_t>(v.size());
    const auto* p = reinterpret_cast<const char*>(v.data());
    bytes_.insert(bytes_.end(), p, p + v.size_bytes());
  }
  const std::vector<char>& bytes() const { return bytes_; }
  void clear() { bytes_.clear(); }

 private:
  std::vector<char> bytes_;
};

class Reader {
 public:
  explicit Reader(std::span<const char> bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, take(sizeof v), sizeof v);
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    const char* p = take(n);
    return std::string(p, n);
  }
  std::vector<double> get_doubles() {
    const auto n = get<std::uint64_t>();
    std::vector<double> v(n);
    std::memcpy(v.data(), take(n * sizeof(double)), n * sizeof(double));
    return v;
  }

 private:
  const char* take(std::size_t n) {
    if (n > bytes_.size() - at_) throw std::runtime_error("MPI message shorter than its contents");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  std::span<const char> bytes_;
  std::size_t at_ = 0;
};

void put(Writer& w, const tuning::PointResult& r);
tuning::PointResult get_result(Reader& r);

}  // namespace blocksim::mpi::wire
