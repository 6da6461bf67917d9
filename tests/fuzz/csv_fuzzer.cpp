// libFuzzer target: a scope CSV file from arbitrary bytes through read_csv_table, as `blocksim metrics`
// reads it (the time column first) and then measures it with its default options, and as `blocksim plot
// --x` reads it (any first column). Built and run by tests/fuzz/run.sh (`make fuzz`).
#include <cstddef>
#include <cstdint>

#include "analysis/csv_table.hpp"
#include "analysis/metrics_report.hpp"
#include "tests/fuzz/fuzz_folder.hpp"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  blocksim::fuzz::make_folder("fuzz_input.csv");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace blocksim::metrics;
  blocksim::fuzz::load_input(data, size,
                             [](const std::string& path) { (void)read_csv_table(path, FirstColumn::Any); });
  return blocksim::fuzz::load_input(
      data, size, [](const std::string& path) { (void)build_report(read_csv_table(path), ReportOptions{}); });
}
