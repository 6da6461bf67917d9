#include "tests/tuning/tune_helpers.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "util/number_format.hpp"

namespace blocksim::testing {

std::string pd_diagram(double dt, double t_end) {
  return "name: pd_mass\n"
         "solver: {method: rk4, t_end: " +
         format_number(t_end) + ", dt: " + format_number(dt) +
         ", log_dt: 0.01}\n"
         "parameters: {kp: 4.0, kd: 1.0}\n"
         "blocks:\n"
         "  - {name: ref, type: step, params: {time: 0.0, initial: 0.0, final: 1.0}}\n"
         "  - {name: err, type: sum, params: {signs: \"+-\"}}\n"
         "  - {name: p, type: gain, params: {k: $kp}}\n"
         "  - {name: d, type: gain, params: {k: $kd}}\n"
         "  - {name: u, type: sum, params: {signs: \"+-\"}}\n"
         "  - {name: vel, type: integrator, params: {x0: 0.0}}\n"
         "  - {name: pos, type: integrator, params: {x0: 0.0}}\n"
         "  - {name: scope, type: scope, params: {file: response.csv, labels: [x, r]}}\n"
         "connections:\n"
         "  - ref -> err.u1\n"
         "  - pos -> err.u2\n"
         "  - err -> p\n"
         "  - p -> u.u1\n"
         "  - vel -> d\n"
         "  - d -> u.u2\n"
         "  - u -> vel\n"
         "  - vel -> pos\n"
         "  - pos -> scope.u1\n"
         "  - ref -> scope.u2\n";
}

std::string unstable_diagram() {
  return R"(name: first_order
solver: {method: rk4, t_end: 5.0, dt: 0.01}
parameters: {a: -1.0}
blocks:
  - {name: one, type: constant, params: {value: 1.0}}
  - {name: net, type: sum, params: {signs: "++"}}
  - {name: x, type: integrator, params: {x0: 0.0}}
  - {name: ax, type: gain, params: {k: $a}}
  - {name: scope, type: scope, params: {file: x.csv, labels: [x]}}
connections:
  - one -> net.u1
  - ax -> net.u2
  - net -> x
  - x -> ax
  - x -> scope
)";
}

std::string nan_region_diagram() {
  return R"yaml(name: nan_region
solver: {method: euler, t_end: 1.0, dt: 0.1}
parameters: {c: 0.0}
blocks:
  - {name: one, type: constant, params: {value: 1.0}}
  - {name: f, type: function, params: {expr: "($c - 1)^2 * u + 0 * sqrt(2 - $c)"}}
  - {name: scope, type: scope, params: {file: y.csv, labels: [y]}}
connections:
  - one -> f
  - f -> scope
)yaml";
}

std::string pd_spec(const std::string& diagram_file, int particles, int iterations, int seed,
                    const std::string& extra, const std::string& metric) {
  return "diagram: " + diagram_file +
         "\n"
         "tunables:\n"
         "  - {name: kp, lower: 1, upper: 25}\n"
         "  - {name: kd, lower: 0.5, upper: 20, scale: log}\n"
         "objective:\n"
         "  terms:\n"
         "    - {metric: " +
         metric +
         ", scope: scope, columns: [x], ref: [r]}\n"
         "pso: {particles: " +
         std::to_string(particles) + ", iterations: " + std::to_string(iterations) +
         ", seed: " + std::to_string(seed) + "}\n" + extra;
}

std::string write_pd_tuning(const TempDir& dir, int particles, int iterations, int seed) {
  dir.write("pd.yaml", pd_diagram());
  return dir.write("tune.yaml", pd_spec("pd.yaml", particles, iterations, seed));
}

std::vector<double> csv_column(const std::string& path, const std::string& name) {
  std::istringstream in(read_file(path));
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("empty " + path);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  }
  std::size_t col = header.size();
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) col = i;
  if (col == header.size()) throw std::runtime_error("no column " + name + " in " + path);
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i <= col; ++i) std::getline(row, cell, ',');
    out.push_back(std::strtod(cell.c_str(), nullptr));
  }
  return out;
}

long checkpoint_iteration(const std::string& path) {
  std::ifstream in(path);
  if (!in) return -1;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("state iteration ", 0) == 0) return std::strtol(line.c_str() + 16, nullptr, 10);
  return -1;
}

}  // namespace blocksim::testing
