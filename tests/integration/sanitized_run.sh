#!/usr/bin/env bash
# Under AddressSanitizer + UBSan (scripts/sanitize.sh): a short multi-process run (four processes
# over udpm, in a private network namespace or the launcher's host-loopback fallback), its
# analysis, the payload comparison with the in-process run, and every log reader on a truncated
# and on a corrupted copy of the log. The sanitizers end a process at its first report
# (ASAN_OPTIONS / UBSAN_OPTIONS halt_on_error, set by ctest); the outputs are searched for
# reports as well, so one printed by a component the launcher then stopped still fails the test.
set -uo pipefail
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; for f in "$work"/*.txt; do echo "--- $f"; tail -40 "$f"; done; exit 1; }
run() {  # run NAME EXPECTED_CODE CMD...: the output goes to NAME.txt
  local name=$1 want=$2
  shift 2
  "$@" > "$work/$name.txt" 2>&1
  local code=$?
  [ "$code" -eq "$want" ] || fail "$name: exit $code, expected $want ($*)"
}
sed 's/^duration_s: 10/duration_s: 1/' "$src/scenarios/rc_tracking.yaml" > "$work/short.yaml"
run multiprocess 0 "$bin/aerocosim" run "$work/short.yaml" --netns --no-progress --out "$work/mp"
run inprocess 0 "$bin/aerocosim" run "$work/short.yaml" --inprocess --no-progress --out "$work/in"
run diff 0 "$bin/aerocosim" diff "$work/mp" "$work/in"
run analyze 0 "$bin/aerocosim" analyze "$work/mp" --json
# The log readers on a log cut in the middle of an event, and on one with bytes overwritten
# (event lengths, channel names, payloads): no crash, no report; incomplete logs exit 1.
size=$(stat -c %s "$work/mp/log.lcm")
mkdir "$work/cut" "$work/flipped"
head -c $((size / 2 + 13)) "$work/mp/log.lcm" > "$work/cut/log.lcm"
cp "$work/mp/log.lcm" "$work/flipped/log.lcm"
for offset in 40 1000 $((size / 3)) $((size / 2)) $((size - 100)); do
  printf '\xff\x7f\x00\xff' | dd of="$work/flipped/log.lcm" bs=1 seek="$offset" conv=notrunc status=none
done
run analyze-cut 1 "$bin/aerocosim" analyze "$work/cut"
run export-cut 1 "$bin/aerocosim" export "$work/cut" --out "$work/cut.csv"
run compare-cut 1 "$bin/aerocosim" compare "$work/in" "$work/cut"
run diff-cut 1 "$bin/aerocosim" diff "$work/in" "$work/cut"
for tool in analyze export diff; do
  case $tool in
    analyze) "$bin/aerocosim" analyze "$work/flipped" > "$work/flipped-$tool.txt" 2>&1 ;;
    export) "$bin/aerocosim" export "$work/flipped" --out "$work/flipped.csv" > "$work/flipped-$tool.txt" 2>&1 ;;
    diff) "$bin/aerocosim" diff "$work/in" "$work/flipped" > "$work/flipped-$tool.txt" 2>&1 ;;
  esac
  code=$?
  [ "$code" -le 2 ] || fail "$tool of a corrupted log: exit $code (a crash?)"
  [ "$tool" = analyze ] || [ "$code" -ne 0 ] || fail "$tool of a corrupted log says all is well"
done
# Two runs in one log, and one run's log twice over: every reader takes one run, each message once.
mkdir "$work/mixed" "$work/twice"
cat "$work/mp/log.lcm" "$work/in/log.lcm" > "$work/mixed/log.lcm"
cat "$work/in/log.lcm" "$work/in/log.lcm" > "$work/twice/log.lcm"
run analyze-mixed 0 "$bin/aerocosim" analyze "$work/mixed"
run info-mixed 0 "$bin/aerocosim" info "$work/mixed"
run export-twice 0 "$bin/aerocosim" export "$work/twice" --out "$work/twice.csv"
run diff-twice 0 "$bin/aerocosim" diff "$work/in" "$work/twice"
# An event length of 0x7fffffff (the data length of the second event): skipped, never allocated.
first=$((28 + $(head -c 24 "$work/in/log.lcm" | tail -c 4 | od -An -tu1 | awk '{print $4}') + \
        $(head -c 28 "$work/in/log.lcm" | tail -c 4 | od -An -tu1 | awk '{print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4}')))
mkdir "$work/huge"
cp "$work/in/log.lcm" "$work/huge/log.lcm"
printf '\x7f\xff\xff\xff' | dd of="$work/huge/log.lcm" bs=1 seek=$((first + 24)) conv=notrunc status=none
for tool in analyze info; do
  "$bin/aerocosim" "$tool" "$work/huge" > "$work/huge-$tool.txt" 2>&1
  code=$?
  [ "$code" -le 2 ] || fail "$tool of a log with an event length of 0x7fffffff: exit $code (a crash?)"
done
if grep -l -E "Sanitizer|runtime error:" "$work"/*.txt; then fail "sanitizer report (see above)"; fi
echo "sanitized: multi-process run, analysis, diff, and log readers on cut, corrupted, mixed and doubled logs: no reports"
