#!/usr/bin/env bash
# Two multi-process runs on the same LCM URL (one private network namespace, or the host's
# loopback multicast on a group and port of this test's own where none can be made): each drops the
# other's messages by run id, so both finish with exactly the payloads they have alone.
# With the same seed twice (twin launches of one command) the run ids still differ: every
# launch gets its own, so twins keep apart too and come out identical.
#   concurrent_runs_share_a_bus.sh BIN SRC [SEED_A SEED_B]
set -euo pipefail
bin=$1
src=$2
seed_a=${3:-7}
seed_b=${4:-8}
here=$(dirname "$0")
. "$here/netns_helpers.sh"
work=$(mktemp -d)
make_netns aerocosim-shared-$$
sed 's/^duration_s: 10/duration_s: 1/' "$src/scenarios/rc_tracking.yaml" > "$work/short.yaml"
inns "$bin/aerocosim" run "$work/short.yaml" --lcm-url "$lcm_url" --seed "$seed_a" --no-progress --out "$work/a" \
  > "$work/a.txt" 2>&1 &
a=$!
inns "$bin/aerocosim" run "$work/short.yaml" --lcm-url "$lcm_url" --seed "$seed_b" --no-progress --out "$work/b" \
  > "$work/b.txt" 2>&1 &
b=$!
status=0
wait "$a" || { echo "run a failed:"; cat "$work/a.txt"; status=1; }
wait "$b" || { echo "run b failed:"; cat "$work/b.txt"; status=1; }
[ "$status" -eq 0 ] || exit 1
grep -q "ignoring messages of another run" "$work/a.txt" "$work/b.txt" || { echo "the runs never met on the bus"; exit 1; }
"$bin/aerocosim" run "$work/short.yaml" --seed "$seed_a" --inprocess --no-progress --out "$work/a-alone" > /dev/null
"$bin/aerocosim" run "$work/short.yaml" --seed "$seed_b" --inprocess --no-progress --out "$work/b-alone" > /dev/null
"$bin/aerocosim" diff "$work/a" "$work/a-alone"
"$bin/aerocosim" diff "$work/b" "$work/b-alone"
if [ "$seed_a" = "$seed_b" ]; then "$bin/aerocosim" diff "$work/a" "$work/b"; fi
