#include "analysis/fft.hpp"

#include <fftw3.h>

#include <limits>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace blocksim::analysis {

namespace {

// FFTW's planner (and plan destruction) touch its global state; fftw_execute_dft_r2c on an existing plan
// does not.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

struct RealFft::Plan {
  fftw_plan plan = nullptr;
  ~Plan() {
    const std::lock_guard lock(planner_mutex());
    fftw_destroy_plan(plan);
  }
};

std::size_t next_pow2(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

RealFft::RealFft(std::size_t n) { reset(n); }
RealFft::~RealFft() = default;
RealFft::RealFft(RealFft&&) noexcept = default;
RealFft& RealFft::operator=(RealFft&&) noexcept = default;

void RealFft::reset(std::size_t n) {
  if (n == n_) return;
  plan_.reset();
  n_ = n;
  if (n == 0) return;
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::invalid_argument("RealFft: more values than FFTW transforms");
  // FFTW_ESTIMATE plans without trial transforms, reading the arrays only for where they are: two distinct
  // ones make an out-of-place plan, as forward() runs it. FFTW_UNALIGNED lets forward() take any caller's
  // arrays, not only ones aligned as these.
  std::vector<double> in(n);
  std::vector<std::complex<double>> out(n / 2 + 1);
  auto plan = std::make_unique<Plan>();
  const std::lock_guard lock(planner_mutex());
  plan->plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), in.data(), reinterpret_cast<fftw_complex*>(out.data()),
                                    FFTW_ESTIMATE | FFTW_UNALIGNED);
  if (plan->plan == nullptr) throw std::runtime_error("FFTW could not plan a transform of this size");
  plan_ = std::move(plan);
}

void RealFft::forward(std::span<const double> x, std::span<std::complex<double>> X) const {
  if (x.size() != n_ || X.size() != n_ / 2 + 1 || n_ == 0)
    throw std::invalid_argument("RealFft::forward: data sizes differ from the plan's");
  // FFTW's r2c never writes its input; std::complex<double> is layout-compatible with fftw_complex.
  fftw_execute_dft_r2c(plan_->plan, const_cast<double*>(x.data()), reinterpret_cast<fftw_complex*>(X.data()));
}

}  // namespace blocksim::analysis
