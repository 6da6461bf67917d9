// bin/bench_report: the benchmark figures against their targets, as Markdown (bench/report/report.hpp).
#include <iostream>
#include <string>
#include <vector>

#include "bench/report/report.hpp"

int main(int argc, char** argv) {
  return blocksim::bench::report_main(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
