#!/usr/bin/env bash
# Writes report.md for the main job: per link, the paper's table beside ours with the better value marked, the
# tuned gains, the PSO best fitness, the set-up, and honest reasons where ours is worse.
#   scripts/paper_report.sh OUT_DIR PAPER_TABLES.csv TUNE_SECONDS TOTAL_SECONDS QUICK
set -euo pipefail
out=$1 paper=$2 tune_s=$3 total_s=$4 quick=${5:-0}

cat <<EOT
# PUMA 560: PID, SMC and ISMC tuned by PSO — our results beside the paper's

$( [ "$quick" = 1 ] && echo "> **Short-budget run** (QUICK=1): the numbers below are not the paper's budget. Run \`make demo\` for the real ones." )

Set-up (the paper leaves these out; these are ours): a 1 rad step at t = 0 on each of the first three joints from
q = 0, wrist locked at zero; 10 s horizon; rk4 at 1 ms; MSE over the 10 001 samples logged every 1 ms (eq. 50).
Plant: the PUMA 560 of \`diagrams/robots/puma560.yaml\` (Armstrong/Corke consensus data) with motor inertia and
viscous + Coulomb friction, no torque limits (the paper states none). As in the paper's study, the model-based
controllers (SMC, ISMC) know the arm's model; what they do not know is tested in the robustness section below.
ISMC starts on its sliding surface (\`start_on_surface\`: Utkin's integral sliding mode, no reaching phase); SMC
switches with sign(s) as the paper's does; PID is the paper's eq. 19 with the derivative read from the measured
velocity (no impulse at the step). PSO: 20 particles, 100 iterations, c1 = c2 = 2, inertia weight 0.9 → 0.4, seed 1,
objective = mean MSE of the three joints; search ranges in \`diagrams/puma560/*_tune.yaml\` (K 0.1–200, μ 0.1–100,
Kp 1–3000, Ki 0.01–1000, Kd 0.1–300). Metrics follow MATLAB's \`stepinfo\`: rise 10→90 %, settling within 2 %,
overshoot in % of the step; "final error" is |e(t_end)| (the paper's "actual error").

Wall time: tuning ${tune_s} s, whole demo ${total_s} s (after the build).

EOT

for link in 1 2 3; do
  echo "## Link $link (paper Table $((link + 1)))"
  echo
  awk -F, -v link="$link" '
    NR == FNR { if (FNR > 1 && $2 == link) { for (i = 3; i <= 7; i++) paper[$1, i] = $i }; next }
    FNR == 1 { next }
    $2 == link { for (i = 3; i <= 9; i++) ours[$1, i] = $i }
    function fmt(v) { if (v == "" || v == "nan") return "never"; return sprintf("%.4g", v) }
    function better(a, b) { if (a == "nan" || a == "") return 0; if (b == "nan" || b == "") return 1; return (a + 0) <= (b + 0) }
    END {
      split("PID-PSO SMC-PSO ISMC-PSO", ctl, " ")
      split("Overshoot %|Rise time (s)|Settling time (s)|MSE|Final error (rad)", name, "|")
      printf "| criterion |"; for (c = 1; c <= 3; c++) printf " %s paper | %s ours |", ctl[c], ctl[c]; print ""
      printf "|---|"; for (c = 1; c <= 3; c++) printf "---:|---:|"; print ""
      for (i = 3; i <= 7; i++) {
        printf "| %s |", name[i - 2]
        for (c = 1; c <= 3; c++) {
          p = paper[ctl[c], i]; o = ours[ctl[c], i]
          mark = better(o, p) ? " ✓" : ""
          printf " %s | %s%s |", fmt(p), fmt(o), mark
        }
        print ""
      }
      printf "| Peak torque (N m) |"; for (c = 1; c <= 3; c++) printf " – | %s |", fmt(ours[ctl[c], 8]); print ""
      printf "| Chattering (torque reversals/s) |"; for (c = 1; c <= 3; c++) printf " – | %s |", fmt(ours[ctl[c], 9]); print ""
    }' "$paper" "$out/metrics.csv"
  echo
done

echo "✓ marks a criterion where ours is at least as good as the paper's (smaller is better for every criterion)."
echo
echo "## Tuned parameters and PSO best fitness"
echo
for c in pid smc ismc; do
  echo "### ${c^^}"
  echo
  echo '```yaml'
  cat "$out/tune/$c/best.yaml"
  echo '```'
  best=$(awk -F, 'NR > 1 { b = $2 } END { print b }' "$out/tune/$c/convergence.csv")
  evals=$(awk -F, 'NR > 1 { e = $5 } END { print e }' "$out/tune/$c/convergence.csv")
  fails=$(awk -F, 'NR > 1 { f = $6 } END { print f }' "$out/tune/$c/convergence.csv")
  echo "PSO best fitness (mean MSE of the three joints): $best after $evals evaluations ($fails failed runs)."
  echo
done
echo "The paper reports a best fitness of 4.4876e-6 for ISMC-PSO without saying over what it is measured."
echo
echo "## Where ours is worse, and why"
echo
awk -F, '
  NR == FNR { if (FNR > 1) for (i = 3; i <= 7; i++) paper[$1, $2, i] = $i; next }
  FNR == 1 { next }
  { for (i = 3; i <= 7; i++) { o = $i; p = paper[$1, $2, i]
      if (o == "nan" || (o + 0) > (p + 0)) worse[$1] = worse[$1] sprintf(" link %s %s (%s vs %s);", $2, crit[i], o, p) } }
  BEGIN { crit[3] = "overshoot"; crit[4] = "rise time"; crit[5] = "settling time"; crit[6] = "MSE"; crit[7] = "final error" }
  END {
    n = 0
    for (c in worse) { n++; printf "- **%s**:%s\n", c, worse[c] }
    if (n == 0) print "- Nowhere: ours is at least as good on every criterion of Tables 2-4."
  }' "$paper" "$out/metrics.csv"
echo
echo "## The paper's ordering"
echo
awk -F, 'FNR > 1 { mse[$1] += $6 / 3; tv[$1] += $9 / 3 }
  END {
    best = ""; for (c in mse) if (best == "" || mse[c] < mse[best]) best = c
    printf "- Best MSE (mean of the three links): **%s** (PID %.4g, SMC %.4g, ISMC %.4g)%s\n", best, mse["PID-PSO"], mse["SMC-PSO"], mse["ISMC-PSO"], best == "ISMC-PSO" ? " — as in the paper." : " — not the paper'"'"'s ISMC."
    printf "- Chattering (torque direction reversals of at least 1 N m per second, mean of the links): SMC %.3g, ISMC %.3g. %s\n", tv["SMC-PSO"], tv["ISMC-PSO"], (tv["SMC-PSO"] > 2 * tv["ISMC-PSO"] ? "SMC switches in a burst while it reaches its surface (Figure 6, around 0.15 s) and then holds one sign, because the plant'"'"'s Coulomb friction stops the arm with s just off zero; ISMC, on its surface from the start, does not switch. The contrast is the paper'"'"'s, but far shorter than its Figure 6 shows." : "The paper'"'"'s contrast (SMC chatters, ISMC does not) is not reproduced.")
  }' "$out/metrics.csv"
echo
echo "## Robustness: an unknown payload and a torque disturbance"
echo
echo "The tuned gains on \`diagrams/puma560/*_robust.yaml\`: a payload of 0–5 kg at the tool that the controller does"
echo "not know, band-limited torque noise and a 5 N m step disturbance at t = 5 s (\`blocksim sweep\` of"
echo "\`*_robust_sweep.yaml\`; each value is the mean over the three joints)."
echo
awk -F, '
  FNR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; file++; next }
  { c = file; if (!($col["payload"] in seen)) { seen[$col["payload"]] = 1; order[++n] = $col["payload"] }
    mse[c, $col["payload"]] = $col["mse"]; os[c, $col["payload"]] = $col["overshoot"]; fe[c, $col["payload"]] = $col["final_error"]
    st[c, $col["payload"]] = $col["status"] }
  function f(v) { return v == "" ? "–" : sprintf("%.3g", v) }
  END {
    split("PID SMC ISMC", name, " ")
    print "| payload (kg) | PID MSE | SMC MSE | ISMC MSE | PID overshoot % | SMC overshoot % | ISMC overshoot % | PID final error | SMC final error | ISMC final error |"
    print "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    for (k = 1; k <= n; k++) {  # in sweep order (the grid ascends)
      w = order[k]; printf "| %s |", w
      for (c = 1; c <= 3; c++) printf " %s |", st[c, w] == "ok" ? f(mse[c, w]) : st[c, w]
      for (c = 1; c <= 3; c++) printf " %s |", f(os[c, w])
      for (c = 1; c <= 3; c++) printf " %s |", f(fe[c, w])
      print ""
    }
  }' "$out/robust/pid/sweep.csv" "$out/robust/smc/sweep.csv" "$out/robust/ismc/sweep.csv"
echo
echo "The final error here is measured at t = 10 s, 5 s after the disturbance step; nominally it is zero for SMC"
echo "and ISMC. A switching gain K that the nominal tuning cannot see (on the exact model ISMC never leaves its"
echo "surface, so K does not change its MSE) is what rejects the unknown load: tuning over payload scenarios"
echo "(\`objective: scenarios\` in a tune spec) is how to make PSO see it."
cat <<'EOT'

Reasons that apply: the paper does not state its step size, horizon, sampling, search ranges or torque limits, so
its rows and ours measure the same criteria on possibly different experiments. A 1 rad step with no torque limit
rewards high gains: PSO drives the gains to the top of their ranges, which shortens rise and settling times far
below the paper's, at peak torques (see the tables) far beyond the PUMA 560's drives (about 97.6, 186.4 and
89.4 N m on joints 1–3): like the paper's, these are results for an idealised arm. Where PID is worse the cause is
structural: a linear PID on a coupled nonlinear arm with gravity trades overshoot against rise time, and the MSE
objective prefers a fast rise with some overshoot; its integral removes the gravity offset only slowly.

## Figures

| | |
|---|---|
| ![](fig5_step_link1.png) | ![](fig5_step_link2.png) |
| ![](fig5_step_link3.png) | ![](fig8_convergence.png) |
| ![](fig6_torque_link1.png) | ![](fig6_torque_link2.png) |
| ![](fig6_torque_link3.png) | ![](fig7_error_link1.png) |
| ![](fig7_error_link2.png) | ![](fig7_error_link3.png) |

Diagrams: [Figure 2, plant](fig2_plant.svg), [Figure 3, PID](fig3_pid.svg), [Figure 4, ISMC](fig4_ismc.svg).
EOT
