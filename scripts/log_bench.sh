#!/usr/bin/env bash
# What recording costs a whole `blocksim run`: the 60 s six-joint ISMC (diagrams/puma560/ismc_6dof.yaml
# --t-end 60, rk4 at 1 ms, three scopes logging every 1 ms: 60 001 rows each, about 24 MB of CSV) as a whole
# process, with its scopes written as CSV, HDF5 and MAT-file v7.3 (--log-format) against the same run with
# --no-scopes. The four alternate, REPEAT
# times each (the machine may be shared); every run's wall time is recorded in out/bench/log_bench.json
# (Google Benchmark's shape: one entry per run, runs_per_s = 1 / its seconds, bytes = the files' size), and
# BUILD_DIR/bin/bench_report prints the best of each against the target of bench/targets.yaml (section logs;
# BENCH_TABLE=0: not printed, as scripts/bench.sh prints every table at its end). Machine-specific figures:
# printed, never asserted.
# Usage: scripts/log_bench.sh BUILD_DIR [REPEAT]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
repeat=${2:-5}
bin=$build/bin/blocksim
diagram=diagrams/puma560/ismc_6dof.yaml
json=out/bench/log_bench.json
mkdir -p out/bench
rm -f "$json"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

: >"$out/entries"
# run NAME [OPTIONS…]: one whole `blocksim run` of the diagram, recorded as an entry named NAME.
run() {
  local name=$1 i=$2 start end bytes
  shift 2
  rm -rf "$out/run"
  start=$(date +%s%N)
  "$bin" run "$diagram" --t-end 60 --out "$out/run" -q "$@"
  end=$(date +%s%N)
  bytes=0
  [ -d "$out/run" ] && bytes=$(find "$out/run" -type f -printf '%s\n' | awk '{ s += $1 } END { print s + 0 }')
  printf '    {"name": "%s", "run_type": "iteration", "repetitions": %d, "repetition_index": %d, "seconds": %s, "runs_per_s": %s, "bytes": %d},\n' \
    "$name" "$repeat" "$i" "$(awk -v ns=$((end - start)) 'BEGIN { printf "%.6f", ns / 1e9 }')" \
    "$(awk -v ns=$((end - start)) 'BEGIN { printf "%.4f", 1e9 / ns }')" "$bytes" >>"$out/entries"
}

"$bin" run "$diagram" --t-end 60 --out "$out/run" -q  # warm-up: the page cache, the binary
for i in $(seq 0 $((repeat - 1))); do
  run "no scopes" "$i" --no-scopes
  run "csv" "$i"
  run "h5" "$i" --log-format h5
  run "mat" "$i" --log-format mat
done
{
  printf '{\n  "context": {"host_name": "%s", "num_cpus": %d, "load": "%s", "diagram": "%s"},\n' \
    "$(uname -n)" "$(nproc)" "$(cut -d' ' -f1-3 /proc/loadavg)" "$diagram"
  printf '  "benchmarks": [\n'
  sed '$ s/,$//' "$out/entries"
  printf '  ]\n}\n'
} >"$json"
if [ "${BENCH_TABLE:-1}" != 0 ]; then
  echo "Logging cost ($(uname -n), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)):"
  size() { sed -n "s/.*\"name\": \"$1\".*\"bytes\": \([0-9]*\).*/\1/p" "$json" | head -1; }
  echo "$diagram --t-end 60, whole process, best of $repeat; files: CSV $(size csv), HDF5 $(size h5), MAT $(size mat) bytes"
  if [ -x "$build/bin/bench_report" ]; then
    "$build/bin/bench_report" --dir out/bench --section logs
  else
    echo "log_bench.sh: $build/bin/bench_report not built; the runs are in $json" >&2
    exit 1
  fi
fi
