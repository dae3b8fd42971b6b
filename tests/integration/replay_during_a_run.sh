#!/usr/bin/env bash
# An earlier log of the very same scenario and seed replayed onto the bus while a run goes on
# (lcm-logplayer, at speed): its messages carry another launch's run id, so they are ignored
# and counted; the run ends with exit 0 and exactly the payloads it has alone.
set -uo pipefail
bin=$1
src=$2
command -v lcm-logplayer > /dev/null || { echo "skipped: no lcm-logplayer"; exit 77; }
work=$(mktemp -d)
url="udpm://239.255.$((RANDOM % 200 + 20)).$((RANDOM % 200 + 20)):$((RANDOM % 20000 + 30000))"  # ttl 0
cleanup() { pkill -KILL -f "lcm-url[= ]$url" 2> /dev/null; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
sed 's/^duration_s: 10/duration_s: 2/' "$src/scenarios/rc_tracking.yaml" > "$work/short.yaml"
"$bin/aerocosim" run "$work/short.yaml" --inprocess --no-progress --out "$work/earlier" > /dev/null 2>&1 || fail "first run"
"$bin/aerocosim" run "$work/short.yaml" --lcm-url "$url" --pace 1 --no-progress --out "$work/live" > "$work/live.txt" 2>&1 &
live=$!
sleep 0.3
lcm-logplayer --lcm-url="$url" --speed=4 "$work/earlier/log.lcm" > /dev/null 2>&1
wait "$live" || { cat "$work/live.txt"; fail "the run under replay failed"; }
grep -q "ignoring messages of another run" "$work/live.txt" || { cat "$work/live.txt"; fail "the replay never reached the run"; }
"$bin/aerocosim" run "$work/short.yaml" --inprocess --no-progress --out "$work/alone" > /dev/null 2>&1 || fail "run alone"
"$bin/aerocosim" diff "$work/live" "$work/alone" || fail "payloads changed under replay"
"$bin/aerocosim" diff "$work/live" "$work/earlier" || fail "not even the earlier run's payloads"
echo "replay of an earlier log during a run: ignored, payloads unchanged"
