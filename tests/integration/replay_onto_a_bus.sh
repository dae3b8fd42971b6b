#!/usr/bin/env bash
# `aerocosim replay` publishes a run's log onto a private bus (a network namespace with
# loopback multicast, or this host's loopback multicast at a group of the test's own): an
# listener there (aerocosim-test-listener) hears every message byte for byte, all channels and a --channels subset;
# the log's timing is kept (scaled by --speed); URLs that could leave the host are refused.
# Usage: replay_onto_a_bus.sh BIN_DIR PYTHON3 LISTENER
set -euo pipefail
bin=$1
python=$2
listener=$3
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
source "$here/netns_helpers.sh"
make_netns "aerocosim-replay-$$"
export PYTHONPATH="$bin/../python"
fail() { echo "FAIL: $*"; exit 1; }

"$bin/aerocosim" run rc_tracking --inprocess --no-progress --set duration_s=0.5 --out "$work/run" > /dev/null 2>&1 ||
  fail "the run to replay"

# Replays onto the test's bus with a logger listening; $1: file it hears into, then replay's options.
replay_heard() {
  local heard=$1
  shift
  "${netns_exec[@]}" "$listener" "$lcm_url" "$heard" 2> "$work/listener.txt" &
  local logger=$!
  for _ in $(seq 100); do grep -qs listening "$work/listener.txt" && break; sleep 0.05; done
  inns "$bin/aerocosim" replay "$work/run" --lcm-url "$lcm_url" "$@" 2> "$work/replay.txt" ||
    { cat "$work/replay.txt"; kill -INT "$logger"; fail "replay $*"; }
  sleep 0.5  # the last datagrams reached the logger
  kill -INT "$logger"
  wait "$logger" || true
  cat "$work/replay.txt"
}

replay_heard "$work/all.lcm" --speed 1
"$python" "$here/events_equal.py" "$work/run/log.lcm" "$work/all.lcm" || fail "not every message heard byte for byte"

replay_heard "$work/sensors.lcm" --speed 1 --channels 'SENSOR_.*|RUN_META'
"$python" "$here/events_equal.py" "$work/run/log.lcm" "$work/sensors.lcm" 'SENSOR_.*|RUN_META' ||
  fail "--channels: not exactly the sensors and RUN_META"
grep -q "left out by --channels" "$work/replay.txt" || fail "no count of the channels left out"

# As fast as possible, into LCM's file provider (a udpm listener's subscription queue, 30
# messages by default in liblcm, cannot take a whole log at once; a file can).
"$bin/aerocosim" replay "$work/run" --speed 0 --lcm-url "file://$work/fast.lcm?mode=w" 2> "$work/replay.txt" ||
  { cat "$work/replay.txt"; fail "replay --speed 0 into a file"; }
cat "$work/replay.txt"
"$python" "$here/events_equal.py" "$work/run/log.lcm" "$work/fast.lcm" || fail "--speed 0: not every message"

# Timing: speed 1 takes the log's span (0.5 s), speed 4 a quarter of it.
wall_of() { sed -n 's/.*s of log in \([0-9.]*\) s.*/\1/p' "$work/replay.txt"; }
inns "$bin/aerocosim" replay "$work/run" --lcm-url "$lcm_url" --speed 1 2> "$work/replay.txt"
w1=$(wall_of)
inns "$bin/aerocosim" replay "$work/run" --lcm-url "$lcm_url" --speed 4 2> "$work/replay.txt"
w4=$(wall_of)
echo "wall time at speed 1: $w1 s, at speed 4: $w4 s (log span 0.5 s)"
awk -v a="$w1" -v b="$w4" 'BEGIN { exit !(a >= 0.49 && a < 0.8 && b >= 0.12 && b < 0.35) }' ||
  fail "replay timing: $w1 s at speed 1, $w4 s at speed 4, for 0.5 s of log"

# Never off the host unless asked: each refused with exit 2 before anything is sent.
expect_refused() {
  local code=0
  "$bin/aerocosim" replay "$work/run" "$@" > "$work/refused.txt" 2>&1 || code=$?
  [ "$code" -eq 2 ] || { cat "$work/refused.txt"; fail "replay $* exited $code, not 2"; }
}
expect_refused --lcm-url "udpm://239.255.76.67:7667?ttl=2"
grep -q "allow-routed" "$work/refused.txt" || fail "ttl=2 refusal does not name --allow-routed"
expect_refused --lcm-url "memq://"
expect_refused --lcm-url "tcpq://192.0.2.1:7700"
expect_refused --speed -1
expect_refused --channels '('
code=0
"$bin/aerocosim" replay "$work/nothing" > "$work/refused.txt" 2>&1 || code=$?
[ "$code" -eq 2 ] && grep -q "no log here" "$work/refused.txt" || fail "a directory without a log: exit $code"
code=0
inns "$bin/aerocosim" replay "$work/run" --lcm-url "$lcm_url" --channels 'NO_SUCH' > "$work/refused.txt" 2>&1 || code=$?
[ "$code" -eq 1 ] && grep -q "no event" "$work/refused.txt" || fail "no matching channel: exit $code"
echo "replay: every message byte for byte, timing kept, off-host URLs refused"
