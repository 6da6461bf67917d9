#!/usr/bin/env bash
# Tuning throughput on MPI ranks against one process: evaluations/s of a real `blocksim tune` (as its summary
# line reports them: evaluations of the session over the swarm's wall time, every barrier and checkpoint
# included) for 1 process x 1 thread, 1 process x 2 threads and mpirun -np 2 x 1 thread. Each is run REPEAT
# times and the best kept (the machine may be shared). Figures are machine-specific: printed, never asserted.
# Usage: scripts/mpi_bench.sh BUILD_DIR [SPEC] [ITERATIONS] [REPEAT]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
spec=${2:-diagrams/puma560/ismc_tune.yaml}
iterations=${3:-10}
repeat=${4:-3}
bin=$build/bin/blocksim
if ! command -v mpirun >/dev/null 2>&1; then
  echo "mpi_bench.sh: mpirun not found (apt-get install openmpi-bin): skipped" >&2
  exit 0
fi
# Open MPI refuses to run as root without these (containers, CI).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# rate THREADS [LAUNCHER…]: the best evaluations/s of REPEAT tunings with --threads THREADS, started by the
# given command prefix (none: directly).
rate() {
  local threads=$1 best="" r
  shift
  for _ in $(seq "$repeat"); do
    rm -rf "$out/run"
    r=$("$@" "$bin" tune "$spec" --out "$out/run" --iterations "$iterations" --threads "$threads" --no-plot \
      2>/dev/null | sed -n 's/.*(\([0-9.]*\) evaluations\/s.*/\1/p')
    [ -n "$r" ] || { echo "mpi_bench.sh: no evaluations/s from: $* (threads $threads)" >&2; exit 1; }
    best=$(awk -v a="$best" -v b="$r" 'BEGIN { print (a == "" || b + 0 > a + 0) ? b : a }')
  done
  echo "$best"
}

one=$(rate 1)
threads=$(rate 2)
ranks=$(rate 1 mpirun -np 2 --bind-to core)
echo "MPI tuning throughput ($(uname -n), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)):"
echo "  spec $spec, $iterations iterations, best of $repeat"
printf '  %-36s %8s evaluations/s\n' "1 process x 1 thread" "$one"
printf '  %-36s %8s evaluations/s  (%.2fx)\n' "1 process x 2 threads" "$threads" \
  "$(awk -v a="$one" -v b="$threads" 'BEGIN { print b / a }')"
printf '  %-36s %8s evaluations/s  (%.2fx, target >= 1.8)\n' "mpirun -np 2, 1 thread per rank" "$ranks" \
  "$(awk -v a="$one" -v b="$ranks" 'BEGIN { print b / a }')"
