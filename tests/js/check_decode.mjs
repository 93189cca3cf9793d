#!/usr/bin/env node
// Foxglove-style decoding check: every protobuf channel of a terrace log is
// decoded the way Foxglove Studio decodes MCAP protobuf channels — a
// protobufjs Root built from the schema's FileDescriptorSet, the type looked
// up by the schema name — and the perception channels are checked for the
// layout Foxglove's Grid and RawImage panels need.
//
//   node check_decode.mjs LOG
//
// Exit 0 when every channel's messages decode and the layouts hold, 1 otherwise
// (each problem printed), 2 on bad usage / unreadable input.
import { McapIndexedReader } from "@mcap/core";
import { decompress as zstdDecompress } from "fzstd";
import protobuf from "protobufjs";
import descriptor from "protobufjs/ext/descriptor/index.js";
import { open } from "node:fs/promises";

const [logPath] = process.argv.slice(2);
if (!logPath) {
  console.error("usage: node check_decode.mjs LOG");
  process.exit(2);
}

class FileReadable {
  constructor(handle) {
    this.handle = handle;
  }
  async size() {
    return BigInt((await this.handle.stat()).size);
  }
  async read(offset, length) {
    const buf = new Uint8Array(Number(length));
    let done = 0;
    while (done < buf.length) {
      const { bytesRead } = await this.handle.read(buf, done, buf.length - done, Number(offset) + done);
      if (bytesRead === 0) throw new Error(`short read at ${Number(offset) + done}`);
      done += bytesRead;
    }
    return buf;
  }
}

const problems = [];
let handle;
try {
  handle = await open(logPath, "r");
} catch (e) {
  console.error(`check_decode: cannot open ${logPath}: ${e.message}`);
  process.exit(2);
}
const reader = await McapIndexedReader.Initialize({
  readable: new FileReadable(handle),
  decompressHandlers: { zstd: (data, size) => zstdDecompress(data, new Uint8Array(Number(size))) },
});

const types = new Map();  // channel id -> protobufjs Type (fields keep the .proto's snake_case names)
for (const ch of reader.channelsById.values()) {
  const schema = reader.schemasById.get(ch.schemaId);
  if (!schema || schema.encoding !== "protobuf") continue;
  try {
    const root = protobuf.Root.fromDescriptor(descriptor.FileDescriptorSet.decode(schema.data));
    root.resolveAll();
    types.set(ch.id, root.lookupType(schema.name));
  } catch (e) {
    problems.push(`${ch.topic}: schema ${schema.name} does not load in protobufjs: ${e.message}`);
  }
}

const counts = new Map();
const firstOf = new Map();
const lastOf = new Map();
for await (const m of reader.readMessages()) {
  const type = types.get(m.channelId);
  if (!type) continue;
  const topic = reader.channelsById.get(m.channelId).topic;
  let msg;
  try {
    msg = type.toObject(type.decode(m.data), { longs: Number, defaults: true });
  } catch (e) {
    problems.push(`${topic}: message at ${m.logTime} does not decode: ${e.message}`);
    continue;
  }
  counts.set(topic, (counts.get(topic) ?? 0) + 1);
  if (!firstOf.has(topic)) firstOf.set(topic, msg);
  lastOf.set(topic, msg);
}
await handle.close();

const grid = firstOf.get("/perception/map");
if (!grid) problems.push("no /perception/map message");
else {
  const names = grid.fields.map((f) => f.name).join(" ");
  if (!names.startsWith("elevation variance")) problems.push(`/perception/map fields: ${names}`);
  const rows = grid.data.length / grid.row_stride;
  if (grid.column_count !== 100 || Math.abs(grid.cell_size.x - 0.04) > 1e-12 || rows !== 100 ||
      grid.row_stride !== grid.column_count * grid.cell_stride)
    problems.push(`/perception/map layout: ${grid.column_count} columns, cell ${grid.cell_size.x}, ${rows} rows, strides ${grid.row_stride}/${grid.cell_stride}`);
  const last = grid.fields[grid.fields.length - 1];
  if (last.offset + 1 > grid.cell_stride) problems.push(`/perception/map: field ${last.name} past the cell stride`);
  if (grid.frame_id !== "world") problems.push(`/perception/map frame_id '${grid.frame_id}'`);
  console.log(`/perception/map: ${grid.column_count} x ${rows} cells, ${grid.fields.length} fields (${names})`);
}
const depth = firstOf.get("/sensors/depth/front");
if (!depth) problems.push("no /sensors/depth/front message");
else if (depth.encoding !== "16UC1" || depth.step !== depth.width * 2 || depth.data.length !== depth.step * depth.height)
  problems.push(`/sensors/depth/front: ${depth.width}x${depth.height} ${depth.encoding}, step ${depth.step}, ${depth.data.length} bytes`);
else console.log(`/sensors/depth/front: ${depth.width} x ${depth.height} ${depth.encoding}`);
const scene = lastOf.get("/perception/planes");
if (!scene || scene.deletions.length !== 1 || scene.entities.length === 0 || scene.entities[0].lines.length === 0 ||
    scene.entities[0].lines[0].points.length < 3)
  problems.push("/perception/planes: expected a SceneUpdate with one deletion and plane entities with line loops");
else console.log(`/perception/planes: ${scene.entities.length} plane entities, ${scene.entities[0].lines.length} loops on the first`);
const snap = firstOf.get("/perception/snapshot");
if (!snap || typeof snap.status !== "number") problems.push("/perception/snapshot does not decode to a status");

console.log(`decoded ${[...counts.values()].reduce((a, b) => a + b, 0)} messages on ${counts.size} protobuf channels`);
for (const p of problems) console.error(`check_decode: ${p}`);
process.exit(problems.length ? 1 : 0);
