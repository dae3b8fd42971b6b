#!/usr/bin/env bash
# lcm-logplayer replays a run's log: recorded again by lcm-logger (both from liblcm-bin)
# inside a private network namespace, it holds the same messages, byte for byte.
set -euo pipefail
bin=$1
src=$2
if [ "$(id -u)" -ne 0 ]; then echo "skipped: needs root for a network namespace"; exit 77; fi
work=$(mktemp -d)
ns=aerocosim-replay-$$
cleanup() { ip netns del "$ns" 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
sed 's/^duration_s: 10/duration_s: 1/' "$src/scenarios/rc_tracking.yaml" > "$work/short.yaml"
"$bin/aerocosim" run "$work/short.yaml" --inprocess --no-progress --out "$work/run" > /dev/null
ip netns add "$ns"
ip netns exec "$ns" ip link set lo up
ip netns exec "$ns" ip link set lo multicast on
ip netns exec "$ns" ip route add 224.0.0.0/4 dev lo
mkdir -p "$work/replayed"
url='udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304'
ip netns exec "$ns" lcm-logger --quiet --lcm-url="$url" "$work/replayed/log.lcm" &
logger=$!
sleep 1
ip netns exec "$ns" lcm-logplayer --speed=5 --lcm-url="$url" "$work/run/log.lcm"
sleep 1
kill -INT "$logger"
wait "$logger" || true
"$bin/aerocosim" diff "$work/run" "$work/replayed"
