#!/usr/bin/env bash
# Usage: tests/fuzz/run.sh SECONDS
# Configures a clang build in build-fuzz/ and runs each libFuzzer target for
# SECONDS (default 60) on a copy of its seed corpus: the hw wire decoder
# (seeds in tests/fuzz/corpus) and the trigrasp.problem/1 reader (seeds: the
# problem files in tests/data/grasp).
set -euo pipefail
SECONDS_TO_RUN=${1:-60}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${TRIGRASP_FUZZ_BUILD:-$ROOT/build-fuzz}
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DTRIGRASP_FUZZ=ON >/dev/null
cmake --build "$BUILD" --target fuzz_hw_decoder fuzz_problem -j"$(nproc)"

run() {  # target, seed directory, max input length
  local corpus="$BUILD/fuzz/corpus-$1"
  mkdir -p "$corpus"
  cp -n "$2"/* "$corpus"/ 2>/dev/null || true
  echo "== $1 for $SECONDS_TO_RUN s"
  "$BUILD/fuzz/$1" -max_total_time="$SECONDS_TO_RUN" -max_len="$3" -print_final_stats=1 "$corpus"
}
run fuzz_hw_decoder "$ROOT/tests/fuzz/corpus" 4096
run fuzz_problem "$ROOT/tests/data/grasp" 16384
