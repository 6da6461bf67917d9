#include "tuning/pso/swarm.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "tuning/pso/checkpoint.hpp"

namespace blocksim::pso {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

Swarm::Swarm(Problem problem, Options options) : problem_(std::move(problem)), options_(std::move(options)) {
  validate(problem_);
  validate(options_);
  init_buffers();
  const std::size_t n = options_.particles;
  state_.x.resize(n * dim_);
  state_.v.resize(n * dim_);
  state_.pbest_value.assign(n, kInf);
  state_.rng.reserve(n);
  // Particle i's stream is the seed's base stream jumped i times (rng.hpp); jumping incrementally is O(n).
  Xoshiro256ss stream = Xoshiro256ss::from_seed(options_.seed);
  for (std::size_t i = 0; i < n; ++i) {
    Xoshiro256ss& rng = state_.rng.emplace_back(stream);
    stream.jump();
    double* x = &state_.x[i * dim_];
    double* v = &state_.v[i * dim_];
    for (std::size_t d = 0; d < dim_; ++d) x[d] = lo_[d] + (hi_[d] - lo_[d]) * rng.uniform();
    for (std::size_t d = 0; d < dim_; ++d) v[d] = vmax_[d] * (2.0 * rng.uniform() - 1.0);
    // uniform() < 1 keeps x below hi, but lo + (hi - lo) * u can still round up to hi: that is inside.
  }
  state_.pbest = state_.x;
  state_.gbest.assign(state_.x.begin(), state_.x.begin() + static_cast<std::ptrdiff_t>(dim_));
  state_.gbest_value = kInf;
  state_.history.reserve(options_.iterations);
}

Swarm::Swarm(Problem problem, Options options, State state)
    : problem_(std::move(problem)), options_(std::move(options)), state_(std::move(state)) {
  validate(problem_);
  validate(options_);
  init_buffers();
  const std::size_t n = options_.particles, nd = n * dim_;
  if (state_.x.size() != nd || state_.v.size() != nd || state_.pbest.size() != nd ||
      state_.pbest_value.size() != n || state_.gbest.size() != dim_ || state_.rng.size() != n ||
      state_.history.size() != state_.iteration)
    throw std::invalid_argument("PSO state does not fit the problem and options");
  state_.history.reserve(options_.iterations);
}

Swarm Swarm::resume(Problem problem, Options options, const std::filesystem::path& checkpoint) {
  State state = load_checkpoint(checkpoint, problem, options);
  return Swarm(std::move(problem), std::move(options), std::move(state));
}

void Swarm::save(const std::filesystem::path& checkpoint) const {
  save_checkpoint(checkpoint, problem_, options_, state_);
}

void Swarm::init_buffers() {
  dim_ = problem_.dimension();
  lo_.resize(dim_);
  hi_.resize(dim_);
  vmax_.resize(dim_);
  for (std::size_t d = 0; d < dim_; ++d) {
    lo_[d] = search_lower(problem_, d);
    hi_[d] = search_upper(problem_, d);
    vmax_[d] = options_.vmax * (hi_[d] - lo_[d]);
  }
  if (options_.variant == Variant::constriction) chi_ = constriction_factor(options_.c1 + options_.c2);
  points_.resize(options_.particles * dim_);
  results_.resize(options_.particles);
}

StopReason Swarm::stop_reason() const {
  if (state_.iteration >= options_.iterations) return StopReason::iterations;
  const std::size_t k = options_.stall_iterations;
  const auto& h = state_.history;
  if (k > 0 && h.size() > k) {
    const double before = h[h.size() - 1 - k].best, now = h.back().best;
    // From a non-finite best (everything failed so far) any success is an improvement, so no stall.
    if (std::isfinite(before) && before - now <= options_.stall_tolerance * std::abs(before))
      return StopReason::stalled;
  }
  return StopReason::running;
}

std::vector<double> Swarm::best_position() const {
  std::vector<double> x(dim_);
  to_user(problem_, state_.gbest, x);
  return x;
}

void Swarm::step(Evaluator& evaluator) {
  if (done()) return;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < options_.particles; ++i)
    to_user(problem_, std::span<const double>(&state_.x[i * dim_], dim_),
            std::span<double>(&points_[i * dim_], dim_));
  evaluator.evaluate_within(problem_, points_, state_.pbest_value, results_);
  apply(results_);
  if (!done()) move();
  state_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  state_.history.back().seconds = state_.seconds;
}

// Personal bests, then the global best, then the record, strictly in particle order.
void Swarm::apply(const std::vector<Evaluation>& results) {
  const std::size_t n = options_.particles;
  last_error_.clear();
  IterationRecord rec;
  rec.swarm_best = kInf;
  rec.worst = -kInf;
  double sum = 0.0;
  std::size_t ok = 0, failed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Evaluation& e = results[i];
    double value = e.value;
    if (e.failed) {
      value = options_.penalty;
      if (failed++ == 0) last_error_ = e.error;
    } else if (e.stopped) {
      // A lower bound above the personal best: the comparison below leaves the particle as it is, which is
      // what its full value would do. It is not a value of this iteration, so the statistics leave it out.
    } else {
      ++ok;
      sum += value;
      rec.swarm_best = std::min(rec.swarm_best, value);
      rec.worst = std::max(rec.worst, value);
    }
    if (value < state_.pbest_value[i]) {
      state_.pbest_value[i] = value;
      std::copy_n(&state_.x[i * dim_], dim_, &state_.pbest[i * dim_]);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (state_.pbest_value[i] < state_.gbest_value) {
      state_.gbest_value = state_.pbest_value[i];
      std::copy_n(&state_.pbest[i * dim_], dim_, state_.gbest.begin());
    }
  }
  ++state_.iteration;
  state_.evaluations += n;
  state_.failures += failed;
  rec.iteration = state_.iteration;
  rec.best = state_.gbest_value;
  if (ok > 0) {
    rec.mean = sum / static_cast<double>(ok);
  } else if (failed < n) {  // every evaluation that did not fail was stopped early
    rec.swarm_best = rec.mean = rec.worst = std::nan("");
  } else {
    rec.swarm_best = rec.mean = rec.worst = options_.penalty;
  }
  rec.evaluations = state_.evaluations;
  rec.failures = state_.failures;
  state_.history.push_back(rec);
}

const double* Swarm::neighbourhood_best(std::size_t i) const {
  if (options_.topology == Topology::global) return state_.gbest.data();
  // Ring of radius 1: the particle itself unless a neighbour is strictly better (left one checked first).
  const std::size_t n = options_.particles;
  std::size_t best = i;
  for (const std::size_t j : {(i + n - 1) % n, (i + 1) % n})
    if (state_.pbest_value[j] < state_.pbest_value[best]) best = j;
  return &state_.pbest[best * dim_];
}

void Swarm::move() {
  // The move after iteration k (1-based) is move k-1 of iterations-1; see inertia_weight().
  const bool constriction = options_.variant == Variant::constriction;
  const double w = constriction ? 1.0 : inertia_weight(options_, state_.iteration - 1);
  const double scale = constriction ? chi_ : 1.0;
  const double c1 = options_.c1, c2 = options_.c2;
  const bool reflect = options_.bounds == BoundHandling::reflect;
  if (options_.variant == Variant::random) {
    for (std::size_t i = 0; i < options_.particles; ++i) {
      for (std::size_t d = 0; d < dim_; ++d)
        state_.x[i * dim_ + d] = lo_[d] + state_.rng[i].uniform() * (hi_[d] - lo_[d]);
    }
    return;
  }
  for (std::size_t i = 0; i < options_.particles; ++i) {
    Xoshiro256ss& rng = state_.rng[i];
    double* x = &state_.x[i * dim_];
    double* v = &state_.v[i * dim_];
    const double* p = &state_.pbest[i * dim_];
    const double* l = neighbourhood_best(i);
    for (std::size_t d = 0; d < dim_; ++d) {
      const double r1 = rng.uniform();
      const double r2 = rng.uniform();
      double vel = scale * (w * v[d] + c1 * r1 * (p[d] - x[d]) + c2 * r2 * (l[d] - x[d]));
      vel = std::clamp(vel, -vmax_[d], vmax_[d]);
      double y = x[d] + vel;
      if (y < lo_[d] || y > hi_[d]) {
        if (reflect) {
          y = y < lo_[d] ? lo_[d] + (lo_[d] - y) : hi_[d] - (y - hi_[d]);
          vel = -vel;
          // One mirror is enough while vmax <= 1 (a step is shorter than the range); beyond that, or after
          // rounding, fall back to the bound.
          y = std::clamp(y, lo_[d], hi_[d]);
        } else {
          y = std::clamp(y, lo_[d], hi_[d]);
          vel = 0.0;
        }
      }
      x[d] = y;
      v[d] = vel;
    }
  }
}

}  // namespace blocksim::pso
