#!/usr/bin/env bash
# lcm-logplayer (liblcm-bin) replays a run's log: played into LCM's file provider it writes
# every message again, byte for byte (`aerocosim diff` checks it channel by channel).
set -euo pipefail
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed 's/^duration_s: 10/duration_s: 1/' "$src/scenarios/rc_tracking.yaml" > "$work/short.yaml"
"$bin/aerocosim" run "$work/short.yaml" --inprocess --no-progress --out "$work/run" > /dev/null
mkdir -p "$work/replayed"
lcm-logplayer --speed=1000 --lcm-url="file://$work/replayed/log.lcm?mode=w" "$work/run/log.lcm"
"$bin/aerocosim" diff "$work/run" "$work/replayed"
