#!/usr/bin/env bash
# One-off, by hand (not part of `make demo`): does PSO do the work? For each real-arm tuning
# (diagrams/puma560/real_arm/{pid,smc,ismc}_tune.yaml) and seeds 1..5, `blocksim tune` with the spec's variant
# (inertia, the paper's), with `--variant constriction` (c1 = c2 = 2.05) and with `--variant random` (pure random
# search), all at the same budget. Writes OUT/results.csv (controller,variant,seed,best: the best objective as
# blocksim wrote it in best.yaml) and OUT/pso_comparison.md, the report: when, which commit, the budget, and the
# median, min and max over the seeds (the 3rd, 1st and 5th of the five sorted values, selected, not computed).
# It takes about an hour on two cores at the specs' budget / 5, so its report is not shipped: run it.
#   scripts/pso_comparison.sh BUILD_DIR OUT_DIR [extra blocksim tune options, e.g. --particles 10 --iterations 40]
# A run whose best.yaml exists is not repeated (rerun the script to continue after an interruption).
set -euo pipefail
build=${1:-build}
out=${2:-out/pso_comparison}
shift 2 || shift $#
extra=("$@")
seeds=(1 2 3 4 5)
controllers=(pid smc ismc)
variants=(inertia constriction random)
mkdir -p "$out"
# A private copy of the program: others may rebuild build/bin/blocksim while this runs.
bin="$out/blocksim"
# ... and of the specs and diagrams, for the same reason (kept on a rerun, so that a continued comparison runs
# what it started with).
specs="$out/specs"
if [ ! -d "$specs" ]; then
  mkdir -p "$specs"
  cp -r diagrams/puma560/real_arm diagrams/robots "$specs/"
  cp "$build/bin/blocksim" "$bin"
  echo "# $(date -u +%Y-%m-%dT%H:%MZ) git $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- diagrams/puma560/real_arm diagrams/robots || echo ' (real_arm/ or robots/ modified)')" > "$out/log.txt"
  echo "# $bin tune $specs/real_arm/C_tune.yaml --out $out/C/V/seedS --seed S --variant V --no-plot ${extra[*]}" >> "$out/log.txt"
fi
for c in "${controllers[@]}"; do
  for v in "${variants[@]}"; do
    for s in "${seeds[@]}"; do
      dir="$out/$c/$v/seed$s"
      if [ -f "$dir/best.yaml" ]; then continue; fi
      mkdir -p "$out/$c/$v"
      t0=$(date +%s)
      "$bin" tune "$specs/real_arm/${c}_tune.yaml" --out "$dir" --seed "$s" --variant "$v" \
        --no-plot "${extra[@]}" > "$dir.txt" 2> "$dir.err"
      echo "$c $v seed $s: $(head -1 "$dir.txt") ($(( $(date +%s) - t0 )) s)" | tee -a "$out/log.txt"
    done
  done
done
# The best objective of each run, as blocksim printed it in best.yaml ("# objective X").
echo "controller,variant,seed,best" > "$out/results.csv"
for c in "${controllers[@]}"; do
  for v in "${variants[@]}"; do
    for s in "${seeds[@]}"; do
      best=$(sed -n 's/^# objective //p' "$out/$c/$v/seed$s/best.yaml")
      echo "$c,$v,$s,$best" >> "$out/results.csv"
    done
  done
done
# Median, min and max of the five seeds: the 3rd, 1st and 5th sorted value (a selection, no arithmetic).
{
  echo "# Does PSO do the work? Inertia PSO, constriction PSO and random search on the real-arm tunings"
  echo
  echo "Written by \`scripts/pso_comparison.sh\`; the run's first lines (when, which commit, the command):"
  echo
  sed -n 's/^# /    /p' "$out/log.txt"
  echo
  echo "Each real-arm tuning (\`diagrams/puma560/real_arm/{pid,smc,ismc}_tune.yaml\`) with seeds 1-5 and three"
  echo "variants at the same budget: **inertia**, the specs' own (w 0.9 -> 0.4, c1 = c2 = 2); **constriction**"
  echo "(Clerc-Kennedy, chi = 0.7298, c1 = c2 = 2.05); **random**, pure random search (every evaluation a fresh"
  echo "uniform sample of the box, log scale where a tunable has \`scale: log\`). Extra options: ${extra[*]:-none}."
  echo "The best objective over the seeds (smaller is better; the tuner's objective over its scenarios, not the"
  echo "report's per-link metrics); median, min and max are the 3rd, 1st and 5th sorted values; per run in"
  echo "\`results.csv\`."
  echo
  echo "| controller | variant | median best | min | max |"
  echo "|---|---|---|---|---|"
  for c in "${controllers[@]}"; do
    for v in "${variants[@]}"; do
      sorted=$(grep "^$c,$v," "$out/results.csv" | cut -d, -f4 | sort -g)
      [ "$(echo "$sorted" | wc -l)" -eq 5 ] || { echo "error: $c $v: not five runs" >&2; exit 1; }
      echo "| $c | $v | $(echo "$sorted" | sed -n 3p) | $(echo "$sorted" | sed -n 1p) | $(echo "$sorted" | sed -n 5p) |"
    done
  done
} > "$out/pso_comparison.md"
cat "$out/pso_comparison.md"
