#!/usr/bin/env bash
# `aerocosim export --format mcap` read back by the format's official reader (@mcap/core, from
# npm, pinned in tests/node/package-lock.json and installed into NODE_DIR by the test fixture
# Node.InstallTheFormatsOfficialReaders): a PVTOL and an omni run, each checked against
# `aerocosim info` and `aerocosim export --csv` (tests/node/check_mcap_export.mjs). Then what a
# user can get wrong: an existing --out (exit 2, untouched), no --out (exit 2), a directory
# that is no run (exit 1, nothing written).
# usage: mcap_export_read_by_mcap_core.sh BIN_DIR NODE_DIR SOURCE_DIR
set -euo pipefail
bin=$1 node_dir=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for run in "rc_tracking 1" "omni_pjd2 0.5"; do
  set -- $run
  name=$1 seconds=$2
  "$bin/aerocosim" run "$src/scenarios/$name.yaml" --inprocess --no-progress --set duration_s=$seconds \
    --out "$work/$name" > /dev/null
  "$bin/aerocosim" export "$work/$name" --format mcap --out "$work/$name.mcap"
  "$bin/aerocosim" export "$work/$name" --csv "$work/$name.csv"
  "$bin/aerocosim" info "$work/$name" --json > "$work/$name.info.json"
  echo "== $name"
  NODE_PATH="$node_dir/node_modules" node "$node_dir/check_mcap_export.mjs" "$work/$name.mcap" \
    "$work/$name.info.json" "$work/$name.csv"
done

expect_exit() {  # expect_exit CODE WHAT COMMAND...
  local want=$1 what=$2 got=0
  shift 2
  "$@" > "$work/out.txt" 2>&1 || got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL $what: exit $got, not $want"; cat "$work/out.txt"; exit 1
  fi
  echo "ok   $what (exit $got: $(head -c 200 "$work/out.txt" | tr '\n' ' '))"
}
cp "$work/rc_tracking.mcap" "$work/before.mcap"
expect_exit 2 "an --out that exists" "$bin/aerocosim" export "$work/rc_tracking" --format mcap --out "$work/rc_tracking.mcap"
cmp "$work/rc_tracking.mcap" "$work/before.mcap"
expect_exit 2 "no --out" "$bin/aerocosim" export "$work/rc_tracking" --format mcap
mkdir "$work/empty"
expect_exit 1 "a directory that is no run" "$bin/aerocosim" export "$work/empty" --format mcap --out "$work/none.mcap"
[ ! -e "$work/none.mcap" ] || { echo "FAIL: none.mcap was written"; exit 1; }
echo "all checks held"
