#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz/ with clang (-fsanitize=fuzzer,address,undefined), one per format
# the program reads, and runs each for its share of FUZZ_SECONDS, seeded with the shipped files of its kind and
# the bad-input corpus (copied at run time).
#   tests/fuzz/run.sh [BUILD_DIR] [SECONDS]        (make fuzz FUZZ_SECONDS=60)
# Exit 0: no crash found, or clang/libFuzzer is not installed (a SKIPPED line says so). Exit 1: a fuzzer found
# a crash, leak, sanitizer error, uncaught exception or timeout; the input is in BUILD_DIR/fuzz/TARGET/artifacts/.
# Every target runs even when an earlier one failed, and each ends in one "fuzz: TARGET: ..." line.
set -euo pipefail
shopt -s globstar nullglob
cd "$(dirname "$0")/../.."
BUILD=${1:-build-fuzz-clang}
SECONDS_TO_RUN=${2:-60}
CXX_FUZZ=${CXX_FUZZ:-clang++}

# The targets: name, share of the time, dictionary (under tests/fuzz/), seed files (globs, ** spans folders).
# The shares are weights: a target gets SECONDS * share / (sum of shares). Diagrams and tune specs get more,
# as they reach the most code (a spec loads its diagram and builds its Contexts); a parameter file is applied
# to two diagrams (2), a checkpoint is one small line format (1). The shares sum to 15, so the default 60 s
# splits exactly: 12 12 8 8 8 8 4. Adding a target is one line here and one in CMakeLists.txt (BLOCKSIM_FUZZ).
targets=(
  "diagram_fuzzer     3 diagram.dict   diagrams/**/*.yaml tests/bad_inputs/*.yaml tests/bad_inputs/sub/*.yaml tests/fuzz/fixtures/pd_mass.yaml"
  "tune_spec_fuzzer   3 tune_spec.dict diagrams/**/*_tune.yaml diagrams/**/*_sweep.yaml tests/fuzz/fixtures/*_tune.yaml tests/fuzz/fixtures/*_sweep.yaml tests/bad_inputs/tune/*.yaml"
  "study_fuzzer       2 study.dict     diagrams/**/*_study.yaml tests/fuzz/fixtures/*_study.yaml tests/bad_inputs/study/*.yaml diagrams/**/*_tables.csv tests/fuzz/fixtures/*_reference.csv tests/fuzz/seeds/study/*"
  "robot_file_fuzzer  2 robot.dict     diagrams/robots/*.yaml tests/bad_inputs/robots/*.yaml"
  "csv_fuzzer         2 csv.dict       tests/fuzz/seeds/csv/*.csv diagrams/**/*.csv tests/fuzz/fixtures/*.csv tests/bad_inputs/data/*.csv"
  "params_fuzzer      2 params.dict    tests/fuzz/seeds/params/*.yaml"
  "checkpoint_fuzzer  1 checkpoint.dict tests/fuzz/seeds/checkpoint/*.txt"
)

skip() { echo "fuzz: SKIPPED: $1"; exit 0; }
command -v "$CXX_FUZZ" >/dev/null 2>&1 || skip "$CXX_FUZZ not found (install clang to fuzz)"
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
printf '#include <cstdint>\n#include <cstddef>\nextern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n' >"$probe/p.cpp"
"$CXX_FUZZ" -fsanitize=fuzzer,address,undefined "$probe/p.cpp" -o "$probe/p" >/dev/null 2>&1 ||
  skip "$CXX_FUZZ cannot link -fsanitize=fuzzer,address,undefined (libFuzzer runtime missing)"

names=()
total_share=0
for t in "${targets[@]}"; do
  read -r name share _ <<<"$t"
  names+=("$name")
  total_share=$((total_share + share))
done

gen=()
command -v ninja >/dev/null 2>&1 && gen=(-G Ninja)
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD" "${gen[@]}" -DCMAKE_CXX_COMPILER="$CXX_FUZZ" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DBLOCKSIM_FUZZ=ON -DBLOCKSIM_TESTS=OFF -DBLOCKSIM_BENCH=OFF >/dev/null
fi
cmake --build "$BUILD" --target "${names[@]}" -j "${JOBS:-2}"

failed=()
for t in "${targets[@]}"; do
  read -r name share dict seeds <<<"$t"
  seconds=$((SECONDS_TO_RUN * share / total_share))
  [ "$seconds" -ge 1 ] || seconds=1
  work="$BUILD/fuzz/$name"
  mkdir -p "$work/corpus" "$work/seed" "$work/artifacts"
  # Seeds are copied fresh each run (the shipped files change); the corpus folder keeps what earlier runs
  # learnt. $seeds is split and globbed on purpose.
  rm -f "$work/seed"/*
  n=0
  # shellcheck disable=SC2086
  for f in $seeds; do
    if [ ! -f "$f" ] || [ "$(stat -c %s "$f")" -ge 1048576 ]; then continue; fi
    cp "$f" "$work/seed/$(echo "$f" | tr '/' '_')"
    n=$((n + 1))
  done
  echo "fuzz: $name: $n seed files, running for ${seconds} s"
  # -timeout: one input may take at most 20 s (a hang is a finding); leaks are findings too (LeakSanitizer).
  set +e
  "$BUILD/bin/$name" "$work/corpus" "$work/seed" \
    -dict="tests/fuzz/$dict" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
    -max_len=65536 -artifact_prefix="$work/artifacts/" -print_final_stats=1 2>&1 | tee "$work/last_run.log" |
    grep -vE '^#[0-9]+[[:space:]]+(NEW|REDUCE|pulse)|^[[:space:]]+NEW_FUNC'
  status=${PIPESTATUS[0]}
  set -e
  if [ "$status" -ne 0 ]; then
    echo "fuzz: $name: FAILED (exit $status); reproduce with: $BUILD/bin/$name $work/artifacts/<file>"
    failed+=("$name")
  else
    echo "fuzz: $name: OK, no crash in ${seconds} s"
  fi
done
if [ "${#failed[@]}" -ne 0 ]; then
  echo "fuzz: FAILED: ${failed[*]}"
  exit 1
fi
echo "fuzz: OK, no crash in ${SECONDS_TO_RUN} s over ${#names[@]} targets"
