// libFuzzer target: the CSV reader (util/csv_table) on arbitrary bytes, with the options of a scope file
// (`metrics`, `plot`) and of the from_file block (any time column, no NaN cells), chosen by the first byte.
// Bad input must end in InputError; anything else (a crash, a sanitizer report, another exception, a hang)
// is a defect. Built and run by tests/fuzz/run.sh (`make fuzz`), seeded with the CSV files of the tree.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "util/csv_table.hpp"
#include "util/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  blocksim::CsvOptions options;
  switch (data[0] % 3) {
    case 0:  // a scope file
      break;
    case 1:  // from_file: time in a named column anywhere, every cell finite
      options.time_first = false, options.finite = true;
      break;
    default:  // plot --x: no time column
      options = blocksim::csv_options(blocksim::FirstColumn::Any);
  }
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    const blocksim::Table t = blocksim::parse_csv_table(text, "fuzz.csv", options);
    // What the readers rely on: every column has a value per row, and the time column exists.
    if (t.data.size() != t.rows * t.columns() || (t.columns() > 0 && t.time_index >= t.columns()))
      __builtin_trap();
  } catch (const blocksim::InputError&) {
    // The expected outcome for most inputs.
  }
  return 0;
}
