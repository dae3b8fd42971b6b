#!/usr/bin/env bash
# Where no private network namespace can be made (here: root without CAP_SYS_ADMIN, as in an
# unprivileged container), `aerocosim run --netns` says so once and runs on the host's loopback
# multicast, on a group and port of its own (ttl=0), with the in-process payloads.
set -euo pipefail
bin=$1
src=$2
if [ "$(id -u)" -ne 0 ]; then echo "skipped: needs root to drop a capability"; exit 77; fi
command -v setpriv > /dev/null || { echo "skipped: no setpriv"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed 's/^duration_s: 10/duration_s: 1/' "$src/scenarios/rc_tracking.yaml" > "$work/short.yaml"
setpriv --bounding-set -sys_admin --inh-caps=-sys_admin \
  "$bin/aerocosim" run "$work/short.yaml" --netns --no-progress --out "$work/fallback" > "$work/out.txt" 2>&1 ||
  { cat "$work/out.txt"; exit 1; }
grep -q "no private network namespace" "$work/out.txt" || { echo "no fallback warning:"; cat "$work/out.txt"; exit 1; }
[ "$(grep -c "no private network namespace" "$work/out.txt")" -eq 1 ] || { echo "more than one warning"; exit 1; }
grep -q '"mode": "multiprocess"' "$work/fallback/summary.json"
"$bin/aerocosim" run "$work/short.yaml" --inprocess --no-progress --out "$work/in" > /dev/null
"$bin/aerocosim" diff "$work/fallback" "$work/in"
