#!/usr/bin/env bash
# Usage: hw/tools/link-thread-stacks.sh PID [SECONDS] [THREAD_NAME]
# Samples the kernel stack of one thread of a running process (the window's
# "hand link" thread by default) every 2 ms for SECONDS (10), and counts
# where it was: running or sleeping in the event loop's poll, and every wait
# for the tty's input worker (__flush_work) by the system call that made it.
# Needs root (/proc/PID/task/TID/stack). docs/protocol.md, "The window's hand link".
set -euo pipefail
PID=$1
SECS=${2:-10}
NAME=${3:-hand link}
TID=""
for t in /proc/"$PID"/task/*; do
    if [ "$(cat "$t/comm")" = "$NAME" ]; then TID=${t##*/}; break; fi
done
[ -n "$TID" ] || { echo "link-thread-stacks: no thread named '$NAME' in process $PID" >&2; exit 2; }
end=$(( $(date +%s) + SECS ))
samples=0
declare -A where
while [ "$(date +%s)" -lt "$end" ]; do
    s=$(cat "/proc/$PID/task/$TID/stack" 2>/dev/null) || break
    samples=$((samples + 1))
    if grep -q __flush_work <<<"$s"; then
        via=$(grep -o -m1 -E 'n_tty_poll|n_tty_read|n_tty_write|tty_ioctl|n_tty_ioctl' <<<"$s" || echo other)
        key="flush_work via $via"
    elif grep -q -E 'do_sys_poll|do_poll|ep_poll' <<<"$s"; then
        key="poll/epoll wait"
    elif [ -z "$s" ]; then
        key="running (user space)"
    else
        key="other: $(head -1 <<<"$s" | sed 's/^\[<[0-9a-f]*>\] //')"
    fi
    where[$key]=$(( ${where[$key]:-0} + 1 ))
    sleep 0.002
done
echo "thread $TID ($NAME) of $PID: $samples samples"
for k in "${!where[@]}"; do echo "  ${where[$k]} $k"; done | sort -rn
