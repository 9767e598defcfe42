#!/usr/bin/env bash
# Usage: hw/tools/throughput-run.sh [BIN_DIR] [SECONDS] [RATE_HZ] [BAUD]
# Streams COMMANDs at RATE_HZ (500) at BAUD (1000000) for SECONDS (60) from
# trigrasp-cli teleop to trigrasp-handsim over a pseudo-terminal, then checks
# that neither side lost a frame and that the hand got every command sent.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BIN=${1:-$ROOT/build/bin}
SECS=${2:-60}
RATE=${3:-500}
BAUD=${4:-1000000}
WORK=$(mktemp -d)
trap 'kill "$SIM" 2>/dev/null || true; rm -rf "$WORK"' EXIT

"$BIN/trigrasp-handsim" --pty --telemetry-hz "$RATE" >"$WORK/sim.out" 2>"$WORK/sim.err" &
SIM=$!
for _ in $(seq 50); do [ -s "$WORK/sim.out" ] && break; sleep 0.1; done
PTY=$(head -1 "$WORK/sim.out")
"$BIN/trigrasp-cli" teleop --port "$PTY" --scene "$ROOT/assets/scenes/box.trigrasp.json" \
  --baud "$BAUD" --rate "$RATE" --duration "$SECS" --log "$WORK/run.csv" >"$WORK/host.out" 2>"$WORK/host.err"
kill -TERM "$SIM"
wait "$SIM" || true

host=$(cat "$WORK/host.out")
hand=$(tail -1 "$WORK/sim.err")
echo "host: $host"
echo "hand: $hand"
sent=$(sed -n 's/.*(commands \([0-9]*\),.*/\1/p' <<<"$host")
host_lost=$(sed -n 's/.*, lost \([0-9]*\),.*/\1/p' <<<"$host")
hand_cmds=$(sed -n 's/.*commands=\([0-9]*\).*/\1/p' <<<"$hand")
hand_lost=$(sed -n 's/.* lost=\([0-9]*\).*/\1/p' <<<"$hand")
bad=$(sed -n 's/.*bad_frames=\([0-9]*\).*/\1/p' <<<"$hand")
expected=$((SECS * RATE * 95 / 100))
echo "commands sent $sent (>= $expected expected), received by the hand $hand_cmds;" \
     "lost: host $host_lost, hand $hand_lost; bad frames at the hand $bad"
[ "$host_lost" = 0 ] && [ "$hand_lost" = 0 ] && [ "$bad" = 0 ] && [ "$sent" = "$hand_cmds" ] && [ "$sent" -ge "$expected" ]
echo "PASS"
