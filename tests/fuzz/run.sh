#!/usr/bin/env bash
# Usage: tests/fuzz/run.sh SECONDS
# Configures a clang build in build-fuzz/ and runs each libFuzzer target for
# SECONDS (default 60) on a copy of its seed corpus: the hw wire decoder
# (seeds in tests/fuzz/corpus), the DYNAMIXEL Protocol 2.0 stream decoder
# (seeds in tests/fuzz/corpus-dxl: the e-manual's example packets, stuffed
# packets, junk and cut packets), the trigrasp.problem/1 reader (seeds: the
# problem files in tests/data/grasp, and in tests/fuzz/corpus-problem the
# inputs that once failed it), and the URDF and *.hand.json readers (seeds:
# the bundled hand in assets/hands and tests/fuzz/corpus-hand).
# The seed is fixed (TRIGRASP_FUZZ_SEED, default 1) so that a CI run can be
# repeated exactly; TRIGRASP_FUZZ_SEED=0 lets libFuzzer pick one, for
# exploring beyond what CI covers.
set -euo pipefail
SECONDS_TO_RUN=${1:-60}
SEED=${TRIGRASP_FUZZ_SEED:-1}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${TRIGRASP_FUZZ_BUILD:-$ROOT/build-fuzz}
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DTRIGRASP_FUZZ=ON >/dev/null
cmake --build "$BUILD" --target fuzz_hw_decoder fuzz_dxl_decoder fuzz_problem fuzz_hand -j"$(nproc)"

run() {  # target, max input length, seed directories
  local target=$1 maxlen=$2 corpus="$BUILD/fuzz/corpus-$1" seeds
  shift 2
  mkdir -p "$corpus"
  for seeds in "$@"; do cp -n "$seeds"/* "$corpus"/ 2>/dev/null || true; done
  echo "== $target for $SECONDS_TO_RUN s, seed $SEED"
  "$BUILD/fuzz/$target" -seed="$SEED" -max_total_time="$SECONDS_TO_RUN" -max_len="$maxlen" -print_final_stats=1 \
    "$corpus"
}
# As many targets at once as there are cores, each on a core of its own for
# the whole time; each one's output is shown when it ends, and any failure
# fails the run.
JOBS=$(nproc)
status=0
pids=()
logs=()
finish() {  # waits for the running targets and shows their output
  local i
  for i in "${!pids[@]}"; do
    wait "${pids[$i]}" || status=1
    cat "${logs[$i]}"
  done
  pids=()
  logs=()
}
start() {  # like run, in the background
  local log="$BUILD/fuzz/$1.log"
  run "$@" >"$log" 2>&1 &
  pids+=($!)
  logs+=("$log")
  [ ${#pids[@]} -lt "$JOBS" ] || finish
}
start fuzz_hw_decoder 4096 "$ROOT/tests/fuzz/corpus"
start fuzz_dxl_decoder 4096 "$ROOT/tests/fuzz/corpus-dxl"
start fuzz_problem 16384 "$ROOT/tests/data/grasp" "$ROOT/tests/fuzz/corpus-problem"
start fuzz_hand 16384 "$ROOT/assets/hands" "$ROOT/tests/fuzz/corpus-hand"
finish
exit $status
