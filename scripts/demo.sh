#!/usr/bin/env bash
# The main job: two studies (`blocksim study`, README "Studies"):
#   diagrams/puma560/paper_study.yaml     the paper's idealised arm, into out/paper/
#   diagrams/puma560/real_arm_study.yaml  the real arm (drive limits, sampled control, sensors, uncertainty),
#                                         bracketed by a lower bound and the best open loop, into out/real_arm/
#   scripts/demo.sh BUILD_DIR            the full budgets
#   QUICK=1 scripts/demo.sh BUILD_DIR    each study's `quick:` budget
#   OUT=DIR ...                          output root (default out): DIR/paper, DIR/real_arm
set -euo pipefail
build=${1:-build}
root=${OUT:-out}
quick=()
if [ "${QUICK:-0}" = 1 ]; then quick=(--quick); fi
start=$(date +%s)
"$build/bin/blocksim" study diagrams/puma560/paper_study.yaml --out "$root/paper" "${quick[@]}"
"$build/bin/blocksim" study diagrams/puma560/real_arm_study.yaml --out "$root/real_arm" "${quick[@]}"
echo "make demo: both studies in $(( $(date +%s) - start )) s (after the build)"
# The README's result tables are those of docs/results/ (scripts/readme_results.py): say whether this run made
# them (a quick run has another budget, so it cannot).
if [ "${QUICK:-0}" != 1 ]; then python3 scripts/readme_results.py compare "$root"; fi
