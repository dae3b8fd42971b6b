#!/usr/bin/env bash
# Loss from outside the program: nftables in a private network namespace (or, where none can be
# made, in a table of this test's own on the host, matching only the test's own port) drops a
# random fraction of the run's datagrams, on the output hook (the kernel refuses the send: sendmsg
# fails with EPERM, as under ENOBUFS) or the input hook (silent loss). The run must end with
# exit 0 and the payloads of the loss-free in-process run, within a bounded time: never a
# deadlock, never an abort.
# Usage: nft_loss_during_a_run.sh BIN SRC HOOK(output|input) ONE_IN
set -euo pipefail
bin=$1
src=$2
hook=$3
one_in=$4
here=$(dirname "$0")
. "$here/netns_helpers.sh"
command -v nft > /dev/null || { echo "skipped: nft (Debian nftables) is not installed"; exit 77; }
work=$(mktemp -d)
make_netns aerocosim-nft-$hook-$one_in-$$
table=aerocosim_loss_$$
if [ -z "$ns" ]; then trap 'nft delete table inet "$table" 2> /dev/null || true; netns_cleanup' EXIT; fi
inns nft add table inet "$table" || { echo "skipped: nftables does not work here"; exit 77; }
inns nft add chain inet "$table" c "{ type filter hook $hook priority 0; }"
inns nft add rule inet "$table" c udp dport "$lcm_port" numgen random mod "$one_in" 0 counter drop
sed 's/^duration_s: 10/duration_s: 2/' "$src/scenarios/rc_nominal.yaml" > "$work/short.yaml"
grep -q '^duration_s: 2$' "$work/short.yaml"
start=$(date +%s%N)
status=0
inns timeout 60 "$bin/aerocosim" run "$work/short.yaml" --lcm-url "$lcm_url" --no-progress --out "$work/run" \
  > "$work/run.txt" 2>&1 || status=$?
end=$(date +%s%N)
dropped=$(inns nft list chain inet "$table" c | grep -o 'packets [0-9]*' | awk '{print $2}')
echo "$hook hook, 1 in $one_in dropped: exit $status in $(( (end - start) / 1000000 )) ms, $dropped datagrams dropped"
cat "$work/run.txt"
[ "$status" -ne 124 ] || { echo "FAIL: the run hung (killed after 60 s)"; exit 1; }
[ "$status" -eq 0 ] || { echo "FAIL: the run ended with exit $status"; exit 1; }
[ "${dropped:-0}" -gt 0 ] || { echo "FAIL: nftables dropped nothing: the test tested nothing"; exit 1; }
"$bin/aerocosim" run "$work/short.yaml" --inprocess --no-progress --out "$work/alone" > /dev/null
"$bin/aerocosim" diff "$work/run" "$work/alone"
