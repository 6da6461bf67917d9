// blocksim study STUDY.yaml [--out DIR] [--quick] [--threads N] [--only ID,ID]
// A whole experiment declared in YAML (tuning/study_spec.hpp): tune, run, sweep, measure, draw, report.
#include <unistd.h>

#include <iostream>

#include "apps/cli_common.hpp"
#include "apps/commands.hpp"
#include "inspect/discover.hpp"
#include "inspect/page_writer.hpp"
#include "tuning/study_run.hpp"
#include "util/input_error.hpp"

namespace blocksim::apps {

namespace {
// inspector.html beside report.md: every run, tuning and the metrics in one page (`blocksim inspect DIR`).
// A study that ran nothing to inspect (--only a yardstick without runs) says so and still succeeds.
void write_study_inspector(const std::string& dir, bool quiet) {
  const std::string page = dir + "/inspector.html";
  try {
    inspect::PageOptions o;
    o.title = "blocksim study: " + dir;
    inspect::write_page(inspect::discover({dir}), o, page);
    if (!quiet) std::cout << "wrote " << page << " (open it in a browser)\n";
  } catch (const InputError& e) {
    std::cerr << "warning: no " << page << ": " << e.formatted() << "\n";
  }
}
}  // namespace

void add_study_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand(
      "study", "Run a study: tune, run and sweep its controllers, write metrics.csv, figures and report.md");
  auto args = std::make_shared<tuning::StudyArgs>();
  cmd->add_option("study", args->study, "Study file (YAML)")->required();
  cmd->add_option("--out", args->out, "Output directory (default out/<study>/)");
  cmd->add_flag("--quick", args->quick, "The short budget of the study's quick section");
  add_threads_option(*cmd, args->threads);
  cmd->add_option("--only", args->only, "Only these controller or yardstick ids (comma-separated)")
      ->delimiter(',');
  cmd->add_flag("-q,--quiet", args->quiet, "No progress and no summary");
  cmd->callback([args, &status] {
    status = guarded([&] {
      tuning::StudyArgs a = *args;
      a.terminal = ::isatty(STDERR_FILENO) == 1;
      const tuning::StudyOutcome oc = tuning::run_study(a, std::cout, std::cerr);
      write_study_inspector(oc.out_dir, a.quiet);
      return 0;
    });
  });
}

}  // namespace blocksim::apps
