#!/usr/bin/env bash
# `aerocosim run --netns --foxglove PORT` and `aerocosim replay --foxglove PORT`: the run's bus
# (inside its private namespace) served on the host's 127.0.0.1, read by the Foxglove WebSocket
# protocol's official client (tests/node/check_foxglove_bridge.mjs: names, units, sim time, the
# vehicle drawn on SCENE and moving, a clean close when the run ends); a taken port and an
# in-process run are refused (exit 2) before anything is written.
# Usage: run_and_replay_with_foxglove.sh BIN_DIR NODE_DIR
set -euo pipefail
bin=$1 node_dir=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
source "$here/netns_helpers.sh"
make_netns "aerocosim-foxrun-$$"
fail() { echo "FAIL: $*"; exit 1; }
port=$((RANDOM % 20000 + 20000))

# A client from the moment the bridge says it serves: STDERR_FILE MIN_PLANT_STATES
client_for() {
  for _ in $(seq 200); do grep -qs "serving" "$1" && break; sleep 0.025; done
  grep -qs "serving" "$1" || { cat "$1"; fail "no bridge came up"; }
  NODE_PATH="$node_dir/node_modules" node "$node_dir/check_foxglove_bridge.mjs" "$port" "$2"
}

"$bin/aerocosim" run rc_tracking --netns --pace 1 --set duration_s=2 --no-progress --foxglove "$port" \
  --out "$work/run" > "$work/run.txt" 2> "$work/run.err" &
run=$!
client_for "$work/run.err" 1000 > "$work/client.txt" 2>&1 || { cat "$work/client.txt" "$work/run.err"; fail "run --foxglove: the client's checks"; }
wait "$run" || { cat "$work/run.err"; fail "run --foxglove exited $?"; }
cat "$work/client.txt"
grep -q "scenes of the vehicle on SCENE" "$work/run.err" || fail "the bridge's summary is missing"
echo "ok   run --netns --foxglove: served on the host, the run complete"

# The same port while a bridge holds it: refused before the run starts, nothing written.
"$bin/aerocosim" foxglove --port "$port" 2> "$work/holder.txt" &
holder=$!
for _ in $(seq 100); do grep -qs serving "$work/holder.txt" && break; sleep 0.05; done
code=0
"$bin/aerocosim" run rc_tracking --set duration_s=0.2 --foxglove "$port" --out "$work/taken" 2> "$work/taken.txt" || code=$?
kill -INT "$holder"
wait "$holder" || true
[ "$code" -eq 2 ] || { cat "$work/taken.txt"; fail "a taken port: exit $code, not 2"; }
grep -q "$port" "$work/taken.txt" || fail "the taken port is not named: $(cat "$work/taken.txt")"
[ ! -e "$work/taken" ] || fail "a run directory was written for a refused run"
code=0
"$bin/aerocosim" run rc_tracking --inprocess --foxglove "$port" --out "$work/inproc" 2> "$work/inproc.txt" || code=$?
[ "$code" -eq 2 ] && grep -q "drop --inprocess" "$work/inproc.txt" || { cat "$work/inproc.txt"; fail "in-process --foxglove: exit $code"; }
echo "ok   a taken port and an in-process run are refused (exit 2), nothing written"

# replay --foxglove on the test's private bus.
"${netns_exec[@]}" "$bin/aerocosim" replay "$work/run" --lcm-url "$lcm_url" --speed 1 --foxglove "$port" \
  2> "$work/replay.err" &
replay=$!
if [ -n "${ns:-}" ]; then
  # The client must reach the bridge where it listens: inside the namespace, as the replay is.
  for _ in $(seq 200); do grep -qs "serving" "$work/replay.err" && break; sleep 0.025; done
  NODE_PATH="$node_dir/node_modules" inns node "$node_dir/check_foxglove_bridge.mjs" "$port" 1000 > "$work/client2.txt" 2>&1 ||
    { cat "$work/client2.txt" "$work/replay.err"; fail "replay --foxglove: the client's checks"; }
else
  client_for "$work/replay.err" 1000 > "$work/client2.txt" 2>&1 || { cat "$work/client2.txt" "$work/replay.err"; fail "replay --foxglove: the client's checks"; }
fi
wait "$replay" || { cat "$work/replay.err"; fail "replay --foxglove exited $?"; }
tail -2 "$work/client2.txt"
echo "all checks held"
