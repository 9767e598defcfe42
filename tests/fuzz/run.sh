#!/usr/bin/env bash
# Usage: tests/fuzz/run.sh SECONDS
# Configures a clang build in build-fuzz/, builds the hw decoder fuzzer and
# runs it for SECONDS (default 60) on a copy of the seed corpus.
set -euo pipefail
SECONDS_TO_RUN=${1:-60}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${TRIGRASP_FUZZ_BUILD:-$ROOT/build-fuzz}
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DTRIGRASP_FUZZ=ON >/dev/null
cmake --build "$BUILD" --target fuzz_hw_decoder -j"$(nproc)"
CORPUS="$BUILD/fuzz/corpus-hw-decoder"
mkdir -p "$CORPUS"
cp -n "$ROOT"/tests/fuzz/corpus/* "$CORPUS"/ 2>/dev/null || true
"$BUILD/fuzz/fuzz_hw_decoder" -max_total_time="$SECONDS_TO_RUN" -max_len=4096 -print_final_stats=1 "$CORPUS"
