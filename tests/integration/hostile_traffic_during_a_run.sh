#!/usr/bin/env bash
# A multi-process run while a stray program sprays malformed datagrams on every channel of its
# LCM URL (short, random, wrong fingerprints with huge seqs, other types with the run's own id,
# forged bodies, raw non-LCM datagrams, unterminated channel names), in a private network
# namespace (or on the host's loopback multicast, on a group and port of its own): the run ends with exit 0, says it ignored malformed messages, and its payloads are
# those of the undisturbed in-process run.
set -euo pipefail
bin=$1
src=$2
garbage=$3
here=$(dirname "$0")
. "$here/netns_helpers.sh"
work=$(mktemp -d)
make_netns aerocosim-hostile-$$
sed 's/^duration_s: 10/duration_s: 2/' "$src/scenarios/rc_nominal.yaml" > "$work/short.yaml"
grep -q '^duration_s: 2$' "$work/short.yaml"
# Not through a shell function: $! must be the sender itself (ip netns exec execs it), so the
# kill below stops it and nothing outlives the test.
"${netns_exec[@]}" "$garbage" "$lcm_group" "$lcm_port" 60 4000 11 > "$work/garbage.txt" 2>&1 &
g=$!
sleep 0.3
start=$(date +%s%N)
status=0
inns timeout 60 "$bin/aerocosim" run "$work/short.yaml" --lcm-url "$lcm_url" --no-progress --out "$work/run" \
  > "$work/run.txt" 2>&1 || status=$?
end=$(date +%s%N)
kill "$g" 2>/dev/null || true
wait "$g" 2>/dev/null || true
cat "$work/garbage.txt"
grep -q "run id learned" "$work/garbage.txt" || { echo "FAIL: the garbage never carried the run's id"; exit 1; }
echo "multi-process run under garbage: exit $status in $(( (end - start) / 1000000 )) ms"
cat "$work/run.txt"
[ "$status" -eq 0 ] || { echo "FAIL: the run did not end with exit 0"; exit 1; }
grep -q "ignoring a malformed message" "$work/run.txt" || { echo "FAIL: no malformed message was ever noticed"; exit 1; }
"$bin/aerocosim" run "$work/short.yaml" --inprocess --no-progress --out "$work/alone" > /dev/null
"$bin/aerocosim" diff "$work/run" "$work/alone"
