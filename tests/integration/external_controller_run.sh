#!/usr/bin/env bash
# A controller example of another language (examples/java, examples/python; docs/messages.md)
# in the C++ controller's place, four processes over udpm in a private network namespace
# (`aerocosim run --netns`, or its loopback fallback):
#  - in real time, skipping one command in 10: the vehicle hovers (tracking error from analyze),
#    the plant counts at least the skipped commands as deadline misses, the jitter figures are
#    in summary.json (reported, not judged);
#  - in lockstep, twice: it hovers and both runs have identical payloads (the example keeps
#    the barrier protocol, so its runs are deterministic too);
#  - in a sweep (`aerocosim sweep --controller-cmd`): every point flown by it.
# Usage: external_controller_run.sh BIN_DIR PYTHON3 'CONTROLLER COMMAND' (it prints
# "NAME: N commands sent, M skipped ..." on stderr at the end, as both examples do).
set -euo pipefail
bin=$1
python=$2
controller=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
run() {  # OUT FLAGS...: a 3 s hover with the external controller
  local out=$1
  shift
  "$bin/aerocosim" run rc_hover --set duration_s=3 --netns --no-progress --out "$work/$out" "$@" > "$work/$out.txt" 2>&1 ||
    { cat "$work/$out.txt"; fail "the $out run failed"; }
}
# summary.json KEY PATH (a.b.c) of run OUT
value() { "$python" -c "import json,sys; v=json.load(open(sys.argv[1]));
for k in sys.argv[2].split('.'): v=v[k]
print(v)" "$work/$1/summary.json" "$2"; }

run realtime --realtime --controller-cmd "$controller --skip-one-in 10"
cat "$work/realtime.txt"
skipped=$(sed -n 's/^[^:]*: [0-9]* commands sent, \([0-9]*\) skipped.*/\1/p' "$work/realtime.txt")
[ -n "$skipped" ] || fail "the controller did not report what it skipped"
[ "$skipped" -gt 100 ] || fail "only $skipped commands skipped in 3 s at 500 Hz"
[ "$(value realtime status)" = complete ] || fail "status $(value realtime status)"
[ "$(value realtime clock)" = realtime ] || fail "not a real-time run"
misses=$(value realtime realtime.deadline_misses)
[ "$misses" -ge "$skipped" ] || fail "$misses deadline misses counted, but $skipped commands were never sent"
"$python" - "$work/realtime/summary.json" << 'PY' || fail "real-time figures"
import json, math, sys
j = json.load(open(sys.argv[1]))
r = j["realtime"]
for k in ("p50", "p99", "max"):
    assert math.isfinite(r["jitter_us"][k]) and r["jitter_us"][k] >= 0, k
assert r["jitter_us"]["p50"] <= r["jitter_us"]["p99"] <= r["jitter_us"]["max"]
assert r["ticks"] > 2500 and r["commands_due"] > 1000, r
assert r["deadline_misses"] <= r["commands_due"], r
assert j["tracking_error_m"] < 0.1, "the controller lost the hover: %g m" % j["tracking_error_m"]
print("real time: tracking error %.1f mm, jitter p50/p99/max %g/%g/%g us, %d misses of %d due (%d late)" % (
    1000 * j["tracking_error_m"], r["jitter_us"]["p50"], r["jitter_us"]["p99"], r["jitter_us"]["max"],
    r["deadline_misses"], r["commands_due"], r["late_commands"]))
PY

run lockstep-a --controller-cmd "$controller"
run lockstep-b --controller-cmd "$controller"
[ "$(value lockstep-a clock)" = lockstep ] || fail "not a lockstep run"
"$python" -c "import json,sys; e=json.load(open(sys.argv[1]))['tracking_error_m']; assert e < 0.1, e; print('lockstep: tracking error %.1f mm' % (1000*e))" \
  "$work/lockstep-a/summary.json" || fail "the controller lost the hover in lockstep"
"$bin/aerocosim" diff "$work/lockstep-a" "$work/lockstep-b" || fail "two lockstep runs of the controller differ"

"$bin/aerocosim" sweep rc_hover --seeds 2 --set duration_s=1 --jobs 1 --netns --controller-cmd "$controller" \
  --out "$work/sweep" > "$work/sweep.txt" 2>&1 || { cat "$work/sweep.txt"; fail "the sweep with --controller-cmd"; }
points=0
for point in "$work"/sweep/point-*; do
  grep -q "commands sent" "$point/run.txt" || { cat "$point/run.txt"; fail "$point not flown by the controller"; }
  [ "$(value "${point#"$work"/}/run" controller_cmd)" = "$controller" ] || fail "summary.json of $point: no controller_cmd"
  points=$((points + 1))
done
[ "$points" -eq 2 ] || fail "$points sweep points instead of 2"
echo "the controller hovers in real time (misses counted), in lockstep (deterministic) and in a sweep"
