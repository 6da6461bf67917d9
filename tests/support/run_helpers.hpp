#pragma once
// Running a diagram given as text, for scheduler and example tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "scheduler/context.hpp"
#include "scheduler/simulator.hpp"
#include "tests/support/temp_dir.hpp"

namespace blocksim::testing {

inline std::shared_ptr<const Diagram> load_text(const TempDir& dir, const std::string& text,
                                                const ParameterSet& set = {},
                                                const std::string& name = "d.yaml") {
  return Diagram::load(dir.write(name, text), set);
}

// Column `label` of scope `scope` as a vector.
inline std::vector<double> column(const Context& ctx, const std::string& scope, const std::string& label) {
  const ScopeLog* log = ctx.log(scope);
  if (!log) throw std::logic_error("no scope " + scope);
  const int c = label == "t" ? 0 : log->column(label);
  if (c < 0) throw std::logic_error("no column " + label);
  std::vector<double> out;
  for (size_t r = 0; r < log->rows(); ++r) out.push_back(log->at(r, c));
  return out;
}

// Runs the diagram `text` with its own solver and returns the columns `labels` of scope `scope` ("t": the
// time), in that order. A run that does not succeed fails the test and gives empty columns.
inline std::vector<std::vector<double>> run_and_read(const std::string& text, const std::string& scope,
                                                     const std::vector<std::string>& labels) {
  const TempDir dir;
  const auto d = load_text(dir, text);
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  if (!r.ok) {
    ADD_FAILURE() << r.message;
    return std::vector<std::vector<double>>(labels.size());
  }
  std::vector<std::vector<double>> out;
  for (const std::string& label : labels) out.push_back(column(ctx, scope, label));
  return out;
}

// y' = y^2 with y(0) = 1, which blows up at t = 1 (y = 1/(1 - t)): a run that fails part way, rk4 at step
// `dt` (YAML text) to t_end = 2, scope y.csv (column y).
inline std::string blow_up_diagram(const std::string& dt) {
  return "name: blow\nsolver: {method: rk4, t_end: 2.0, dt: " + dt + R"(}
blocks:
  - {name: y, type: integrator, params: {x0: 1}}
  - {name: sq, type: function, params: {expr: "u0^2"}}
  - {name: scope, type: scope, params: {file: y.csv, labels: [y]}}
connections: [y -> sq, sq -> y, y -> scope]
)";
}

// The data rows of a scope CSV given as text, after checking that its first line is `header` and that
// every row has as many fields as the header (a failure names the first row that has not).
inline size_t csv_rows(const std::string& text, const std::string& header) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, header);
  const auto commas = std::count(header.begin(), header.end(), ',');
  size_t rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    if (std::count(line.begin(), line.end(), ',') != commas) {
      ADD_FAILURE() << "row " << rows << " has not the fields of " << header << ": " << line;
      break;
    }
  }
  return rows;
}

}  // namespace blocksim::testing
