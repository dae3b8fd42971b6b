#!/usr/bin/env bash
# Halves of one split run (`--components`, one `--run-id`) launched with different scenarios
# (rc_tracking for plant and logger, omni_pjd1 for sensor and controller): both halves stop
# before tick 0 with a message naming the difference, neither says complete, no half waits for
# its timeout. One private network namespace with loopback multicast (or the launcher's
# fallback on the host's loopback, ttl=0).
#   split_run_scenarios_must_agree.sh BIN SRC
set -uo pipefail
bin=$1
src=$2
work=$(mktemp -d)
# shellcheck source=netns_helpers.sh
source "$(dirname "$0")/netns_helpers.sh"
make_netns "aerocosim-split-$$"
run_id=$(( (RANDOM << 30 | RANDOM << 15 | RANDOM) + 1 ))
sed 's/^duration_s: 10/duration_s: 1/' "$src/scenarios/rc_tracking.yaml" > "$work/rc.yaml"
start=$(date +%s)
inns "$bin/aerocosim" run "$work/rc.yaml" --components plant,logger --run-id "$run_id" --lcm-url "$lcm_url" \
  --no-progress --out "$work/a" > "$work/a.txt" 2>&1 &
a=$!
inns "$bin/aerocosim" run omni_pjd1 --components sensor,controller --run-id "$run_id" --lcm-url "$lcm_url" \
  --no-progress --out "$work/b" > "$work/b.txt" 2>&1 &
b=$!
wait $a
code_a=$?
wait $b
code_b=$?
took=$(($(date +%s) - start))
echo "--- plant and logger (exit $code_a):"; cat "$work/a.txt"
echo "--- sensor and controller (exit $code_b):"; cat "$work/b.txt"
fail() { echo "FAIL: $*"; exit 1; }
[ "$code_a" -ne 0 ] || fail "the plant's half exited 0"
[ "$code_b" -ne 0 ] || fail "the sensor's and controller's half exited 0"
grep -q "runs scenario" "$work/a.txt" || fail "the plant's half does not say which scenarios differ"
grep -q "omni_pjd1 (omni_mav)" "$work/a.txt" || fail "the plant's half does not name the other scenario"
grep -q "first difference at line" "$work/b.txt" || fail "the other half does not name the first difference"
! grep -q '"status": "complete"' "$work/a/summary.json" 2> /dev/null || fail "the plant's half says complete"
! grep -q '"status": "complete"' "$work/b/summary.json" 2> /dev/null || fail "the other half says complete"
[ "$took" -lt 30 ] || fail "took $took s: a half waited for a timeout"
echo "split run of two scenarios: both halves stopped in $took s, naming the difference"
