#!/usr/bin/env bash
# The main job: PSO tunes PID, SMC and ISMC on the PUMA 560 (first three links), the tuned diagrams are run and
# measured, and out/paper/ gets the metrics, the report beside the paper's Tables 2-4, and Figures 2-8.
#   scripts/demo.sh BUILD_DIR            the paper's budgets (20 particles x 100 iterations per controller)
#   QUICK=1 scripts/demo.sh BUILD_DIR    a short budget (the acceptance test in `make test` uses it)
#   FULL=1 ...                           also the paper's 18-gain six-joint PID tuning
set -euo pipefail
build=${1:-build}
bin="$build/bin/blocksim"
src=diagrams/puma560
out=${OUT:-out/paper}
tune_args=()
if [ "${QUICK:-0}" = 1 ]; then tune_args=(--particles 4 --iterations 2); fi
mkdir -p "$out"
start=$(date +%s.%N)

controllers=(pid smc ismc)
declare -A label=([pid]=PID-PSO [smc]=SMC-PSO [ismc]=ISMC-PSO [pid_6dof]=PID-PSO-6DOF)
[ "${FULL:-0}" = 1 ] && controllers+=(pid_6dof)

for c in "${controllers[@]}"; do
  echo "== tuning ${label[$c]} ($src/${c}_tune.yaml)" >&2
  "$bin" tune "$src/${c}_tune.yaml" --out "$out/tune/$c" "${tune_args[@]}" > "$out/tune_$c.txt"
  "$bin" run "$src/$c.yaml" --params "$out/tune/$c/best.yaml" --out "$out/runs/$c" --quiet
done
tuned=$(date +%s.%N)

# Robustness (the paper's future work): the tuned gains over payloads of 0-5 kg the controller does not know,
# with a torque disturbance (diagrams/puma560/*_robust_sweep.yaml).
for c in pid smc ismc; do
  "$bin" sweep "$src/${c}_robust_sweep.yaml" --params "$out/tune/$c/best.yaml" --out "$out/robust/$c" --quiet
done

# Metrics per controller and link: step metrics of q_i against q_i_ref, torque metrics of tau_i.
metrics="$out/metrics.csv"
echo "controller,link,overshoot_pct,rise_time_s,settling_time_s,mse,final_error,peak_torque_nm,chattering" > "$metrics"
for c in pid smc ismc; do
  "$bin" metrics "$out/runs/$c/joints.csv" --columns q1 q2 q3 > "$out/runs/$c/joint_metrics.csv"
  "$bin" metrics "$out/runs/$c/torque.csv" --torque tau1 tau2 tau3 > "$out/runs/$c/torque_metrics.csv" 2>/dev/null
  # Chattering: direction reversals of the torque per second, counting a reversal once the torque has come back
  # at least 1 N m from its last extreme (smaller wiggles are not felt). Sign switching reverses every few
  # samples; a smooth torque almost never, and an initial transient, however tall, adds one or two.
  awk -F, 'NR == 1 { print "column,reversals_per_s"; next }
    { for (j = 2; j <= 4; j++) { v = $j + 0
        if (NR == 2) { ext[j] = v; dir[j] = 0; continue }
        if (dir[j] >= 0 && v > ext[j]) { ext[j] = v; if (dir[j] == 0 && v - first[j] >= 1) dir[j] = 1 }
        else if (dir[j] <= 0 && v < ext[j]) { ext[j] = v; if (dir[j] == 0 && first[j] - v >= 1) dir[j] = -1 }
        else if (dir[j] > 0 && ext[j] - v >= 1) { r[j]++; dir[j] = -1; ext[j] = v }
        else if (dir[j] < 0 && v - ext[j] >= 1) { r[j]++; dir[j] = 1; ext[j] = v } }
      if (NR == 2) for (j = 2; j <= 4; j++) first[j] = $j + 0
      t_end = $1 }
    END { for (j = 2; j <= 4; j++) printf "tau%d,%.6g\n", j - 1, (t_end > 0 ? r[j] / t_end : 0) }' \
    "$out/runs/$c/torque.csv" > "$out/runs/$c/chattering.csv"
  awk -F, -v c="${label[$c]}" '
    FNR == 1 { for (i = 1; i <= NF; i++) col[FILENAME, $i] = i; next }
    FILENAME ~ /joint_metrics/ { j = substr($1, 2); os[j] = $col[FILENAME, "overshoot_pct"]; rt[j] = $col[FILENAME, "rise_time_s"];
                                 st[j] = $col[FILENAME, "settling_time_s"]; ms[j] = $col[FILENAME, "mse"]; fe[j] = $col[FILENAME, "final_error"] }
    FILENAME ~ /torque_metrics/ { j = substr($1, 4); pk[j] = $col[FILENAME, "peak_abs"] }
    FILENAME ~ /chattering/ { ch[substr($1, 4)] = $2 }
    END { for (j = 1; j <= 3; j++) print c "," j "," os[j] "," rt[j] "," st[j] "," ms[j] "," fe[j] "," pk[j] "," ch[j] }
  ' "$out/runs/$c/joint_metrics.csv" "$out/runs/$c/torque_metrics.csv" "$out/runs/$c/chattering.csv" >> "$metrics"
done

# Figures 5-8 (gnuplot through `blocksim plot`) and 2-4 (Graphviz through `blocksim graph`).
r="$out/runs"
for j in 1 2 3; do
  "$bin" plot "$r/pid/joints.csv" "$r/smc/joints.csv" "$r/ismc/joints.csv" "$r/ismc/joints.csv" \
    --columns "q$j" "q$j" "q$j" "q${j}_ref" --labels PID-PSO SMC-PSO ISMC-PSO reference \
    --title "Figure 5: step response, link $j" --ylabel "q$j [rad]" -o "$out/fig5_step_link$j.png"
  # The first second, at the scale of the switching gain: an unlimited model-based controller opens with a
  # spike of kN m that would flatten everything else.
  "$bin" plot "$r/smc/torque.csv" "$r/ismc/torque.csv" --columns "tau$j" --labels SMC-PSO ISMC-PSO \
    --xrange 0:1 --yrange -600:600 --title "Figure 6: torque, link $j (first second)" --ylabel "tau$j [N m]" \
    -o "$out/fig6_torque_link$j.png"
  "$bin" plot "$r/pid/error.csv" "$r/smc/error.csv" "$r/ismc/error.csv" --columns "e$j" \
    --labels PID-PSO SMC-PSO ISMC-PSO --title "Figure 7: error, link $j" --ylabel "e$j [rad]" -o "$out/fig7_error_link$j.png"
done
# `blocksim plot` draws scope files (first column t); the convergence logs are put in that shape.
for c in pid smc ismc; do
  awk -F, 'NR == 1 { print "t,best"; next } { print $1 "," $2 }' "$out/tune/$c/convergence.csv" > "$out/tune/$c/convergence_t.csv"
done
"$bin" plot "$out/tune/pid/convergence_t.csv" "$out/tune/smc/convergence_t.csv" "$out/tune/ismc/convergence_t.csv" \
  --columns best --labels PID-PSO SMC-PSO ISMC-PSO --xlabel iteration --ylabel "best objective (MSE)" \
  --title "Figure 8: PSO convergence" -o "$out/fig8_convergence.png"
"$bin" graph "$src/pid.yaml" -o "$out/fig3_pid.svg"
"$bin" graph "$src/ismc.yaml" -o "$out/fig4_ismc.svg"
"$bin" graph "$src/plant_open_loop.yaml" -o "$out/fig2_plant.svg"
end=$(date +%s.%N)

tune_s=$(awk -v a="$start" -v b="$tuned" 'BEGIN { printf "%.1f", b - a }')
total_s=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
scripts/paper_report.sh "$out" "$src/paper_tables.csv" "$tune_s" "$total_s" "${QUICK:-0}" > "$out/report.md"

echo
column -t -s, "$metrics" 2>/dev/null || cat "$metrics"
echo
echo "tuning: ${tune_s} s, whole demo: ${total_s} s (after the build)"
echo "wrote $out/metrics.csv, $out/report.md, $out/fig*.png, $out/fig*.svg"
