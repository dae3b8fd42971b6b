#!/usr/bin/env bash
# How the cost of a run grows (docs/performance.md, "How the cost grows"): rc_tracking at plant
# rates of 1, 2 and 5 kHz in one process and as four processes, then the four processes with
# 0, 1, 2 and 4 extra programs on the bus that read every channel (lcm-logger, as someone
# recording or watching a run does). Prints real-time factors, wall ms per sim second and the
# processes' wake-ups per sim second. Run after building (build/), as root for the network
# namespaces (elsewhere the host's loopback multicast, on a group and port of its own).
# Usage: bench/cost_growth.sh [SIM_SECONDS]   (default 4)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/build/bin"
seconds=${1:-4}
. "$root/tests/integration/netns_helpers.sh"
make_netns aerocosim-growth-$$
work=$(mktemp -d)

# A run, quiet; its messages only if it fails.
run() {
  "$@" > /dev/null 2> "$work/stderr" || { cat "$work/stderr"; exit 1; }
}

# rtf, wall ms per sim s, wake-ups per sim s (multi-process only) of a run directory.
figures() {
  python3 - "$1/summary.json" "$seconds" << 'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
rtf = j["real_time_factor"]
wake = sum(p["wakeups"] for p in j.get("processes", {}).values()) / float(sys.argv[2])
print(f"{rtf:7.1f}x {1000 / rtf:8.1f} ms/sim s" + (f" {wake:9.0f} wake-ups/sim s" if "processes" in j else ""))
EOF
}

echo "rc_tracking, $seconds s, by plant rate (controller 500 Hz, sensors at their rates):"
for hz in 1000 2000 5000; do
  set_rate=(--set "rates.plant_hz=$hz" --set "duration_s=$seconds" --no-progress --seed 7)
  run "$bin/aerocosim" run "$root/scenarios/rc_tracking.yaml" --inprocess "${set_rate[@]}" --out "$work/in$hz"
  run inns "$bin/aerocosim" run "$root/scenarios/rc_tracking.yaml" --lcm-url "$lcm_url" "${set_rate[@]}" \
    --out "$work/multi$hz"
  echo "  $hz Hz  in-process $(figures "$work/in$hz")   four processes $(figures "$work/multi$hz")"
done

echo "rc_tracking, $seconds s, four processes and N lcm-logger processes reading every channel:"
for n in 0 1 2 4; do
  pids=()
  for i in $(seq 1 "$n"); do
    "${netns_exec[@]}" lcm-logger --lcm-url="$lcm_url" --quiet "$work/observer$n-$i.lcm" > /dev/null 2>&1 &
    pids+=($!)
  done
  sleep 0.5
  run inns "$bin/aerocosim" run "$root/scenarios/rc_tracking.yaml" --lcm-url "$lcm_url" --set "duration_s=$seconds" \
    --no-progress --seed 7 --out "$work/obs$n"
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2> /dev/null || true; done
  echo "  N = $n  $(figures "$work/obs$n")"
done
