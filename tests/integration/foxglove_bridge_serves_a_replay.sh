#!/usr/bin/env bash
# `aerocosim foxglove` read by the Foxglove WebSocket protocol's official client
# (@foxglove/ws-protocol, from npm, pinned in tests/node/package-lock.json and installed into
# NODE_DIR by the fixture Node.InstallTheFormatsOfficialReaders): a run's log replayed onto a
# private bus (tests/integration/netns_helpers.sh), the client subscribed to every channel
# (tests/node/check_foxglove_bridge.mjs), the bridge stopping by itself once the bus is quiet
# (--idle-stop) and closing the connection. Then: a second bridge on the same port exits 2 and
# names the port; a client that sends garbage is answered and the bridge goes on.
# usage: foxglove_bridge_serves_a_replay.sh BIN_DIR NODE_DIR
set -euo pipefail
bin=$1 node_dir=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
source "$here/netns_helpers.sh"
make_netns "aerocosim-foxglove-$$"
fail() { echo "FAIL: $*"; exit 1; }
port=$((RANDOM % 20000 + 20000))

"$bin/aerocosim" run rc_tracking --inprocess --no-progress --set duration_s=1 --out "$work/run" > /dev/null 2>&1 ||
  fail "the run to replay"

"${netns_exec[@]}" "$bin/aerocosim" foxglove --port "$port" --lcm-url "$lcm_url" --idle-stop 1 2> "$work/bridge.txt" &
bridge=$!
for _ in $(seq 100); do grep -qs serving "$work/bridge.txt" && break; sleep 0.05; done
grep -qs serving "$work/bridge.txt" || { cat "$work/bridge.txt"; fail "the bridge did not start"; }

# The same port again: refused, naming it, while the first one serves.
got=0
inns "$bin/aerocosim" foxglove --port "$port" --lcm-url "$lcm_url" 2> "$work/second.txt" || got=$?
[ "$got" -eq 2 ] && grep -q "127.0.0.1:$port" "$work/second.txt" ||
  { cat "$work/second.txt"; fail "a second bridge on port $port: exit $got"; }
echo "ok   a second bridge on the same port: exit 2 ($(head -c 160 "$work/second.txt"))"

# Garbage from a client: a status answer, and the bridge serves on.
NODE_PATH="$node_dir/node_modules" inns node -e '
  const { WebSocket } = require("ws");
  const ws = new WebSocket("ws://127.0.0.1:" + process.argv[1], ["foxglove.websocket.v1"]);
  ws.on("open", () => { ws.send("{not json"); ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 1, channelId: 999 }] })); });
  let statuses = 0;
  const timer = setTimeout(() => { console.log("FAIL no status for garbage"); process.exit(1); }, 5000);
  ws.on("message", (d, binary) => {
    if (!binary && JSON.parse(d).op === "status" && ++statuses === 2) {
      console.log("ok   garbage answered by status");
      clearTimeout(timer);
      ws.close();
    }
  });
' "$port"

NODE_PATH="$node_dir/node_modules" inns node "$node_dir/check_foxglove_bridge.mjs" "$port" 900 > "$work/client.txt" 2>&1 &
client=$!
sleep 0.5
inns "$bin/aerocosim" replay "$work/run" --lcm-url "$lcm_url" --speed 1 2> "$work/replay.txt" ||
  { cat "$work/replay.txt"; fail "replay"; }
status=0
wait "$client" || status=$?
cat "$work/client.txt"
bridge_status=0
wait "$bridge" || bridge_status=$?
cat "$work/bridge.txt"
[ "$status" -eq 0 ] || fail "the client's checks"
[ "$bridge_status" -eq 0 ] || fail "the bridge exited $bridge_status"
# Every message of the replay was served, or counted as lost on the bus (a datagram the
# namespace's socket buffer could not hold) or as LCM's own (its self-test message).
served=$(sed -n 's/.*: \([0-9]*\) messages served.*/\1/p' "$work/bridge.txt")
lost=$(sed -n 's/.* \([0-9]*\) lost on the bus.*/\1/p' "$work/bridge.txt")
replayed=$(sed -n 's/.*replay: \([0-9]*\) messages.*/\1/p' "$work/replay.txt")
[ -n "$served" ] && [ -n "$lost" ] && [ "$((served + lost))" -eq "$replayed" ] ||
  fail "served $served + lost $lost is not the $replayed messages replayed"
echo "ok   $served messages served and $lost counted lost of the $replayed replayed"
echo "all checks held"
