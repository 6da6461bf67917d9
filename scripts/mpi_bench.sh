#!/usr/bin/env bash
# Tuning throughput on MPI ranks against one process: evaluations/s of a real `blocksim tune` (as its summary
# line reports them: evaluations of the session over the swarm's wall time, every barrier and checkpoint
# included) for 1 process x 1 thread, 1 process x 2 threads and mpirun -np 2 x 1 thread. Each is run REPEAT
# times (the machine may be shared), every run recorded in out/bench/mpi_bench.json (Google Benchmark's shape:
# one entry per run, its evaluations_per_s); then BUILD_DIR/bin/bench_report prints the table, the best run of
# each against the target of bench/targets.yaml (section mpi; BENCH_TABLE=0: not printed, as scripts/bench.sh
# prints every table at its end). Figures are machine-specific: printed, never asserted.
# Usage: scripts/mpi_bench.sh BUILD_DIR [SPEC] [ITERATIONS] [REPEAT]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
spec=${2:-diagrams/puma560/ismc_tune.yaml}
iterations=${3:-10}
repeat=${4:-3}
bin=$build/bin/blocksim
json=out/bench/mpi_bench.json
mkdir -p out/bench
rm -f "$json"  # no stale figures: without mpirun the table's rows say "not run"
if ! command -v mpirun >/dev/null 2>&1; then
  echo "mpi_bench.sh: mpirun not found (apt-get install openmpi-bin): skipped" >&2
  exit 0
fi
# Open MPI refuses to run as root without these (containers, CI).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# runs NAME THREADS [LAUNCHER…]: REPEAT tunings with --threads THREADS, started by the given command prefix
# (none: directly), each recorded as a JSON entry named NAME in $out/entries.
: >"$out/entries"
runs() {
  local name=$1 threads=$2 r
  shift 2
  for i in $(seq "$repeat"); do
    rm -rf "$out/run"
    r=$("$@" "$bin" tune "$spec" --out "$out/run" --iterations "$iterations" --threads "$threads" --no-plot \
      2>/dev/null | sed -n 's/.*(\([0-9.]*\) evaluations\/s.*/\1/p')
    [ -n "$r" ] || { echo "mpi_bench.sh: no evaluations/s from: $* (threads $threads)" >&2; exit 1; }
    printf '    {"name": "%s", "run_type": "iteration", "repetitions": %d, "repetition_index": %d, "evaluations_per_s": %s}' \
      "$name" "$repeat" "$((i - 1))" "$r" >>"$out/entries"
    printf ',\n' >>"$out/entries"
  done
}

runs "1 process x 1 thread" 1
runs "1 process x 2 threads" 2
runs "mpirun -np 2, 1 thread per rank" 1 mpirun -np 2 --bind-to core
{
  printf '{\n  "context": {"host_name": "%s", "num_cpus": %d, "load": "%s", "spec": "%s", "iterations": %d},\n' \
    "$(uname -n)" "$(nproc)" "$(cut -d' ' -f1-3 /proc/loadavg)" "$spec" "$iterations"
  printf '  "benchmarks": [\n'
  sed '$ s/,$//' "$out/entries"
  printf '  ]\n}\n'
} >"$json"
if [ "${BENCH_TABLE:-1}" != 0 ]; then
  echo "MPI tuning throughput ($(uname -n), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)):"
  echo "spec $spec, $iterations iterations, best of $repeat"
  if [ -x "$build/bin/bench_report" ]; then
    "$build/bin/bench_report" --dir out/bench --section mpi
  else
    echo "mpi_bench.sh: $build/bin/bench_report not built; the runs are in $json" >&2
    exit 1
  fi
fi
