#pragma once
// Pieces shared by the subcommands: reporting input errors the contract way, loading a diagram with the
// --set/--params overrides, the solver overrides of the command line, stopping on a signal.
#include <signal.h>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scheduler/diagram.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace blocksim::apps {

// Runs `body`; an InputError is printed as "FILE:LINE:COL: error: …" and gives 2, any other exception
// gives 1.
int guarded(const std::function<int()>& body);

struct DiagramArgs {
  std::string path;
  std::vector<std::string> sets;
  std::string params_file;
};
ParameterSet overrides_of(const DiagramArgs& args);

struct SolverArgs {
  std::optional<double> t_end, dt;
  std::string method;
};
SolverSpec solver_with(const Diagram& d, const SolverArgs& args);

// --threads N of the commands that run many simulations (tune, sweep, study): worker threads, 0 (the
// default) for all cores.
void add_threads_option(CLI::App& cmd, unsigned& threads);

// The folder of the running program ("" if unknown): build/bin of the source tree, whose diagrams/robots
// holds the robot files a bare name (puma560) falls back on.
std::string exe_dir();

// Output directory: the --out value, or out/<diagram name>/.
std::string output_dir(const std::string& out, const std::string& diagram_name);

// SIGINT and SIGTERM, while one of these lives, set flag() instead of ending the program (the tuner stops
// after the current iteration); SA_RESETHAND makes a second signal end it at once.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  const std::atomic<bool>& flag() const;
  int signal() const;  // the signal that set the flag, 0 if none came

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace blocksim::apps
