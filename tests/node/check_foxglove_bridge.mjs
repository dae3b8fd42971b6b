// Connects to `aerocosim foxglove` with the Foxglove WebSocket protocol's official client
// (@foxglove/ws-protocol over `ws`) while a run's log is replayed onto the bus, and checks what
// a Foxglove user relies on: the server introduces itself with the time capability, every
// channel is advertised with a JSON Schema, PLANT_STATE's fields carry the vehicle's names and
// units, messages decode as JSON, their times (simulation time) never go back on a channel, the
// clock follows, the vehicle is drawn for the 3D panel (SCENE, foxglove.SceneUpdate) and moves,
// and the bridge closes the connection cleanly when it stops.
//
// node check_foxglove_bridge.mjs PORT MIN_PLANT_STATES   (exit 0: all held; 1: a check failed)
import assert from "node:assert/strict";
import foxglove from "@foxglove/ws-protocol"; // a CommonJS package: no named ESM exports
import { WebSocket } from "ws";

const { FoxgloveClient } = foxglove;
const port = Number(process.argv[2]);
const minPlantStates = Number(process.argv[3]);

// The script that runs this waits until the bridge says it is serving.
const client = new FoxgloveClient({
  ws: new WebSocket(`ws://127.0.0.1:${port}`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]),
});
const decoder = new TextDecoder();
let serverInfo;
const channels = new Map(); // channel id -> channel
const subscriptions = new Map(); // subscription id -> channel
const lastTime = new Map();
const received = new Map(); // topic -> count
let timesBack = 0;
let clockTicks = 0;
let lastClock = -1n;
let clockBack = 0;
let firstPlantState;
const errors = [];
client.on("serverInfo", (info) => (serverInfo = info));
client.on("error", (e) => errors.push(String(e)));
client.on("advertise", (list) => {
  for (const ch of list) {
    channels.set(ch.id, ch);
    subscriptions.set(client.subscribe(ch.id), ch);
  }
});
client.on("time", ({ timestamp }) => {
  clockTicks++;
  if (timestamp < lastClock) clockBack++;
  lastClock = timestamp;
});
const scenes = []; // {timestamp, points of the first line list}
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const ch = subscriptions.get(subscriptionId);
  const value = JSON.parse(decoder.decode(data));
  if (ch.topic === "SCENE") {
    // foxglove.SceneUpdate: no aerocosim header; its entity carries the time.
    const e = value.entities[0];
    if (BigInt(e.timestamp.sec) * 1000000000n + BigInt(e.timestamp.nsec) !== timestamp) timesBack++;
    scenes.push({ timestamp, lines: e.lines });
    received.set(ch.topic, (received.get(ch.topic) ?? 0) + 1);
    return;
  }
  if (lastTime.has(ch.topic) && timestamp < lastTime.get(ch.topic)) timesBack++;
  lastTime.set(ch.topic, timestamp);
  if (BigInt(Math.round(value.header.sim_time_ns)) !== timestamp) timesBack++;
  received.set(ch.topic, (received.get(ch.topic) ?? 0) + 1);
  if (ch.topic === "PLANT_STATE" && !firstPlantState) firstPlantState = value;
});
const closed = new Promise((resolve) => client.on("close", (e) => resolve(e)));
console.log("connected; waiting for the bridge to stop");
const close = await closed;

let failures = 0;
function check(what, fn) {
  try {
    fn();
    console.log(`ok   ${what}`);
  } catch (e) {
    failures++;
    console.log(`FAIL ${what}: ${e.message}`);
  }
}
check("the server introduces itself, with the time capability", () => {
  assert.equal(serverInfo.name, "aerocosim");
  assert.ok(serverInfo.capabilities.includes("time"));
});
check("every channel is advertised with a JSON Schema, and messages came on it", () => {
  assert.ok(channels.size >= 10, `${channels.size} channels`);
  for (const ch of channels.values()) {
    assert.equal(ch.encoding, "json");
    assert.equal(ch.schemaEncoding, "jsonschema");
    const schema = JSON.parse(ch.schema);
    assert.equal(schema.type, "object", ch.topic);
    assert.ok(received.get(ch.topic) > 0, `nothing on ${ch.topic}`);
  }
});
check(`PLANT_STATE: at least ${minPlantStates} states, named by the vehicle, with units`, () => {
  assert.ok(received.get("PLANT_STATE") >= minPlantStates, `${received.get("PLANT_STATE")} states`);
  assert.equal(typeof firstPlantState.q.x_m, "number");
  assert.equal(typeof firstPlantState.v.theta12_dot, "number");
  const ch = [...channels.values()].find((c) => c.topic === "PLANT_STATE");
  const q = JSON.parse(ch.schema).properties.q.properties;
  assert.equal(q.x_m.unit, "m");
  assert.equal(q.theta12.unit, "rad");
  assert.match(ch.schemaName, /plant_state_t \(pvtol_arm RC\)/);
});
check("SCENE draws the vehicle for the 3D panel (foxglove.SceneUpdate), and it moves", () => {
  const ch = [...channels.values()].find((c) => c.topic === "SCENE");
  assert.ok(ch, "no SCENE channel");
  assert.equal(ch.schemaName, "foxglove.SceneUpdate");
  assert.ok(scenes.length >= 10, `${scenes.length} scenes`);
  const first = scenes[0].lines, last = scenes[scenes.length - 1].lines;
  assert.ok(first.length >= 2, "body and arm");
  for (const line of first) {
    assert.equal(line.type, 2); // LINE_LIST
    assert.ok(line.points.length >= 2 && line.points.length % 2 === 0);
    for (const p of line.points) assert.ok([p.x, p.y, p.z].every(Number.isFinite));
  }
  assert.notDeepEqual(first[0].points, last[0].points, "the body did not move");
});
check("times are simulation times and never go back on a channel; the clock follows", () => {
  assert.equal(timesBack, 0);
  assert.ok(clockTicks > 10, `${clockTicks} clock updates`);
  assert.equal(clockBack, 0);
});
check("the bridge closed the connection itself, cleanly", () => {
  assert.equal(close.code, 1001, `close code ${close.code}`); // going away
  assert.deepEqual(errors, []);
});
console.log(failures === 0 ? "all checks held" : `${failures} checks failed`);
process.exit(failures === 0 ? 0 : 1);
