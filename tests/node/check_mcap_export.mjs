// Reads an MCAP file that `aerocosim export --format mcap` wrote with the format's official reader
// (@mcap/core, zstd through @foxglove/wasm-zstd) and checks it against the same run as the
// project's own tools give it: every channel's message count equal to `aerocosim info --json`'s,
// PLANT_STATE's named values equal to `aerocosim export --csv`'s ticks.csv and each sensor
// channel's fields equal to its <CHANNEL>.csv, simulation times that never go back on a
// channel, schemas that name every field with the units of RUN_META.
//
// node check_mcap_export.mjs RUN.mcap INFO.json CSV_DIR   (exit 0: all held; 1: a check failed)
import { open, readdir, readFile } from "node:fs/promises";
import assert from "node:assert/strict";
import { McapIndexedReader } from "@mcap/core";
import zstd from "@foxglove/wasm-zstd";

const [mcapPath, infoPath, csvDir] = process.argv.slice(2);

/** An fs FileHandle as the reader's IReadable. */
function readableOf(handle, size) {
  return {
    size: async () => BigInt(size),
    read: async (offset, length) => {
      const buf = new Uint8Array(Number(length));
      await handle.read(buf, 0, buf.length, Number(offset));
      return buf;
    },
  };
}

/** A CSV file of `aerocosim export` as {header names without units, rows of numbers (NaN: empty)}. */
async function csvTable(path) {
  const lines = (await readFile(path, "utf8")).trim().split("\n");
  const names = lines[0].split(",").map((h) => h.replace(/\[.*\]$/, ""));
  const rows = lines.slice(1).map((l) => l.split(",").map((v) => (v === "" ? NaN : Number(v))));
  return { names, rows, col: (name) => names.indexOf(name) };
}

await zstd.isLoaded;
const info = JSON.parse(await readFile(infoPath, "utf8"));
const handle = await open(mcapPath, "r");
const { size } = await handle.stat();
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

try {
  const reader = await McapIndexedReader.Initialize({
    readable: readableOf(handle, size),
    decompressHandlers: {
      zstd: (buffer, decompressedSize) => new Uint8Array(zstd.decompress(buffer, Number(decompressedSize))),
    },
  });
  const topicOf = (id) => reader.channelsById.get(id).topic;
  const counts = new Map();
  const lastTime = new Map();
  let timesBack = 0;
  const plant = [];
  const sensors = new Map();
  const decoder = new TextDecoder();
  // The sensor channels are those export --csv wrote a file of.
  const sensorFiles = new Set((await readdir(csvDir)).filter((f) => f !== "ticks.csv" && f !== "events.csv"));
  for await (const m of reader.readMessages()) {
    const topic = topicOf(m.channelId);
    counts.set(topic, (counts.get(topic) ?? 0) + 1);
    if (lastTime.has(topic) && m.logTime < lastTime.get(topic)) timesBack++;
    lastTime.set(topic, m.logTime);
    const value = JSON.parse(decoder.decode(m.data));
    if (BigInt(value.header.sim_time_ns) !== m.logTime && Math.abs(value.header.sim_time_ns - Number(m.logTime)) > 1)
      timesBack++;
    if (topic === "PLANT_STATE") plant.push(value);
    if (sensorFiles.has(`${topic}.csv`)) {
      if (!sensors.has(topic)) sensors.set(topic, []);
      sensors.get(topic).push(value);
    }
  }

  check("every channel's messages, as aerocosim info counts them", () => {
    const expected = Object.fromEntries(info.channels.map((c) => [c.name, c.messages]));
    assert.deepEqual(Object.fromEntries([...counts].sort()), Object.fromEntries(Object.entries(expected).sort()));
    assert.equal(Number(reader.statistics.messageCount), info.messages);
  });
  check("log times are the simulation times and never go back on a channel", () => assert.equal(timesBack, 0));

  const ticks = await csvTable(`${csvDir}/ticks.csv`);
  check("PLANT_STATE's named values equal ticks.csv's", () => {
    assert.equal(plant.length, ticks.rows.length);
    let compared = 0;
    for (let r = 0; r < plant.length; r++) {
      const s = plant[r];
      assert.equal(s.header.tick, ticks.rows[r][ticks.col("tick")]);
      for (const group of ["q", "v"])
        for (const [name, v] of Object.entries(s[group])) {
          const c = ticks.col(name);
          if (c < 0) continue;  // a coordinate the table does not list under its own name
          assert.equal(v, ticks.rows[r][c], `${group}.${name} at row ${r}`);
          compared++;
        }
      for (const [name, v] of Object.entries(s.u_applied)) {
        assert.equal(v, ticks.rows[r][ticks.col(name)], `u_applied.${name} at row ${r}`);
        compared++;
      }
      assert.equal(s.energy, ticks.rows[r][ticks.col("energy")]);
    }
    assert.ok(compared > plant.length * 3, `only ${compared} values compared`);
  });

  check("every sensor file's channel is in the MCAP file", () =>
    assert.deepEqual([...sensors.keys()].sort(), [...sensorFiles].map((f) => f.replace(/\.csv$/, "")).sort()));
  for (const [topic, messages] of sensors) {
    const table = await csvTable(`${csvDir}/${topic}.csv`);
    check(`${topic}: ${messages.length} samples, values as in ${topic}.csv`, () => {
      assert.equal(messages.length, table.rows.length);
      for (let r = 0; r < messages.length; r++) {
        // The CSV's columns after t and tick are the message's numeric fields in order, arrays
        // flattened (docs/export.md lists them).
        const flat = Object.entries(messages[r])
          .filter(([k]) => k !== "header")
          .flatMap(([, v]) => (Array.isArray(v) ? v : typeof v === "number" ? [v] : []));
        const row = table.rows[r].slice(2).filter((v) => !Number.isNaN(v));
        for (const v of row) assert.ok(flat.includes(v), `${v} of row ${r} not in the message ${JSON.stringify(flat)}`);
      }
    });
  }

  check("schemas name PLANT_STATE's entries with RUN_META's units", () => {
    const channel = [...reader.channelsById.values()].find((c) => c.topic === "PLANT_STATE");
    const schema = JSON.parse(decoder.decode(reader.schemasById.get(channel.schemaId).data));
    assert.equal(reader.schemasById.get(channel.schemaId).encoding, "jsonschema");
    assert.equal(channel.messageEncoding, "json");
    const q = schema.properties.q.properties;
    const first = Object.keys(plant[0].q);
    assert.deepEqual(Object.keys(q).sort(), first.sort());
    // Each entry described by its RUN_META name, which carries its unit where it has one
    // (x_m[m]; the omni's quaternion entries have none).
    for (const name of first) {
      assert.ok(q[name].description.startsWith(name), `q.${name}: ${q[name].description}`);
      if (q[name].description.startsWith(`${name}[`))
        assert.equal(q[name].unit, q[name].description.slice(name.length + 1).split("]")[0]);
    }
    assert.ok(Object.values(q).some((p) => p.unit === "m"), "no position in metres");
    assert.equal(schema.properties.energy.description.includes("[J]"), true);
  });
  const metadata = [];
  for await (const m of reader.readMetadata({ name: "aerocosim_run" })) metadata.push(m);
  check("the run's metadata names its vehicle and seed", () => {
    assert.equal(metadata.length, 1);
    assert.equal(metadata[0].metadata.get("vehicle"), info.vehicle);
    assert.equal(metadata[0].metadata.get("seed"), String(info.seed));
  });
} finally {
  await handle.close();
}
console.log(failures === 0 ? "all checks held" : `${failures} checks failed`);
process.exit(failures === 0 ? 0 : 1);
