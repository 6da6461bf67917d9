// The study's sweep phase: each controller's sweep spec run with its tuned parameters (sweep.hpp).
#include <ostream>
#include <sstream>

#include "tuning/study/phases.hpp"
#include "tuning/sweep.hpp"

namespace blocksim::tuning {

void sweep_all(StudyState& s) {
  for (const auto* e : s.controllers) {
    if (e->sweep.empty()) continue;
    if (!s.args.quiet) s.err << "== sweeping " << e->name << " (" << e->sweep << ")\n";
    SweepArgs a;
    a.spec = e->sweep;
    a.out = (s.dir / "robust" / e->id).string();
    a.params_file = s.best_file(*e);
    a.threads = s.args.threads;
    a.terminal = s.args.terminal;
    a.quiet = true;
    std::ostringstream ignored;
    const SweepOutcome so = run_sweep(a, ignored, s.err);
    s.entries[e->id].sweep = read_sweep_csv(so.csv, load_spec(e->sweep));
  }
}

}  // namespace blocksim::tuning
