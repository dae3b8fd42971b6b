#!/usr/bin/env bash
# `aerocosim animate` seen as a person sees it: the rigid and the elastic throw side by side, the
# page loaded in headless Chromium from file:// (nothing fetched, no script error, every panel
# drawn: <body data-status="ready">), and screenshots at two times that differ where the vehicle
# moved (the later one kept in ARTIFACTS/animate.png). Bad input exits 2, writing nothing.
# Usage: animate_in_chromium.sh BIN_DIR ARTIFACTS_DIR
set -euo pipefail
bin=$1
artifacts=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
browser=$(command -v chromium || command -v chromium-browser || true)
[ -n "$browser" ] || fail "chromium is not installed (apt-get install chromium; scripts/setup.sh installs it)"
command -v compare > /dev/null || fail "ImageMagick's compare is not installed (scripts/setup.sh installs imagemagick)"

for run in rc_throw ec_throw; do
  "$bin/aerocosim" -q run "$run" --inprocess --out "$work/$run" || fail "the $run run"
done
"$bin/aerocosim" animate "$work/rc_throw" "$work/ec_throw" --out "$work/page" || fail "animate"
page="$work/page/index.html"
if grep -q -E 'src="https?:|href="https?:' "$page"; then fail "the page loads something from the network"; fi
url="file://$page"
flags=(--headless --no-sandbox --hide-scrollbars --enable-unsafe-swiftshader --use-angle=swiftshader
       --virtual-time-budget=5000 --window-size=1240,460)
"$browser" "${flags[@]}" --enable-logging=stderr --v=0 --dump-dom "$url#t=0.3" > "$work/dom.html" 2> "$work/console.txt" ||
  fail "chromium could not load the page"
status=$(grep -o 'data-status="[^"]*"' "$work/dom.html" | head -1)
[ "$status" = 'data-status="ready"' ] || { grep -i console "$work/console.txt" | tail -5; fail "the page says $status"; }
grep -o 'data-renderer="[^"]*"' "$work/dom.html" | head -1
if grep -E 'Uncaught|Failed to load|ERR_FILE_NOT_FOUND' "$work/console.txt"; then fail "the page reported an error"; fi
[ "$(grep -o '<canvas' "$work/dom.html" | wc -l)" -eq 2 ] || fail "not one panel per run"
for t in 0.3 1.8; do
  "$browser" "${flags[@]}" --screenshot="$work/t$t.png" "$url#t=$t" > /dev/null 2>&1 || fail "screenshot at $t s"
done
# Pixels that differ between the frame at 0.3 s and at 1.8 s (the vehicles flew on, the objects
# were thrown): many, not a clock's digits.
differ=$(compare -metric AE -fuzz 5% "$work/t0.3.png" "$work/t1.8.png" null: 2>&1 || true)
echo "pixels that differ between 0.3 s and 1.8 s: $differ"
[ "${differ%%.*}" -gt 2000 ] 2> /dev/null || fail "the frames at 0.3 s and 1.8 s look alike ($differ pixels differ)"
mkdir -p "$artifacts"
cp "$work/t1.8.png" "$artifacts/animate.png"

# Bad input: not a run, an output that exists; nothing written.
if "$bin/aerocosim" animate "$work/nothing" --out "$work/page2" 2> "$work/err.txt"; then fail "animate of no run"; fi
grep -q "not a run directory" "$work/err.txt" || fail "no reason given: $(cat "$work/err.txt")"
[ ! -e "$work/page2" ] || fail "something was written for a bad input"
set +e
"$bin/aerocosim" animate "$work/rc_throw" --out "$work/page" 2> "$work/err.txt"
code=$?
set -e
[ "$code" -eq 2 ] || fail "an existing --out: exit $code, not 2"
echo "the animation plays in headless Chromium: two frames differ, nothing failed to load"
