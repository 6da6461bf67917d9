// Quality of the PSO variants at the paper's budget (20 particles x 100 iterations) on the 10-D test
// functions: median, min and max of the best value over a set of seeds. Built with pagmo2 (Debian
// libpagmo-dev), it also runs pagmo's PSO on the same functions, bounds, budget and number of seeds, side by
// side. Then Google Benchmark timings of the swarm itself (cheap objective, so this is the optimiser's
// overhead).
//
//   pso_quality_bench [--seeds N] [--dim D] [--particles P] [--iterations I] [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "tuning/pso/run.hpp"
#include "tuning/pso/test_functions.hpp"

#ifdef BLOCKSIM_HAVE_PAGMO
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#endif

namespace pso = blocksim::pso;

namespace {

struct Budget {
  int seeds = 10;
  std::size_t dim = 10;
  std::size_t particles = 20;
  std::size_t iterations = 100;
};

struct Summary {
  double median, min, max;
  std::size_t evaluations;  // per run
};

Summary summarise(std::vector<double> best, std::size_t evaluations) {
  std::sort(best.begin(), best.end());
  const std::size_t n = best.size();
  const double median = n % 2 ? best[n / 2] : 0.5 * (best[n / 2 - 1] + best[n / 2]);
  return {median, best.front(), best.back(), evaluations};
}

struct OurVariant {
  const char* name;
  pso::Options options;
};

std::vector<OurVariant> our_variants(const Budget& b) {
  auto make = [&](pso::Variant v, pso::Topology t) {
    pso::Options o = pso::Options::defaults(v);
    o.topology = t;
    o.particles = b.particles;
    o.iterations = b.iterations;
    return o;
  };
  std::vector<OurVariant> out;
  out.push_back({"inertia w0.9-0.4 global", make(pso::Variant::inertia, pso::Topology::global)});
  out.push_back({"inertia w0.9-0.4 ring", make(pso::Variant::inertia, pso::Topology::ring)});
  pso::Options w05 = make(pso::Variant::inertia, pso::Topology::global);
  w05.w_start = w05.w_end = 0.5;
  out.push_back({"inertia w0.5 global", w05});
  out.push_back({"constriction global", make(pso::Variant::constriction, pso::Topology::global)});
  out.push_back({"constriction ring", make(pso::Variant::constriction, pso::Topology::ring)});
  pso::Options refl = make(pso::Variant::constriction, pso::Topology::global);
  refl.bounds = pso::BoundHandling::reflect;
  out.push_back({"constriction global reflect", refl});
  return out;
}

Summary run_ours(const pso::TestFunction& tf, const pso::Options& base, const Budget& b) {
  pso::ParallelEvaluator evaluator(1);
  std::vector<double> best;
  std::size_t evaluations = 0;
  for (int seed = 1; seed <= b.seeds; ++seed) {
    pso::Options o = base;
    o.seed = static_cast<std::uint64_t>(seed);
    pso::Swarm swarm(pso::make_problem(tf, b.dim), o);
    const pso::RunResult r = pso::run(swarm, evaluator);
    best.push_back(r.best_value);
    evaluations = r.evaluations;
  }
  return summarise(best, evaluations);
}

#ifdef BLOCKSIM_HAVE_PAGMO
struct PagmoProblem {
  const pso::TestFunction* tf = nullptr;
  std::size_t dim = 10;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return {tf->f(x)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dim, tf->lower), pagmo::vector_double(dim, tf->upper)};
  }
};

// pagmo's defaults (omega = 0.7298, eta1 = eta2 = 2.05, max_vel = 0.5, variant 5 = constriction) with
// neighb_type 1 (gbest) or 2 (lbest ring, neighb_param 4: its default). Its population is evaluated once
// before the first generation, so it gets `particles` more evaluations than we do.
Summary run_pagmo(const pso::TestFunction& tf, unsigned neighb_type, const Budget& b) {
  std::vector<double> best;
  std::size_t evaluations = 0;
  for (int seed = 1; seed <= b.seeds; ++seed) {
    const auto s = static_cast<unsigned>(seed);
    pagmo::problem prob{PagmoProblem{&tf, b.dim}};
    pagmo::population pop{prob, b.particles, s};
    pagmo::algorithm algo{pagmo::pso(static_cast<unsigned>(b.iterations), 0.7298, 2.05, 2.05, 0.5, 5u,
                                     neighb_type, 4u, false, s)};
    pop = algo.evolve(pop);
    best.push_back(pop.champion_f()[0]);
    evaluations = pop.get_problem().get_fevals();
  }
  return summarise(best, evaluations);
}
#endif

void print_row(const char* function, const char* optimiser, const Summary& s) {
  std::printf("%-11s %-30s %12.4g %12.4g %12.4g %7zu\n", function, optimiser, s.median, s.min, s.max,
              s.evaluations);
}

void quality_table(const Budget& b) {
  std::printf("PSO quality: %zu-D, %zu particles x %zu iterations, best value over seeds 1..%d\n", b.dim,
              b.particles, b.iterations, b.seeds);
  std::printf("%-11s %-30s %12s %12s %12s %7s\n", "function", "optimiser", "median", "min", "max", "evals");
  const auto variants = our_variants(b);
  for (const pso::TestFunction& tf : pso::test_functions()) {
    const std::string fname(tf.name);
    for (const OurVariant& v : variants) print_row(fname.c_str(), v.name, run_ours(tf, v.options, b));
#ifdef BLOCKSIM_HAVE_PAGMO
    print_row(fname.c_str(), "pagmo2 pso gbest", run_pagmo(tf, 1u, b));
    print_row(fname.c_str(), "pagmo2 pso default (lbest)", run_pagmo(tf, 2u, b));
#endif
  }
#ifndef BLOCKSIM_HAVE_PAGMO
  std::printf("(pagmo2 not found at build time: install libpagmo-dev for the side-by-side comparison)\n");
#endif
  std::fflush(stdout);
}

// A whole 20 x 100 run on the 10-D sphere: the cost of the swarm bookkeeping and of the thread hand-off.
void BM_SwarmRun(benchmark::State& st) {
  pso::ParallelEvaluator evaluator(static_cast<unsigned>(st.range(0)));
  const pso::Problem problem = pso::make_problem(pso::test_function("sphere"), 10);
  for (auto _ : st) {
    pso::Swarm swarm(problem, pso::Options::defaults(pso::Variant::constriction));
    benchmark::DoNotOptimize(pso::run(swarm, evaluator).best_value);
  }
  st.counters["evals/s"] =
      benchmark::Counter(2000.0 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SwarmRun)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Same with an objective costing about 50 us (a stand-in for a short simulation): shows the parallel
// speed-up.
void BM_SwarmRunSlowObjective(benchmark::State& st) {
  pso::ParallelEvaluator evaluator(static_cast<unsigned>(st.range(0)));
  pso::Problem problem = pso::make_problem(pso::test_function("rastrigin"), 10);
  problem.objective = [](std::span<const double> x) {
    double s = 0.0;
    for (int k = 0; k < 400; ++k) s += pso::rastrigin(x);
    return s / 400.0;
  };
  pso::Options o = pso::Options::defaults(pso::Variant::constriction);
  o.iterations = 10;
  for (auto _ : st) {
    pso::Swarm swarm(problem, o);
    benchmark::DoNotOptimize(pso::run(swarm, evaluator).best_value);
  }
  st.counters["evals/s"] =
      benchmark::Counter(200.0 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SwarmRunSlowObjective)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Budget b;
  for (int i = 1; i < argc; ++i) {
    auto value = [&](const char* flag) -> const char* {
      if (std::strcmp(argv[i], flag) != 0 || i + 1 >= argc) return nullptr;
      return argv[++i];
    };
    if (const char* v = value("--seeds")) {
      b.seeds = std::atoi(v);
    } else if (const char* v = value("--dim")) {
      b.dim = std::strtoul(v, nullptr, 10);
    } else if (const char* v = value("--particles")) {
      b.particles = std::strtoul(v, nullptr, 10);
    } else if (const char* v = value("--iterations")) {
      b.iterations = std::strtoul(v, nullptr, 10);
    } else {
      std::fprintf(stderr, "unknown argument '%s'\n", argv[i]);
      return 2;
    }
  }
  if (b.seeds < 1 || b.dim < 1 || b.particles < 1 || b.iterations < 1) {
    std::fprintf(stderr, "--seeds, --dim, --particles and --iterations must be >= 1\n");
    return 2;
  }
  quality_table(b);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
