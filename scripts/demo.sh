#!/usr/bin/env bash
# The main job is the study diagrams/puma560/paper_study.yaml (`blocksim study`, README "Studies"); this wrapper
# keeps the old entry points:
#   scripts/demo.sh BUILD_DIR            the paper's budgets (20 particles x 100 iterations per controller)
#   QUICK=1 scripts/demo.sh BUILD_DIR    the study's `quick:` budget (the acceptance test in `make test` uses it)
#   OUT=DIR ...                          output folder (default out/paper)
set -euo pipefail
build=${1:-build}
args=(--out "${OUT:-out/paper}")
if [ "${QUICK:-0}" = 1 ]; then args+=(--quick); fi
exec "$build/bin/blocksim" study diagrams/puma560/paper_study.yaml "${args[@]}"
