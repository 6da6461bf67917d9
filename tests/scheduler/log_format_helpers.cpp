#include "tests/scheduler/log_format_helpers.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "scheduler/scope_writer.hpp"
#include "scheduler/simulator.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim::testing {

const char* const kLogDiagram = R"(name: logs
solver: {method: rk4, t_end: 2.0, dt: 0.001}
blocks:
  - {name: s, type: sine, params: {amplitude: [1, 3], frequency: [7, 0.3], bias: [0, 1e-300]}}
  - {name: k, type: gain, params: {k: 1e-310}}
  - {name: third, type: constant, params: {value: 0.3333333333333333}}
  - {name: arm, type: scope, params: {labels: ["q,1", "say \"q2\"", "tiny q1", "tiny q2", third]}}
  - {name: plain, type: scope}
connections:
  - s -> arm.u1
  - s -> k
  - k -> arm.u2
  - third -> arm.u3
  - s -> plain
)";

void write_log_run(const TempDir& dir, LogFormat format, const LogOptions& options) {
  const auto d = load_text(dir, kLogDiagram);
  Context ctx(d);
  use_log_format(ctx, format);
  for (auto& log : ctx.logs()) log.options = options;
  const RunResult r = simulate(ctx, d->solver());
  if (!r.ok) throw std::runtime_error(r.message);
  write_scopes(ctx, dir.file(log_format_name(format)), true);
}

std::vector<double> awkward_rows(size_t n, size_t width) {
  const std::array<double, 9> odd = {-0.0,
                                     std::numeric_limits<double>::denorm_min(),
                                     std::numeric_limits<double>::min(),
                                     std::numeric_limits<double>::max(),
                                     -std::numeric_limits<double>::max(),
                                     0.1,
                                     1.0 / 3,
                                     -2.0 / 3 * 1e-200,
                                     123456789.0123};
  std::vector<double> rows;
  for (size_t r = 0; r < n; ++r) {
    rows.push_back(1e-3 * static_cast<double>(r));
    for (size_t c = 0; c < width; ++c)
      rows.push_back(odd[(r + c) % odd.size()] * (r % 7 == 3 ? std::sin(static_cast<double>(r)) : 1.0));
  }
  return rows;
}

}  // namespace blocksim::testing
