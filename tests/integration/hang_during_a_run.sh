#!/usr/bin/env bash
# A component that is alive but makes no progress (fault injection AEROCOSIM_TEST_STALL, see
# cosim/progress.h): a controller busy-looping and a plant blocked in a call are noticed within
# about a second of lockstep.hang_after_s; the launcher names the process and its tick, stops
# the others and exits 1; the log is readable up to the hang, summary.json says failed and why,
# and no process is left. Slow work below the threshold (the sensor blocked 0.5 s at one tick,
# threshold 1.5 s) is not flagged: that run ends with exit 0 and the in-process payloads.
# Runs on the host's loopback multicast on a group and port of its own (ttl=0).
set -uo pipefail
bin=$1
src=$2
. "$(dirname "$0")/host_loopback.sh"
scenario() {  # scenario FILE HANG_AFTER_S: rc_tracking, 3 s, with that threshold
  sed 's/^duration_s: 10/duration_s: 3/' "$src/scenarios/rc_tracking.yaml" > "$1"
  printf 'lockstep:\n  hang_after_s: %s\n' "$2" >> "$1"
}
scenario "$work/hang.yaml" 1
run() {  # run NAME SCENARIO STALL: sets code
  AEROCOSIM_TEST_STALL=$3 timeout 60 "$bin/aerocosim" run "$2" --lcm-url "$url" --no-progress --out "$work/$1" \
    > "$work/$1.txt" 2>&1
  code=$?
}
# checkHang NAME COMPONENT TICK: the run failed naming COMPONENT at TICK within 1 s of the threshold.
checkHang() {
  local out="$work/$1.txt"
  [ "$code" -eq 1 ] || { cat "$out"; fail "$1: exit $code, not 1"; }
  grep -q "the $2 process (pid [0-9]*) has made no progress for .* at tick $3 " "$out" ||
    { cat "$out"; fail "$1: the $2 and tick $3 are not named"; }
  local after
  after=$(sed -n "s/.*the $2 process (pid [0-9]*) has made no progress for \([0-9.]*\) s.*/\1/p" "$out")
  awk -v a="$after" 'BEGIN { exit !(a >= 1.0 && a <= 2.0) }' || fail "$1: noticed after $after s, threshold 1 s"
  echo "$1: the $2 hung at tick $3; noticed $after s after its last heartbeat (threshold 1 s)"
  grep -q '"status": "failed"' "$work/$1/summary.json" || fail "$1: summary.json does not say failed"
  grep -q "\"reason\": \"the $2 process .*no progress" "$work/$1/summary.json" || fail "$1: summary.json gives no reason"
  "$bin/aerocosim" analyze "$work/$1" --json > "$work/$1.json" 2> /dev/null
  [ $? -eq 1 ] || fail "$1: analyze of the hung run must exit 1 (incomplete)"
  grep -q '"PLANT_STATE": [1-9]' "$work/$1.json" || fail "$1: nothing of the log is readable"
  sleep 0.5
  left && fail "$1: processes left after the hang"
  return 0
}

run spinning "$work/hang.yaml" controller@500
checkHang spinning controller 500
run blocked "$work/hang.yaml" plant@700:30
checkHang blocked plant 700

scenario "$work/slow.yaml" 1.5
run slow "$work/slow.yaml" sensor@400:0.5
[ "$code" -eq 0 ] || { cat "$work/slow.txt"; fail "a sensor 0.5 s slow at one tick (threshold 1.5 s) failed the run"; }
grep -q "blocking 0.500 s at tick 400" "$work/slow.txt" || { cat "$work/slow.txt"; fail "the slow tick was not injected"; }
"$bin/aerocosim" run "$work/slow.yaml" --inprocess --no-progress --out "$work/alone" > /dev/null 2>&1 || fail "in-process run"
"$bin/aerocosim" diff "$work/slow" "$work/alone" > /dev/null || fail "the slow run's payloads differ from the in-process run"
echo "hangs: a busy controller and a blocked plant stopped and named; slow work below the threshold left alone"
