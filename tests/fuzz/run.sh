#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (-fsanitize=fuzzer,address,undefined) and runs each for
# FUZZ_SECONDS: the diagram loader, seeded with every diagram in diagrams/ and tests/bad_inputs/ (copied at run
# time), then the CSV reader (csv_fuzzer), seeded with every CSV file there.
#   tests/fuzz/run.sh [BUILD_DIR] [SECONDS]        (make fuzz FUZZ_SECONDS=60)
# Exit 0: no crash found, or clang/libFuzzer is not installed (a SKIPPED line says so). Exit 1: the fuzzer
# found a crash, leak, sanitizer error, uncaught exception or timeout; the input is in BUILD_DIR/fuzz/artifacts/.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-build-fuzz-clang}
SECONDS_TO_RUN=${2:-60}
CXX_FUZZ=${CXX_FUZZ:-clang++}

skip() { echo "fuzz: SKIPPED: $1"; exit 0; }
command -v "$CXX_FUZZ" >/dev/null 2>&1 || skip "$CXX_FUZZ not found (install clang to fuzz)"
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
printf '#include <cstdint>\n#include <cstddef>\nextern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n' >"$probe/p.cpp"
"$CXX_FUZZ" -fsanitize=fuzzer,address,undefined "$probe/p.cpp" -o "$probe/p" >/dev/null 2>&1 ||
  skip "$CXX_FUZZ cannot link -fsanitize=fuzzer,address,undefined (libFuzzer runtime missing)"

gen=()
command -v ninja >/dev/null 2>&1 && gen=(-G Ninja)
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD" "${gen[@]}" -DCMAKE_CXX_COMPILER="$CXX_FUZZ" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DBLOCKSIM_FUZZ=ON -DBLOCKSIM_TESTS=OFF -DBLOCKSIM_BENCH=OFF >/dev/null
fi
cmake --build "$BUILD" --target diagram_fuzzer csv_fuzzer -j "${JOBS:-2}"

work="$BUILD/fuzz"
mkdir -p "$work/corpus" "$work/seed" "$work/artifacts"
# Seeds are copied fresh each run (diagrams change); the corpus folder keeps what earlier runs learnt.
rm -f "$work/seed"/*
n=0
while IFS= read -r -d '' f; do
  cp "$f" "$work/seed/$(echo "$f" | tr '/' '_')"
  n=$((n + 1))
done < <(find diagrams tests/bad_inputs -name '*.yaml' -size -1024k -print0)
echo "fuzz: $n seed files, running for ${SECONDS_TO_RUN} s"

# -timeout: one input may take at most 20 s (a hang is a finding); leaks are findings too (LeakSanitizer).
set +e
"$BUILD/bin/diagram_fuzzer" "$work/corpus" "$work/seed" \
  -dict=tests/fuzz/diagram.dict -max_total_time="$SECONDS_TO_RUN" -timeout=20 -rss_limit_mb=2048 \
  -max_len=65536 -artifact_prefix="$work/artifacts/" -print_final_stats=1 2>&1 | tee "$work/last_run.log" |
  grep -vE '^#[0-9]+[[:space:]]+(NEW|REDUCE|pulse)|^[[:space:]]+NEW_FUNC'
status=${PIPESTATUS[0]}
set -e
if [ "$status" -ne 0 ]; then
  echo "fuzz: FAILED (exit $status); reproduce with: $BUILD/bin/diagram_fuzzer $work/artifacts/<file>"
  exit 1
fi
echo "fuzz: diagrams OK, no crash in ${SECONDS_TO_RUN} s"

# The CSV reader: its own corpus, seeds and dictionary-free run (the inputs are short lines of numbers).
mkdir -p "$work/csv_corpus" "$work/csv_seed"
rm -f "$work/csv_seed"/*
while IFS= read -r -d '' f; do
  # The first byte picks the reader's options (csv_fuzzer.cpp: "0" % 3 == 0, …): each seed once per kind.
  for k in 0 1 2; do
    { printf '%s' "$k"; cat "$f"; } >"$work/csv_seed/$k$(echo "$f" | tr '/' '_')"
  done
done < <(find diagrams tests/bad_inputs -name '*.csv' -size -1024k -print0)
set +e
"$BUILD/bin/csv_fuzzer" "$work/csv_corpus" "$work/csv_seed" \
  -max_total_time="$SECONDS_TO_RUN" -timeout=20 -rss_limit_mb=2048 -max_len=65536 \
  -artifact_prefix="$work/artifacts/csv_" -print_final_stats=1 2>&1 | tee "$work/last_csv_run.log" |
  grep -vE '^#[0-9]+[[:space:]]+(NEW|REDUCE|pulse)|^[[:space:]]+NEW_FUNC'
status=${PIPESTATUS[0]}
set -e
if [ "$status" -ne 0 ]; then
  echo "fuzz: FAILED (exit $status); reproduce with: $BUILD/bin/csv_fuzzer $work/artifacts/csv_<file>"
  exit 1
fi
echo "fuzz: OK, no crash in ${SECONDS_TO_RUN} s per target"
