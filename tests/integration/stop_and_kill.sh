#!/usr/bin/env bash
# A component stopped mid-run, SIGTERM to the launcher, SIGKILL to the launcher: the run ends
# within seconds, says what happened, leaves a readable log and summary.json, and no process
# of it is left behind. Runs on the host's loopback multicast on a group and port of its own.
set -uo pipefail
bin=$1
src=$2
. "$(dirname "$0")/host_loopback.sh"
sed 's/^duration_s: 10/duration_s: 30/' "$src/scenarios/rc_tracking.yaml" > "$work/long.yaml"
start() {  # a paced run (real time), so it is still running when the test acts
  "$bin/aerocosim" run "$work/long.yaml" --lcm-url "$url" --pace 1 --no-progress --out "$work/$1" > "$work/$1.txt" 2>&1 &
  launcher=$!
  for _ in $(seq 100); do pgrep -f "aerocosim-controller.*lcm-url $url" > /dev/null && break; sleep 0.05; done
  sleep 1
}
waitExit() {  # waits at most $1 s for the launcher; sets code to its exit code
  for _ in $(seq $(($1 * 20))); do kill -0 "$launcher" 2> /dev/null || break; sleep 0.05; done
  kill -0 "$launcher" 2> /dev/null && fail "the launcher is still running after $1 s"
  wait "$launcher"
  code=$?
}

# 1. SIGSTOP of one component: noticed, named, everything stopped.
start stopped
kill -STOP "$(pgrep -f "aerocosim-controller.*lcm-url $url")"
waitExit 5
[ "$code" -ne 0 ] || fail "a stopped controller gave exit 0"
grep -q "controller process .* is stopped" "$work/stopped.txt" || { cat "$work/stopped.txt"; fail "the controller is not named"; }
grep -q '"status": "failed"' "$work/stopped/summary.json" || fail "summary.json does not say failed"
sleep 0.5; left && fail "processes left after the stopped run"

# 2. SIGTERM to the launcher: exit 143, log flushed and readable, nothing left.
start term
kill -TERM "$launcher"
waitExit 5
[ "$code" -eq 143 ] || fail "SIGTERM gave exit $code, not 143"
grep -q '"status": "stopped"' "$work/term/summary.json" || fail "summary.json does not say stopped"
"$bin/aerocosim" analyze "$work/term" > "$work/term-analysis.txt" 2>&1
[ $? -eq 1 ] || fail "analyze of a stopped run must exit 1 (incomplete)"
grep -q "INCOMPLETE: the log ends at tick" "$work/term-analysis.txt" || { cat "$work/term-analysis.txt"; fail "analyze does not say the run is incomplete"; }
grep -q '"complete": false' "$work/term/summary.json" || fail "summary.json does not say incomplete"
sleep 0.5; left && fail "processes left after SIGTERM"

# 3. SIGKILL to the launcher: its components follow it.
start killed
kill -KILL "$launcher"
wait "$launcher" 2> /dev/null
for _ in $(seq 60); do left || break; sleep 0.05; done
left && fail "components outlived a killed launcher"
# 4. SIGKILL of the logger: the run stops naming it; the log it flushed is readable up to then.
start logger
kill -KILL "$(pgrep -f "aerocosim-logger.*lcm-url $url")"
waitExit 5
[ "$code" -ne 0 ] || fail "a killed logger gave exit 0"
grep -q "the logger process" "$work/logger.txt" || { cat "$work/logger.txt"; fail "the logger is not named"; }
"$bin/aerocosim" analyze "$work/logger" --json > "$work/logger.json" 2> /dev/null
grep -q '"PLANT_STATE": [1-9]' "$work/logger.json" || fail "nothing of the killed logger's log is readable"
sleep 0.5; left && fail "processes left after the logger was killed"
echo "stopped component, SIGTERM and SIGKILL to the launcher, killed logger: all handled"
