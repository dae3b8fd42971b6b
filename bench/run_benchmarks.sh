#!/usr/bin/env bash
# Prints the speed figures: component micro-benchmarks, then the real-time factor of the
# RC tracking and omni MAV scenarios in one process (memq://) and as four processes (udpm://, private
# network namespace, root). Run on an idle machine after building (build/).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/build/bin"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin/bench_aerocosim"
echo
rtf() { grep -o '"real_time_factor": [0-9.e+-]*' "$1/summary.json" | awk '{printf "%.1f", $2}'; }
for i in 1 2 3; do
  "$bin/aerocosim" run "$root/scenarios/rc_tracking.yaml" --inprocess --no-progress --out "$out/in$i" > /dev/null 2>&1
  echo "in-process (memq://) rc_tracking 10 s, run $i: $(rtf "$out/in$i")x real time"
done
for design in 1 2; do
  "$bin/aerocosim" run "$root/scenarios/omni_pjd$design.yaml" --inprocess --no-progress --out "$out/omni$design" > /dev/null 2>&1
  echo "in-process (memq://) omni_pjd$design 130 s: $(rtf "$out/omni$design")x real time"
done
if [ "$(id -u)" -eq 0 ]; then
  for i in 1 2 3; do
    "$bin/aerocosim" run "$root/scenarios/rc_tracking.yaml" --netns --no-progress --out "$out/multi$i" > /dev/null 2>&1
    echo "multi-process (udpm://, 4 processes) rc_tracking 10 s, run $i: $(rtf "$out/multi$i")x real time"
  done
else
  echo "multi-process: skipped (needs root for the network namespace)"
fi
