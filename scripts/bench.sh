#!/usr/bin/env bash
# make bench: runs every Google Benchmark program of BUILD_DIR/bench, writing its raw JSON to out/bench/<name>.json,
# runs the step-allocation test, then prints a table (figure, value, target), then the MPI tuning
# (scripts/mpi_bench.sh) and stiff-solver (scripts/stiff_bench.sh) comparisons. Figures are machine-specific:
# they are printed, never committed or asserted. Usage: scripts/bench.sh BUILD_DIR
set -u
cd "$(dirname "$0")/.."
build=${1:-build}
out=out/bench
mkdir -p "$out"

status=0
for prog in "$build"/bin/*_bench; do
  [ -x "$prog" ] || continue
  name=$(basename "$prog")
  echo "== $name"
  # The timing programs run five times: this VM's timings move by up to 30 % between runs, and the table
  # shows the best of the five (the least disturbed run; see jbest).
  reps=()
  case "$name" in robot_dynamics_bench | engine_overhead_bench | tune_throughput_bench) reps=(--benchmark_repetitions=5) ;; esac
  if ! "$prog" --benchmark_out="$out/$name.json" --benchmark_out_format=json "${reps[@]}"; then
    echo "bench.sh: $name failed" >&2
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

# jbest FILE BENCHMARK KEY min|max|median: over the repetitions of BENCHMARK (one JSON object each, all with
# that name), the smallest, the largest or the middle value of KEY; empty when absent.
jbest() {
  [ -f "$1" ] || return 0
  awk -v n="\"name\": \"$2\"," -v k="\"$3\":" -v mode="$4" '
    index($0, n) { f = 1; next }
    f && index($0, k) { v = $0; sub(/^[^:]*: */, "", v); sub(/,$/, "", v); vals[++c] = v + 0; f = 0; next }
    f && /^ *}/ { f = 0 }
    END {
      if (c == 0) exit
      for (i = 1; i <= c; ++i)
        for (j = i + 1; j <= c; ++j)
          if (vals[j] < vals[i]) { t = vals[i]; vals[i] = vals[j]; vals[j] = t }
      print (mode == "min" ? vals[1] : mode == "max" ? vals[c] : vals[int((c + 1) / 2)])
    }' "$1"
}
# fmt VALUE DIGITS: a number with that many decimals, "n/a" when missing.
fmt() { if [ -n "$1" ]; then awk -v v="$1" -v d="$2" 'BEGIN { printf("%.*f", d, v) }'; else echo n/a; fi; }
row() { printf '%-56s %10s %10s   %s\n' "$1" "$2" "$3" "$4"; }
ratio() { [ -n "$1" ] && [ -n "$2" ] && awk -v a="$1" -v b="$2" 'BEGIN { print b / a }'; }

eo=$out/engine_overhead_bench.json
rd=$out/robot_dynamics_bench.json
tt=$out/tune_throughput_bench.json
echo
echo "Benchmarks ($(uname -n), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); CPU times, best of 5 runs;"
echo "engine / hand-written: the median of 5, each the best of 5 alternating pairs)"
echo "generic: the robot library's kernels; generated: the dynamics the build compiled from the robot file"
row "figure" "generic" "generated" "target (generated)"
row "------" "-------" "---------" "------------------"
for f in rne inertia fdyn controller_terms controller_and_plant fkine; do
  for n in 3 6; do
    a=$(jbest "$rd" "BM_$f/joints:$n/generated:0" cpu_time min)
    b=$(jbest "$rd" "BM_$f/joints:$n/generated:1" cpu_time min)
    target=""
    [ "$f/$n" = fdyn/6 ] && target="<= 0.3 x generic"
    [ "$f/$n" = controller_terms/6 ] && target="<= 0.4 x generic"
    row "$f, $n joints (ns)" "$(fmt "$a" 0)" "$(fmt "$b" 0)" "${target:+$target, now $(fmt "$(ratio "$a" "$b")" 2) x}"
  done
done
rtf() { jbest "$eo" "BM_engine/$1/generated:$2" rtf max; }
row "engine / hand-written, ISMC 6-joint rk4 1 ms 10 s" \
  "$(fmt "$(jbest "$eo" BM_engine_over_hand/generated:0/iterations:1 ratio median)" 3)" \
  "$(fmt "$(jbest "$eo" BM_engine_over_hand/generated:1/iterations:1 ratio median)" 3)" "<= 1.1"
row "  hand-written loop, real-time factor (x)" "$(fmt "$(jbest "$eo" BM_hand_ismc_6dof/generated:0 rtf max)" 0)" \
  "$(fmt "$(jbest "$eo" BM_hand_ismc_6dof/generated:1 rtf max)" 0)" "(reference)"
row "real-time factor ismc_6dof_sampled.yaml, 1 kHz (x)" "$(fmt "$(rtf ismc_6dof_sampled 0)" 0)" \
  "$(fmt "$(rtf ismc_6dof_sampled 1)" 0)" ">= 1000"
row "real-time factor ismc_6dof.yaml (x)" "$(fmt "$(rtf ismc_6dof 0)" 0)" "$(fmt "$(rtf ismc_6dof 1)" 0)" ">= 500"
for d in pid smc ismc; do
  row "real-time factor $d.yaml, 3-link (x)" "$(fmt "$(rtf ${d}_3link 0)" 0)" "$(fmt "$(rtf ${d}_3link 1)" 0)" ">= 2000"
done
e1=$(jbest "$tt" evaluations/puma_ismc/1/real_time items_per_second max)
e2=$(jbest "$tt" evaluations/puma_ismc/2/real_time items_per_second max)
# Targets: 2.5 x what the same tuning managed before the generated dynamics (52.9 / 93.5 evaluations/s).
row "tuning evaluations/s, 1 thread (ismc_tune.yaml)" "" "$(fmt "$e1" 1)" ">= 132 (2.5 x 52.9)"
row "tuning evaluations/s, 2 threads (ismc_tune.yaml)" "" "$(fmt "$e2" 1)" ">= 234 (2.5 x 93.5)"
scale=""
[ -n "$e1" ] && [ -n "$e2" ] && scale=$(awk -v a="$e1" -v b="$e2" 'BEGIN { print b / a }')
row "tuning scaling 2 threads / 1 thread" "" "$(fmt "$scale" 2)" ">= 1.8"
# Events: the bouncing ball to its 50th impact against its free fall over the same time (events_bench).
ev=$out/events_bench.json
for m in dopri5 bdf; do
  a=$(jbest "$ev" "BM_ball/${m}_events" cpu_time min)
  b=$(jbest "$ev" "BM_ball/${m}_free_fall" cpu_time min)
  per=""
  [ -n "$a" ] && [ -n "$b" ] && per=$(awk -v a="$a" -v b="$b" 'BEGIN { print (a - b) / 50 }')
  row "bouncing ball, 50 impacts, $m (us; free fall $(fmt "$b" 1))" "" "$(fmt "$a" 1)" \
    "(measured: $(fmt "$per" 2) us per event)"
done
# The real arm (real_arm/pid.yaml) on dopri5: the plant's friction events against friction off (10 s), and
# against stick_slip: false, which chatters about zero rate (200 ms only): CPU ms per simulated second.
for c in friction_events friction_off friction_events_200ms sign_friction_200ms; do
  a=$(jbest "$ev" "BM_real_arm/dopri5_$c" cpu_time min)
  s=$(jbest "$ev" "BM_real_arm/dopri5_$c" sim_seconds min)
  st=$(jbest "$ev" "BM_real_arm/dopri5_$c" steps min)
  n=$(jbest "$ev" "BM_real_arm/dopri5_$c" events min)
  per=""
  [ -n "$a" ] && [ -n "$s" ] && per=$(awk -v a="$a" -v s="$s" 'BEGIN { print a / s }')
  row "real arm PID, dopri5, $c (ms per simulated s)" "" "$(fmt "$per" 2)" "(steps $st, events $n)"
done
# "[ alloc    ] WHAT: N extra allocations over M extra steps (...)": N is what the steps after the first run
# allocate; WHAT names the diagram (and "streaming its scopes" for the run that writes CSV as it goes).
while IFS= read -r line; do
  what=${line#*] }
  what=${what%%: *}
  counts=$(sed -E 's/.*: ([0-9]+) extra allocations over ([0-9]+) extra steps.*/\1 \2/' <<<"$line")
  row "heap allocations in ${counts#* } steps after the first, $what" "" "${counts%% *}" "0"
done < <(grep '^\[ alloc' "$alloc_log")
echo "raw JSON: $out/*.json"
# Real tunings on 1 process and on 2 MPI ranks (skipped, saying so, without mpirun).
echo
scripts/mpi_bench.sh "$build" || status=1
# Stiff problems: blocksim's bdf against CVODE called directly and SciPy (skipped rows, saying so, without
# the bdf solver, cvode_plain or SciPy).
echo
scripts/stiff_bench.sh "$build" || status=1
exit $status
