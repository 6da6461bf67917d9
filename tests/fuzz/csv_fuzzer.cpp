// libFuzzer target: the CSV reader (util/csv_table) on arbitrary bytes, read the way each of its readers reads
// it: a scope file as `blocksim metrics` reads it and then measures it with its default options, `plot --x`
// (any first column), and the from_file block (time in a named column anywhere, every cell finite). Bad input
// must end in InputError; anything else (a crash, a sanitizer report, another exception, a hang) is a defect.
// Built and run by tests/fuzz/run.sh (`make fuzz`).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "analysis/metrics_report.hpp"
#include "tests/fuzz/fuzz_folder.hpp"
#include "util/csv_table.hpp"

using blocksim::fuzz::expecting_input_errors;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  expecting_input_errors([&] {  // metrics: a scope file, then its default report
    const blocksim::Table t = blocksim::parse_csv_table(text, "fuzz.csv");
    (void)blocksim::analysis::build_report(t, blocksim::analysis::ReportOptions{});
  });
  expecting_input_errors([&] {  // plot --x
    (void)blocksim::parse_csv_table(text, "fuzz.csv", blocksim::FirstColumn::Any);
  });
  expecting_input_errors([&] {  // from_file
    blocksim::CsvOptions options;
    options.time_first = false, options.finite = true;
    const blocksim::Table t = blocksim::parse_csv_table(text, "fuzz.csv", options);
    // What the block relies on: every column has a value per row, and the time column exists.
    if (t.data.size() != t.rows * t.columns() || (t.columns() > 0 && t.time_index >= t.columns()))
      __builtin_trap();
  });
  return 0;
}
