#!/usr/bin/env bash
# make bench: runs every Google Benchmark program of BUILD_DIR/bench, writing its raw JSON to out/bench/<name>.json,
# runs the step-allocation test, the MPI tuning (scripts/mpi_bench.sh), logging cost (scripts/log_bench.sh) and
# stiff-solver (scripts/stiff_bench.sh) comparisons and the Python binding's (bench/python_overhead.py), then
# prints the figures against their targets (BUILD_DIR/bin/bench_report over out/bench/ and
# bench/targets.yaml). Figures are machine-specific: they are printed, never committed or asserted.
# Usage: scripts/bench.sh BUILD_DIR   (BENCH_FILTER=REGEX: only those benchmarks, e.g. for a quick try;
# BENCH_MIN_TIME=0.01: shorter runs, in seconds)
set -u
cd "$(dirname "$0")/.."
build=${1:-build}
out=out/bench
mkdir -p "$out"

status=0
BENCH_ARGS=()
[ -n "${BENCH_FILTER:-}" ] && BENCH_ARGS+=(--benchmark_filter="$BENCH_FILTER")
[ -n "${BENCH_MIN_TIME:-}" ] && BENCH_ARGS+=(--benchmark_min_time="$BENCH_MIN_TIME")
for prog in "$build"/bin/*_bench; do
  [ -x "$prog" ] || continue
  name=$(basename "$prog")
  echo "== $name"
  # The timing programs run five times: this VM's timings move by up to 30 % between runs, and the table
  # shows the best of the five (the least disturbed run; the statistics are in bench/targets.yaml).
  reps=()
  case "$name" in robot_dynamics_bench | engine_overhead_bench | tune_throughput_bench) reps=(--benchmark_repetitions=5) ;; esac
  if ! "$prog" --benchmark_out="$out/$name.json" --benchmark_out_format=json "${reps[@]}" "${BENCH_ARGS[@]}"; then
    echo "bench.sh: $name failed: its figures are \"not run\"" >&2
    rm -f "$out/$name.json"  # a run cut short may leave half a JSON file
    status=1
  fi
done

alloc_log=$out/step_alloc.txt
if [ -x "$build/bin/alloc_tests" ]; then
  echo "== alloc_tests"
  "$build/bin/alloc_tests" --gtest_filter='StepAllocation.*' | tee "$alloc_log" || status=1
else
  echo "bench.sh: $build/bin/alloc_tests not built" >&2
  : >"$alloc_log"
fi

# "[ alloc    ] WHAT: N extra allocations over M extra steps (...)": N is what the steps after the first run
# allocate; WHAT names the diagram (and "streaming its scopes" for the run that writes CSV as it goes). Kept as
# out/bench/step_alloc.json, in Google Benchmark's shape, for bench_report.
{
  printf '{\n  "context": {"host_name": "%s", "num_cpus": %d},\n  "benchmarks": [\n' "$(uname -n)" "$(nproc)"
  sed -n -E 's/\\/\\\\/g; s/"/\\"/g
    s/^\[ alloc *\] (.*): ([0-9]+) extra allocations over ([0-9]+) extra steps.*/    {"name": "\1", "allocations": \2, "steps": \3},/p' \
    "$alloc_log" | sed '$ s/,$//'
  printf '  ]\n}\n'
} >"$out/step_alloc.json"
# Real tunings on 1 process and on 2 MPI ranks (skipped, saying so, without mpirun), into
# out/bench/mpi_bench.json; its table is printed below with the others.
echo
BENCH_TABLE=0 scripts/mpi_bench.sh "$build" || status=1
# What logging costs a whole run: CSV scopes against none (scripts/log_bench.sh), into out/bench/log_bench.json.
echo
BENCH_TABLE=0 scripts/log_bench.sh "$build" || status=1
# Stiff problems: blocksim's bdf against CVODE called directly and SciPy (skipped rows, saying so, without
# the bdf solver, cvode_plain or SciPy).
echo
BENCH_TABLE=0 scripts/stiff_bench.sh "$build" || status=1
# The inspector's page: write time, size, Chromium's draw time (bench/inspect_bench.py), into inspect_bench.json.
echo
/usr/bin/python3 bench/inspect_bench.py --build "$build" --json "$out/inspect_bench.json" || status=1
# The Python binding against the same work in C++ (bench/python_overhead.py), into out/bench/python_bench.json;
# its rows are "not run" when the module was not built (BLOCKSIM_PYTHON off, or no pybind11).
echo
if [ -f "$build/python/blocksim/__init__.py" ]; then
  PYTHONPATH=$build/python /usr/bin/python3 bench/python_overhead.py --build "$build" --json "$out/python_bench.json" || status=1
else
  echo "bench.sh: $build/python not built: no Python figures" >&2
  rm -f "$out/python_bench.json"
fi

# The figures against their targets: bench_report reads out/bench/*.json against bench/targets.yaml (which
# figure is which benchmark's which number, the statistic over the repetitions, the target). Its output is
# Markdown: the README's performance table is this.
echo
echo "Benchmarks ($(uname -n), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)); raw JSON: $out/*.json"
if [ -x "$build/bin/bench_report" ]; then
  "$build/bin/bench_report" --targets bench/targets.yaml --dir "$out" || status=1
else
  echo "bench.sh: $build/bin/bench_report not built" >&2
  status=1
fi
exit $status
