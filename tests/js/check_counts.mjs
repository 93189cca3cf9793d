#!/usr/bin/env node
// Cross-reader check: reads a terrace log with the reference MCAP reader
// (@mcap/core) and compares per-topic message counts with what
// `terrace info --json LOG` reported.
//
//   node check_counts.mjs LOG INFO_JSON
//
// Two independent passes over LOG:
//   1. McapIndexedReader: footer -> summary -> chunk indexes -> message indexes,
//      readMessages() over every chunk (CRCs validated).
//   2. McapStreamReader over the whole file: every record in order, chunk CRCs
//      validated, and it must reach a valid Footer + magic (done()).
// Each pass's per-topic counts must equal INFO_JSON's "channels" exactly (same
// topics, same counts). The Statistics record's per-channel counts must agree too.
// Exit 0 when everything matches, 1 on any difference (with a diff),
// 2 on bad usage / unreadable input.
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { decompress as zstdDecompress } from "fzstd";
import { open, readFile } from "node:fs/promises";

const [logPath, infoPath] = process.argv.slice(2);
if (!logPath || !infoPath) {
  console.error("usage: node check_counts.mjs LOG INFO_JSON");
  process.exit(2);
}

// Random-access readable over a FileHandle (the IReadable interface of @mcap/core).
class FileReadable {
  constructor(handle) {
    this.handle = handle;
  }
  async size() {
    const st = await this.handle.stat();
    return BigInt(st.size);
  }
  async read(offset, length) {
    const n = Number(length);
    const buf = new Uint8Array(n);
    let done = 0;
    while (done < n) {
      const { bytesRead } = await this.handle.read(buf, done, n - done, Number(offset) + done);
      if (bytesRead === 0) throw new Error(`short read at ${Number(offset) + done} (wanted ${n} bytes from ${offset})`);
      done += bytesRead;
    }
    return buf;
  }
}

const decompressHandlers = {
  zstd: (data, decompressedSize) => {
    const out = zstdDecompress(data, new Uint8Array(Number(decompressedSize)));
    if (out.byteLength !== Number(decompressedSize))
      throw new Error(`zstd chunk decompressed to ${out.byteLength} bytes, expected ${decompressedSize}`);
    return out;
  },
};

function sorted(obj) {
  return Object.fromEntries(Object.entries(obj).sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0)));
}

// Returns a list of human-readable differences between two {topic: count} maps.
// A topic missing from one side counts as 0 there: a channel that is declared but
// never written has its Channel record only in the summary, which terrace's
// reader (data section only) does not list; that is not a count difference.
const notes = new Set();
function diffCounts(what, got, want) {
  const out = [];
  for (const t of new Set([...Object.keys(got), ...Object.keys(want)])) {
    const g = got[t] ?? 0;
    const w = want[t] ?? 0;
    if (g !== w) out.push(`${what}: topic ${t}: @mcap/core counted ${g}, terrace info says ${t in want ? w : "nothing (topic not listed)"}`);
    else if (!(t in want)) notes.add(`topic ${t} is declared in the log but has no messages; terrace info does not list it`);
    else if (!(t in got)) notes.add(`topic ${t} is listed by terrace info with 0 messages but @mcap/core has no such channel`);
  }
  return out;
}

let info;
try {
  info = JSON.parse(await readFile(infoPath, "utf8"));
} catch (e) {
  console.error(`check_counts: cannot read ${infoPath} as JSON: ${e.message}`);
  process.exit(2);
}
if (!info || typeof info.channels !== "object") {
  console.error(`check_counts: ${infoPath} has no "channels" object`);
  process.exit(2);
}
const want = {};
for (const [t, c] of Object.entries(info.channels)) want[t] = Number(c);

const problems = [];

// ---- pass 1: indexed reader
const indexedCounts = {};
let indexedTotal = 0;
const handle = await open(logPath, "r");
try {
  const reader = await McapIndexedReader.Initialize({ readable: new FileReadable(handle), decompressHandlers });
  for (const ch of reader.channelsById.values()) indexedCounts[ch.topic] = 0;
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    const ch = reader.channelsById.get(m.channelId);
    if (!ch) {
      problems.push(`indexed: message on channel id ${m.channelId} that the summary does not define`);
      continue;
    }
    indexedCounts[ch.topic] += 1;
    indexedTotal += 1;
  }
  if (reader.statistics) {
    const statCounts = {};
    for (const [id, n] of reader.statistics.channelMessageCounts) {
      const ch = reader.channelsById.get(id);
      statCounts[ch ? ch.topic : `#${id}`] = Number(n);
    }
    problems.push(...diffCounts("Statistics record", statCounts, want));
    if (Number(reader.statistics.messageCount) !== indexedTotal)
      problems.push(`Statistics.messageCount ${reader.statistics.messageCount} but readMessages() yielded ${indexedTotal}`);
  } else {
    problems.push("indexed: the log has no Statistics record");
  }
  console.log(`indexed reader: ${reader.chunkIndexes.length} chunks, ${indexedTotal} messages`);
} catch (e) {
  problems.push(`indexed: @mcap/core McapIndexedReader failed: ${e.message}`);
} finally {
  await handle.close();
}
problems.push(...diffCounts("indexed", indexedCounts, want));

// ---- pass 2: stream reader (validates CRCs, must end at a valid footer)
const streamCounts = {};
let streamTotal = 0;
try {
  const bytes = new Uint8Array(await readFile(logPath));
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  const topics = new Map();
  for (let rec; (rec = stream.nextRecord()); ) {
    if (rec.type === "Channel") {
      topics.set(rec.id, rec.topic);
      if (!(rec.topic in streamCounts)) streamCounts[rec.topic] = 0;
    } else if (rec.type === "Message") {
      const t = topics.get(rec.channelId);
      if (t === undefined) {
        problems.push(`stream: message on channel id ${rec.channelId} before its Channel record`);
        continue;
      }
      streamCounts[t] += 1;
      streamTotal += 1;
    }
  }
  if (!stream.done()) problems.push(`stream: McapStreamReader did not reach a valid footer (${stream.bytesRemaining()} bytes unparsed)`);
  console.log(`stream reader:  ${streamTotal} messages`);
} catch (e) {
  problems.push(`stream: @mcap/core McapStreamReader failed: ${e.message}`);
}
problems.push(...diffCounts("stream", streamCounts, want));

const wantTotal = Number(info.messages);
if (indexedTotal !== wantTotal) problems.push(`indexed: ${indexedTotal} messages in total, terrace info says ${wantTotal}`);
if (streamTotal !== wantTotal) problems.push(`stream: ${streamTotal} messages in total, terrace info says ${wantTotal}`);

if (problems.length) {
  console.error(`check_counts: ${logPath}: @mcap/core disagrees with terrace info (${infoPath}):`);
  for (const p of problems) console.error(`  - ${p}`);
  process.exit(1);
}
console.log(`check_counts: ${logPath}: ${Object.keys(want).length} topics, ${wantTotal} messages, @mcap/core agrees with terrace info:`);
for (const [t, c] of Object.entries(sorted(want))) console.log(`  ${t.padEnd(28)} ${c}`);
for (const n of notes) console.log(`  note: ${n}`);
process.exit(0);
