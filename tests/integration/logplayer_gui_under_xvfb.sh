#!/usr/bin/env bash
# `aerocosim logplayer-gui` under a virtual X server (Debian xvfb): LCM's log player window
# comes up (Debian's lcm-logplayer-gui dies on Java 17's refusal of -Xincgc), is screenshotted
# into ARTIFACT_DIR/logplayer-gui.png, and plays the run's channels chosen by --channels onto
# the test's private bus, where a listener hears exactly those, byte for byte.
# Usage: logplayer_gui_under_xvfb.sh BIN_DIR PYTHON3 LISTENER ARTIFACT_DIR
set -euo pipefail
bin=$1
python=$2
listener=$3
artifacts=$4
here=$(cd "$(dirname "$0")" && pwd)
for tool in Xvfb xwininfo import java; do
  command -v "$tool" > /dev/null || { echo "skipped: no $tool (scripts/setup.sh installs xvfb, x11-utils, imagemagick, default-jre)"; exit 77; }
done
work=$(mktemp -d)
source "$here/netns_helpers.sh"
make_netns "aerocosim-gui-$$"
xvfb=""
gui=""
logger=""
stop_all() {
  for p in $gui $logger $xvfb; do kill "$p" 2> /dev/null || true; done
  netns_cleanup
}
trap stop_all EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$bin/aerocosim" run rc_tracking --inprocess --no-progress --set duration_s=0.5 --out "$work/run" > /dev/null 2>&1 ||
  fail "the run to play"

# A display of the test's own, away from the low numbers desktops and other tools take; another
# number if that one is in use (Xvfb then exits at once).
for _ in 1 2 3 4 5; do
  display=":$((100 + RANDOM % 800))"
  Xvfb "$display" -screen 0 800x600x24 -nolisten tcp 2> "$work/xvfb.txt" &
  xvfb=$!
  export DISPLAY=$display
  # Accepting clients where the player runs (in the namespace X is reached by its socket file).
  for _ in $(seq 200); do
    inns xwininfo -root > /dev/null 2>&1 && break
    kill -0 "$xvfb" 2> /dev/null || break
    sleep 0.05
  done
  kill -0 "$xvfb" 2> /dev/null && break
done
inns xwininfo -root > /dev/null 2> "$work/xwininfo.txt" ||
  { cat "$work/xvfb.txt" "$work/xwininfo.txt"; ls -la /tmp/.X11-unix; fail "X display $DISPLAY not reachable"; }

"${netns_exec[@]}" "$listener" "$lcm_url" "$work/heard.lcm" 2> "$work/listener.txt" &
logger=$!
for _ in $(seq 100); do grep -qs listening "$work/listener.txt" && break; sleep 0.05; done
played='PLANT_STATE|TICK|RUN_META'
"${netns_exec[@]}" "$bin/aerocosim" logplayer-gui "$work/run" --lcm-url "$lcm_url" --channels "$played" > "$work/gui.txt" 2>&1 &
gui=$!
for _ in $(seq 200); do
  xwininfo -name LogPlayer > /dev/null 2>&1 && break
  kill -0 "$gui" 2> /dev/null || { cat "$work/gui.txt"; fail "the log player died"; }
  sleep 0.1
done
xwininfo -name LogPlayer > /dev/null 2>&1 || { cat "$work/gui.txt"; fail "no LogPlayer window after 20 s"; }
# Drawn, and the 0.5 s log played: what the listener hears stops growing.
size=-1
for _ in $(seq 30); do
  sleep 0.5
  now=$(stat -c %s "$work/heard.lcm" 2> /dev/null || echo 0)
  [ "$now" -gt 0 ] && [ "$now" -eq "$size" ] && break
  size=$now
done
mkdir -p "$artifacts"
import -window root "$artifacts/logplayer-gui.png"
colors=$(convert "$artifacts/logplayer-gui.png" -format %k info:)
[ "$colors" -gt 10 ] || fail "the screenshot has $colors colours: an empty window"
kill -0 "$gui" 2> /dev/null || fail "the log player ended by itself"
kill "$gui"
kill -INT "$logger"
wait "$logger" || true
PYTHONPATH="$bin/../python" "$python" "$here/events_equal.py" "$work/run/log.lcm" "$work/heard.lcm" "$played" ||
  fail "the log player did not play exactly the $played messages"
echo "logplayer-gui: window up (screenshot $artifacts/logplayer-gui.png, $colors colours), played $played"
