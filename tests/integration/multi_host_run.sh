#!/usr/bin/env bash
# Multi-host: one run split over two "hosts", two private network namespaces joined by a veth
# pair with multicast routed over it (ttl=1 crosses the one hop; nothing leaves the namespaces).
# Plant and logger run in host A, sensor and controller in host B, each half launched by its own
# `aerocosim run --components ... --run-id ID`; the log on A has exactly the payloads of the
# one-process run. Skipped (77) where the namespaces cannot be made (not root, no veth).
# SCENARIO and the two hosts' components may be given: a split controller's reference on A with
# the plant and its law on B puts the bus between them.
#   multi_host_run.sh BIN SRC [SCENARIO A_COMPONENTS B_COMPONENTS]
set -euo pipefail
bin=$1
src=$2
scenario=${3:-rc_tracking}
on_a=${4:-plant,logger}
on_b=${5:-sensor,controller}
work=$(mktemp -d)
host_a=aerocosim-host-a-$$
host_b=aerocosim-host-b-$$
pids=()
cleanup() {  # never fails: every half stopped, both namespaces (and so the veth pair) removed
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2> /dev/null || true; done
  ip netns del "$host_a" 2> /dev/null || true
  ip netns del "$host_b" 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
skip() { echo "SKIP: $1: a multi-host run needs two network namespaces joined by a veth pair"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "not root"
ip netns add "$host_a" 2> /dev/null || skip "ip netns add failed"
ip netns add "$host_b" 2> /dev/null || skip "ip netns add failed"
ip link add veth-a netns "$host_a" type veth peer name veth-b netns "$host_b" 2> /dev/null || skip "no veth pair"
for side in a b; do
  ns_var=host_$side
  ns=${!ns_var}
  addr=10.203.0.$([ $side = a ] && echo 1 || echo 2)
  ip netns exec "$ns" ip link set lo up
  ip netns exec "$ns" ip addr add "$addr/30" dev "veth-$side"
  ip netns exec "$ns" ip link set "veth-$side" up multicast on
  ip netns exec "$ns" ip route add 224.0.0.0/4 dev "veth-$side"
done
url="udpm://239.255.76.67:7667?ttl=1&recv_buf_size=4194304"
run_id=$(( (RANDOM << 30 | RANDOM << 15 | RANDOM) + 1 ))
sed 's/^duration_s: 10/duration_s: 1/' "$src/scenarios/$scenario.yaml" > "$work/short.yaml"
ip netns exec "$host_a" "$bin/aerocosim" run "$work/short.yaml" --components "$on_a" --run-id "$run_id" \
  --lcm-url "$url" --no-progress --out "$work/a" > "$work/a.txt" 2>&1 &
pids+=($!)
ip netns exec "$host_b" "$bin/aerocosim" run "$work/short.yaml" --components "$on_b" --run-id "$run_id" \
  --lcm-url "$url" --no-progress --out "$work/b" > "$work/b.txt" 2>&1 &
pids+=($!)
status=0
wait "${pids[0]}" || { echo "host A ($on_a) failed:"; cat "$work/a.txt"; status=1; }
wait "${pids[1]}" || { echo "host B ($on_b) failed:"; cat "$work/b.txt"; status=1; }
pids=()
[ "$status" -eq 0 ] || exit 1
cat "$work/a.txt" "$work/b.txt"
# Host B's share left no log; host A's log holds every channel, and the one-host run's payloads.
[ ! -e "$work/b/log.lcm" ] || { echo "host B wrote a log, but its logger runs on host A"; exit 1; }
grep -q '"components"' "$work/b/summary.json"
"$bin/aerocosim" run "$work/short.yaml" --inprocess --no-progress --out "$work/one" > /dev/null
"$bin/aerocosim" diff "$work/a" "$work/one"
# The datagrams did cross the veth pair (the only way between the namespaces).
rx=$(ip netns exec "$host_b" cat /sys/class/net/veth-b/statistics/rx_packets)
[ "$rx" -gt 1000 ] || { echo "host B received only $rx packets on veth-b"; exit 1; }
echo "multi-host run: identical payloads; $rx packets crossed into host B"
