#!/usr/bin/env node
// Rewrites a terrace log with the reference MCAP library (@mcap/core's record
// builder: another writer, every record well formed), optionally tampering with
// one thing, for the integrity tests (tests/cli/integrity.sh):
//
//   node rewrite.mjs IN OUT                        a faithful copy (must verify)
//   node rewrite.mjs IN OUT flip TOPIC N BYTE      byte BYTE of the Nth message (0-based) on TOPIC, inverted
//                                                  (BYTE < 0 counts from the end; TOPIC may be /terrace/hash)
//   node rewrite.mjs IN OUT drop TOPIC N           the Nth message on TOPIC left out
//   node rewrite.mjs IN OUT swap K                 data messages K and K+1 (file order, /terrace/hash not counted)
//                                                  written in each other's place
//   node rewrite.mjs IN OUT meta NAME KEY VALUE    Metadata NAME's KEY set to VALUE (e.g. terrace.run seed 4)
//   node rewrite.mjs IN OUT find-swap              prints the first K whose messages K and K+1 have the same
//                                                  log time on different channels (no OUT written)
//
// OUT is unchunked, with every schema and channel first, then the data records
// in IN's order. Exit 0 done, 1 the tamper target does not exist, 2 bad usage.
import { McapIndexedReader, McapStreamReader, McapRecordBuilder } from "@mcap/core";
import { decompress as zstdDecompress } from "fzstd";
import { open, readFile, writeFile } from "node:fs/promises";

const [inPath, outPath, op, ...args] = process.argv.slice(2);
if (!inPath || !outPath) {
  console.error("usage: node rewrite.mjs IN OUT [flip TOPIC N BYTE | drop TOPIC N | swap K | meta NAME KEY VALUE | find-swap]");
  process.exit(2);
}

const decompressHandlers = { zstd: (data, size) => zstdDecompress(data, new Uint8Array(Number(size))) };

async function channelsOf(path) {
  const handle = await open(path, "r");
  const readable = {
    size: async () => BigInt((await handle.stat()).size),
    read: async (offset, length) => {
      const buf = new Uint8Array(Number(length));
      await handle.read(buf, 0, buf.length, Number(offset));
      return buf;
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  await handle.close();
  return { schemas: [...reader.schemasById.values()], channels: [...reader.channelsById.values()], header: reader.header };
}

const { schemas, channels, header } = await channelsOf(inPath);
const topicOf = new Map(channels.map((c) => [c.id, c.topic]));

// Every data record in file order (chunks decompressed by the stream reader).
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(await readFile(inPath));
const records = [];
let inSummary = false;
for (let r; (r = stream.nextRecord()); ) {
  if (r.type === "DataEnd") inSummary = true;
  if (inSummary) continue;
  if (r.type === "Message" || r.type === "Metadata" || r.type === "Attachment") records.push(r);
}

const HASH_CHANNEL = 0xffff;
const dataIndexes = records.flatMap((r, i) => (r.type === "Message" && r.channelId !== HASH_CHANNEL ? [i] : []));

if (op === "find-swap") {
  for (let k = 0; k + 1 < dataIndexes.length; ++k) {
    const a = records[dataIndexes[k]], b = records[dataIndexes[k + 1]];
    if (a.logTime === b.logTime && a.channelId !== b.channelId) {
      console.log(k, topicOf.get(a.channelId), topicOf.get(b.channelId), a.logTime.toString());
      process.exit(0);
    }
  }
  process.exit(1);
}

const nthOnTopic = (topic, n) => {
  let seen = 0;
  for (let i = 0; i < records.length; ++i)
    if (records[i].type === "Message" && topicOf.get(records[i].channelId) === topic && seen++ === n) return i;
  return -1;
};

let dropped = -1;
if (op === "flip") {
  const [topic, n] = [args[0], Number(args[1])];
  const i = nthOnTopic(topic, n);
  if (i < 0) process.exit(1);
  const byte = Number(args[2]) < 0 ? records[i].data.length + Number(args[2]) : Number(args[2]);
  if (byte < 0 || byte >= records[i].data.length) process.exit(1);
  const data = new Uint8Array(records[i].data);
  data[byte] ^= 0xff;
  records[i] = { ...records[i], data };
} else if (op === "drop") {
  dropped = nthOnTopic(args[0], Number(args[1]));
  if (dropped < 0) process.exit(1);
} else if (op === "swap") {
  const k = Number(args[0]);
  if (!(k + 1 < dataIndexes.length)) process.exit(1);
  const [i, j] = [dataIndexes[k], dataIndexes[k + 1]];
  [records[i], records[j]] = [records[j], records[i]];
} else if (op === "meta") {
  const [name, key, value] = args;
  const i = records.findIndex((r) => r.type === "Metadata" && r.name === name && r.metadata.has(key));
  if (i < 0) process.exit(1);
  const metadata = new Map(records[i].metadata);
  metadata.set(key, value);
  records[i] = { ...records[i], metadata };
} else if (op !== undefined) {
  console.error(`rewrite.mjs: unknown operation '${op}'`);
  process.exit(2);
}

const b = new McapRecordBuilder();
b.writeMagic();
b.writeHeader({ profile: header.profile, library: "@mcap/core McapRecordBuilder (tests/js/rewrite.mjs)" });
for (const s of schemas) b.writeSchema(s);
for (const c of channels) b.writeChannel(c);
records.forEach((r, i) => {
  if (i === dropped) return;
  if (r.type === "Message") b.writeMessage(r);
  else if (r.type === "Metadata") b.writeMetadata({ name: r.name, metadata: r.metadata });
  else b.writeAttachment(r);
});
b.writeDataEnd({ dataSectionCrc: 0 });
b.writeFooter({ summaryStart: 0n, summaryOffsetStart: 0n, summaryCrc: 0 });
b.writeMagic();
await writeFile(outPath, b.buffer);
