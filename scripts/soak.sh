#!/usr/bin/env bash
# Soak: long and repeated runs with flat memory. Not in the default suite (about 10 minutes on
# two cores); run it after a build: bash scripts/soak.sh [BUILD_DIR] [SIM_SECONDS] [RUNS]
#  1. one multi-process run of scenarios/rc_tracking.yaml for SIM_SECONDS (default 600, ten
#     minutes of simulated time) on the host's loopback multicast (a group and port of its own,
#     ttl=0): the resident memory (VmRSS) of each of the four processes, sampled every second,
#     is printed at the start and at 10 %, 50 % and 100 % of the run; it fails if any process grows by more than
#     8 MB from the 10 % mark (the bus histories, 4096 messages a channel, fill up before it) to
#     the end, or if the run does not complete with exit 0;
#  2. RUNS (default 500) in-process runs of 1 s, one after the other in one process
#     (soak_inprocess: the launcher's own in-process path, log and analysis each time, a new
#     seed each run): fails if its memory grows by more than 8 MB from the first run to the last.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
build=${1:-build}
sim_s=${2:-600}
runs=${3:-500}
bound_kb=8192
cmake --build "$build" -j2 --target aerocosim aerocosim-plant aerocosim-sensor aerocosim-controller \
  aerocosim-logger soak_inprocess > /dev/null
bin=$build/bin
work=$(mktemp -d)
bus="udpm://239.255.$((RANDOM % 200 + 20)).$((RANDOM % 200 + 20)):$((RANDOM % 20000 + 30000))"
url="$bus?ttl=0&recv_buf_size=4194304"
pattern="lcm-url $bus"  # the processes of this run (no regex characters in it, unlike $url)
trap 'pkill -KILL -f "$pattern" 2> /dev/null || true; rm -rf "$work"' EXIT
status=0

sed "s/^duration_s: 10\$/duration_s: $sim_s/" scenarios/rc_tracking.yaml > "$work/long.yaml"
grep -q "^duration_s: $sim_s\$" "$work/long.yaml"
echo "soak 1: $sim_s s of simulated time, four processes"
start=$(date +%s)
"$bin/aerocosim" run "$work/long.yaml" --lcm-url "$url" --no-progress --out "$work/long" > "$work/long.txt" 2>&1 &
launcher=$!
: > "$work/rss.txt"
while kill -0 "$launcher" 2> /dev/null; do
  for c in plant sensor controller logger; do
    pid=$(pgrep -f "aerocosim-$c .*$pattern" | head -1 || true)
    [ -n "$pid" ] || continue
    rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$pid/status" 2> /dev/null || true)
    [ -n "$rss" ] && echo "$(date +%s) $c $rss" >> "$work/rss.txt"
  done
  sleep 1
done
code=0
wait "$launcher" || code=$?
wall=$(($(date +%s) - start))
tail -12 "$work/long.txt"
if [ "$code" -ne 0 ]; then echo "soak 1: FAIL: the run ended with exit $code"; status=1; fi
for c in plant sensor controller logger; do
  awk -v c="$c" -v bound="$bound_kb" 'BEGIN { n = 0 }
    $2 == c { t[n] = $1; r[n] = $3; n++ }
    END {
      if (n < 10) { printf "  %-10s too few samples (%d)\n", c, n; exit 1 }
      a = r[int(n * 0.1)]; m = r[int(n * 0.5)]; e = r[n - 1]
      printf "  %-10s RSS at start %6d kB, 10%% %6d kB, 50%% %6d kB, end %6d kB: growth from 10%% %d kB (bound %d kB) %s\n",
             c, r[0], a, m, e, e - a, bound, (e - a <= bound) ? "flat" : "GROWS"
      exit !(e - a <= bound)
    }' "$work/rss.txt" || status=1
done
echo "soak 1: $wall s of wall time"

echo "soak 2: $runs in-process runs of 1 s in one process"
sed 's/^duration_s: 10$/duration_s: 1/' scenarios/rc_tracking.yaml > "$work/short.yaml"
start=$(date +%s)
code=0
"$bin/soak_inprocess" "$work/short.yaml" "$runs" "$work/inprocess" "$bound_kb" > /dev/null 2> "$work/inprocess.txt" ||
  code=$?
grep "^soak_inprocess" "$work/inprocess.txt" || tail -20 "$work/inprocess.txt"
[ "$code" -eq 0 ] || { echo "soak 2: FAIL (exit $code)"; status=1; }
echo "soak 2: $(($(date +%s) - start)) s of wall time"
[ "$status" -eq 0 ] && echo "soak: memory flat, every run complete" || echo "soak: FAILED"
exit "$status"
