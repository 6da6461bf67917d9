// stiff_repeat: blocksim's bdf on the stiff diagrams, each solved --repeats times in one process (one Diagram,
// one Context, scopes recorded in memory as `blocksim run` records them), the best solve time printed: the
// blocksim side of scripts/stiff_bench.sh's "solve against solve" targets, measured as cvode_plain measures
// CVODE (best of N in one process), since one `blocksim run` per sample puts the first solve's cold caches
// and a shared machine's noise into every sample.
// Prints one line per diagram: problem steps evals dq_evals jacs solve_ms
// Usage: stiff_repeat [--repeats N] DIAGRAM.yaml...
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "scheduler/context.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/simulator.hpp"

int main(int argc, char** argv) {
  using namespace blocksim;
  int repeats = 50;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
      repeats = std::max(1, std::atoi(argv[++i]));
    else
      files.emplace_back(argv[i]);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: stiff_repeat [--repeats N] DIAGRAM.yaml...\n");
    return 2;
  }
  std::printf("%-12s %6s %7s %8s %5s %10s\n", "problem", "steps", "evals", "dq_evals", "jacs", "solve_ms");
  try {
    for (const std::string& f : files) {
      const auto diagram = Diagram::load(f);
      Context ctx(diagram);
      double best = std::numeric_limits<double>::infinity();
      RunResult r;
      for (int k = 0; k < repeats; ++k) {
        r = simulate(ctx, diagram->solver(), RunOptions{});
        if (!r.ok) {
          std::fprintf(stderr, "stiff_repeat: %s: %s\n", f.c_str(), r.message.c_str());
          return 1;
        }
        best = std::min(best, r.stats.solve_seconds);
      }
      std::printf("%-12s %6lld %7lld %8lld %5lld %10.3f\n", std::filesystem::path(f).stem().c_str(),
                  r.stats.steps, r.stats.evaluations, r.stats.dq_evaluations, r.stats.jacobians, best * 1e3);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stiff_repeat: %s\n", e.what());
    return 1;
  }
  return 0;
}
