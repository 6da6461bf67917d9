#pragma once
// The benchmark figures' table (bin/bench_report): reads the targets file (bench/targets.yaml: which figure
// is which benchmark's which number, and its target) and the benchmark outputs it names (Google Benchmark
// JSON in out/bench/, and files of the same shape that scripts/bench.sh and scripts/mpi_bench.sh write for
// the allocation counts and the MPI tunings; the stiff comparisons' printed tables, FILE.txt), and prints one
// Markdown table per section: figure, value, baseline, ratio, target, met. A missing file, benchmark or
// counter makes that row "not run"; a malformed file or targets file is an InputError (FILE:LINE:COL).
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace blocksim::bench {

// How the repetitions of one benchmark become one figure (targets.yaml `best:`).
enum class Best { Min, Max, Median };

// Over the repetitions' values (at least one): the smallest, the largest, or the middle one (for an even
// count the lower of the two middle ones, as scripts/bench.sh took it before).
double best_of(std::vector<double> values, Best best);

// Renders the tables of the targets file `targets` over the outputs in folder `dir`; `sections` empty: every
// section, otherwise only those named. Throws InputError for a malformed targets or output file.
std::string render_report(const std::string& targets, const std::string& dir,
                          const std::vector<std::string>& sections = {});

// The program: bench_report [--targets FILE] [--dir DIR] [--section NAME]... Prints the tables to `out`;
// an InputError goes to `err` as FILE:LINE:COL: error: … with status 2, a usage error with status 1.
int report_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace blocksim::bench
