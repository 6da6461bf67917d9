#!/usr/bin/env bash
# Stiff solvers side by side on the problems of diagrams/stiff/ (ROBER, HIRES, VDPOL of the Bari test set and
# the 50-state heated rod), all at the diagrams' tolerances: SUNDIALS CVODE called directly
# (BUILD_DIR/bin/cvode_plain, bench/cvode_plain.cpp), SciPy's solve_ivp BDF / Radau / LSODA
# (bench/scipy_stiff.py) and `blocksim run --stats` with the diagrams' solver bdf. Prints one table (steps,
# derivative evaluations, solve ms, correct digits) and the targets. Times are the best of REPEAT runs
# (the machine may be shared); figures are machine-specific: printed, never asserted. Without the bdf solver
# in BUILD_DIR's blocksim the blocksim rows say so and the table has the other tools only. A last table sets
# the heated rod and the stiff motor (diagrams/examples/stiff_motor.yaml) on blocksim bdf with the Jacobian
# from the blocks' partials (solver.jacobian: auto) beside CVODE's difference quotients (jacobian: dq).
# blocksim's solve ms is the best of 20 solves in one process (BUILD_DIR/bin/stiff_repeat, bench/stiff_repeat.cpp,
# as cvode_plain measures CVODE), or without that program the best --stats solve_seconds of the REPEAT runs.
# Usage: scripts/stiff_bench.sh BUILD_DIR [REPEAT]   (REPEAT: blocksim runs, default 20; SCIPY_REPEAT: 3)
set -u
cd "$(dirname "$0")/.."
build=${1:-build}
repeat=${2:-20}
bin=$build/bin/blocksim
plain=$build/bin/cvode_plain
repeat_bin=$build/bin/stiff_repeat
out=out/bench/stiff
mkdir -p "$out"
problems=(rober hires vdpol heat_rod_50)
status=0

# SciPy from Debian (python3-scipy) may not be the python3 first on PATH.
py=""
for c in python3 /usr/bin/python3; do
  if command -v "$c" >/dev/null 2>&1 && "$c" -c 'import scipy' 2>/dev/null; then py=$c; break; fi
done

# stats_of FILE: the `blocksim run --stats` figures of the run whose stdout is FILE, as
# "steps evaluations jacobians solve_seconds" (empty fields: -). The one place that knows the format
# ("name value" lines); adapt it here if --stats prints otherwise.
stats_of() {
  awk 'NF == 2 { v[$1] = $2 }
       END { n = split("steps evaluations jacobians solve_seconds", k, " ")
             for (i = 1; i <= n; ++i) printf "%s%s", (k[i] in v) ? v[k[i]] : "-", i < n ? " " : "\n" }' "$1"
}
now() { date +%s.%N; }
minof() { awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || (b != "" && b + 0 < a + 0)) ? b : a }'; }

echo "== cvode_plain"
if [ -x "$plain" ]; then
  "$plain" --repeats 20 | tee "$out/cvode_plain.txt" || status=1
else
  echo "stiff_bench.sh: $plain not built (needs libsundials-dev and -DBLOCKSIM_BENCH=ON)" >&2
  : >"$out/cvode_plain.txt"
fi
echo "== scipy_stiff.py"
if [ -n "$py" ]; then
  "$py" bench/scipy_stiff.py --repeats "${SCIPY_REPEAT:-3}" | tee "$out/scipy.txt" || status=1
else
  echo "stiff_bench.sh: no python3 with scipy (apt-get install python3-scipy)" >&2
  : >"$out/scipy.txt"
fi

# blocksim: out/bench/stiff/blocksim.txt has the header "problem steps evals jacs solve_ms process_ms scd" and
# a row per problem (empty when blocksim has no bdf).
echo "== blocksim run --stats (solver bdf)"
: >"$out/blocksim.txt"
bdf_note=""
if [ ! -x "$bin" ]; then
  bdf_note="$bin not built"
elif probe=$("$bin" validate diagrams/stiff/rober.yaml 2>&1); [ $? -ne 0 ]; then
  if grep -q "unknown solver method 'bdf'" <<<"$probe"; then
    bdf_note="this blocksim has no solver bdf yet (the loader rejects it): blocksim rows skipped"
  else
    bdf_note="blocksim validate diagrams/stiff/rober.yaml failed: $probe"
    status=1
  fi
fi
if [ -z "$bdf_note" ]; then
  echo "problem steps evals jacs solve_ms process_ms scd" >"$out/blocksim.txt"
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  for p in "${problems[@]}"; do
    best_solve="" best_proc="" stats=""
    for _ in $(seq "$repeat"); do
      rm -rf "$tmp/run"
      t0=$(now)
      if ! "$bin" run "diagrams/stiff/$p.yaml" --stats --out "$tmp/run" >"$tmp/stdout" 2>"$tmp/stderr"; then
        echo "stiff_bench.sh: blocksim run diagrams/stiff/$p.yaml --stats failed: $(cat "$tmp/stderr")" >&2
        status=1
        continue 2
      fi
      t1=$(now)
      stats=$(stats_of "$tmp/stdout")
      read -r _ _ _ secs <<<"$stats"
      if [ "$secs" != "-" ]; then
        best_solve=$(minof "$best_solve" "$(awk -v s="$secs" 'BEGIN { printf "%.3f", s * 1e3 }')")
      fi
      best_proc=$(minof "$best_proc" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", (b - a) * 1e3 }')")
    done
    if [ -x "$repeat_bin" ]; then
      best_solve=$("$repeat_bin" --repeats 20 "diagrams/stiff/$p.yaml" | awk 'NR == 2 { print $6 }') || status=1
    fi
    csv=$(find "$tmp/run" -name '*.csv' | head -n 1)
    digits=-
    if [ -n "$py" ] && [ -n "$csv" ]; then
      digits=$("$py" bench/scipy_stiff.py --only "$p" --scd-of "$csv") || digits=-
    fi
    [ -n "$digits" ] || digits=-
    read -r steps evals jacs _ <<<"$stats"
    echo "$p $steps $evals $jacs ${best_solve:--} $best_proc $digits" | tee -a "$out/blocksim.txt"
  done
else
  echo "  $bdf_note"
fi

# The table. field FILE PROBLEM [METHOD] COLUMN: one figure of a tool's output (its header names the columns).
field() {
  local file=$1 problem=$2 method=$3 col=$4
  awk -v p="$problem" -v m="$method" -v c="$col" '
    NR == 1 { for (i = 1; i <= NF; ++i) h[$i] = i; next }
    $1 == p && (m == "" || $2 == m) && (c in h) { print $(h[c]); exit }' "$file"
}
bfield() {  # blocksim.txt: problem steps evals jacs solve_ms process_ms scd (its header matches no problem)
  awk -v p="$1" -v i="$2" '$1 == p { print $i; exit }' "$out/blocksim.txt"
}
row() { printf '%-12s %-16s %7s %8s %10s %6s\n' "$@"; }
echo
solve_runs=$repeat
[ -x "$repeat_bin" ] && solve_runs="20 in one process"
echo "Stiff solvers ($(uname -n), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)); solve ms: best of"
echo "20 (CVODE), ${SCIPY_REPEAT:-3} (SciPy), $solve_runs (blocksim) runs; whole process: best of $repeat;"
echo "evaluations: every derivative evaluation, the finite-difference Jacobians' included; scd: correct digits"
echo "against the reference"
row problem tool steps evals "solve ms" scd
row ------- ---- ----- ----- -------- ---
for p in "${problems[@]}"; do
  c=$out/cvode_plain.txt
  if [ -s "$c" ]; then
    ev=$(awk -v a="$(field "$c" "$p" "" rhs)" -v b="$(field "$c" "$p" "" rhs_dq)" 'BEGIN { print a + b }')
    row "$p" "CVODE (plain)" "$(field "$c" "$p" "" steps)" "$ev" "$(field "$c" "$p" "" solve_ms)" \
      "$(field "$c" "$p" "" scd)"
  fi
  for m in BDF Radau LSODA; do
    s=$out/scipy.txt
    [ -s "$s" ] && row "$p" "scipy $m" "$(field "$s" "$p" $m steps)" "$(field "$s" "$p" $m evals)" \
      "$(field "$s" "$p" $m solve_ms)" "$(field "$s" "$p" $m scd)"
  done
  if [ -s "$out/blocksim.txt" ]; then
    row "$p" "blocksim bdf" "$(bfield "$p" 2)" "$(bfield "$p" 3)" "$(bfield "$p" 5)" "$(bfield "$p" 7)"
    row "$p" "  whole process" "" "" "$(bfield "$p" 6)" ""
  else
    row "$p" "blocksim bdf" "n/a" "" "" ""
  fi
done

# The targets (blocksim bdf, solve against solve): bin/bench_report over these tables against section stiff
# of bench/targets.yaml (BENCH_TABLE=0: not printed, as scripts/bench.sh prints every table at its end).
if [ "${BENCH_TABLE:-1}" != 0 ]; then
  echo
  echo "Targets (blocksim bdf, solve against solve):"
  [ -n "$bdf_note" ] && echo "  not measured: $bdf_note"
  if [ -x "$build/bin/bench_report" ]; then
    "$build/bin/bench_report" --dir out/bench --section stiff || status=1
  else
    echo "stiff_bench.sh: $build/bin/bench_report not built" >&2
    status=1
  fi
fi

# The Jacobian: the blocks' partials (solver.jacobian: auto, the default where every block on a path gives
# them) against CVODE's difference quotients (jacobian: dq), on the stiff diagrams built of such blocks. Each
# row of out/bench/stiff/jacobian.txt: "problem jacobian steps evals dq_evals jacs solve_ms".
jrow() { printf '%-12s %-22s %7s %8s %9s %6s %10s\n' "$@"; }
: >"$out/jacobian.txt"
if [ -z "$bdf_note" ]; then
  jtmp=$(mktemp -d)
  for f in diagrams/stiff/heat_rod_50.yaml diagrams/examples/stiff_motor.yaml; do
    p=$(basename "$f" .yaml)
    for how in auto dq; do
      sed "s/^solver: {/solver: {jacobian: $how, /" "$f" >"$jtmp/$p.yaml"
      best="" line=""
      for _ in $(seq "$repeat"); do
        rm -rf "$jtmp/run"
        if ! "$bin" run "$jtmp/$p.yaml" --stats --out "$jtmp/run" >"$jtmp/stdout" 2>"$jtmp/stderr"; then
          echo "stiff_bench.sh: blocksim run $f (jacobian: $how) failed: $(cat "$jtmp/stderr")" >&2
          status=1
          continue 2
        fi
        secs=$(awk '$1 == "solve_seconds" { print $2 }' "$jtmp/stdout")
        best=$(minof "$best" "$(awk -v s="$secs" 'BEGIN { printf "%.3f", s * 1e3 }')")
        line=$(awk '{ v[$1] = $2 } END { print v["jacobian"], v["steps"], v["evaluations"], v["dq_evaluations"], v["jacobians"] }' "$jtmp/stdout")
      done
      echo "$p $line $best" >>"$out/jacobian.txt"
    done
  done
  rm -rf "$jtmp"
  echo
  echo "Jacobian (blocksim bdf): the blocks' partials (jacobian: auto) vs difference quotients (jacobian: dq);"
  echo "evals: every derivative evaluation, dq evals: those of the difference quotients; solve ms: best of $repeat"
  jrow problem jacobian steps evals "dq evals" jacs "solve ms"
  jrow ------- -------- ----- ----- -------- ---- --------
  while read -r p kind steps evals dq jacs ms; do
    jrow "$p" "$kind" "$steps" "$evals" "$dq" "$jacs" "$ms"
  done <"$out/jacobian.txt"
fi
echo "raw: $out/{cvode_plain,scipy,blocksim,jacobian}.txt"
exit $status
