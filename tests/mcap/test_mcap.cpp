// Tests for logs/mcap (terrace::mcap writer + reader).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "logs/mcap/mcap.hpp"

using namespace terrace::mcap;

namespace {

// ---------------------------------------------------------------- independent helpers

// Plain table CRC-32 (IEEE, reflected 0xEDB88320), independent of the library's zlib use.
uint32_t crc32(const std::string& s, size_t from = 0, size_t to = std::string::npos) {
  static uint32_t table[256] = {};
  static bool init = false;
  if (!init) {
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      table[i] = c;
    }
    init = true;
  }
  if (to == std::string::npos) to = s.size();
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = from; i < to; ++i) c = table[(c ^ static_cast<uint8_t>(s[i])) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

// Little-endian byte builder.
struct B {
  std::string s;
  B& u8(uint8_t v) { s.push_back(static_cast<char>(v)); return *this; }
  B& u16(uint16_t v) { for (int i = 0; i < 2; ++i) u8(static_cast<uint8_t>(v >> (8 * i))); return *this; }
  B& u32(uint32_t v) { for (int i = 0; i < 4; ++i) u8(static_cast<uint8_t>(v >> (8 * i))); return *this; }
  B& u64(uint64_t v) { for (int i = 0; i < 8; ++i) u8(static_cast<uint8_t>(v >> (8 * i))); return *this; }
  B& raw(const std::string& b) { s += b; return *this; }
  B& str(const std::string& b) { u32(static_cast<uint32_t>(b.size())); return raw(b); }
  B& rec(uint8_t op, const std::string& content) { u8(op); u64(content.size()); return raw(content); }
};

const std::string kMagicStr("\x89MCAP0\r\n", 8);

uint64_t rdU64(const std::string& s, size_t at) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<uint8_t>(s.at(at + i));
  return v;
}
uint32_t rdU32(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<uint8_t>(s.at(at + i));
  return v;
}
uint16_t rdU16(const std::string& s, size_t at) {
  return static_cast<uint16_t>(static_cast<uint8_t>(s.at(at)) | (static_cast<uint8_t>(s.at(at + 1)) << 8));
}

// Records of the OneMessage file, built from the spec's field list.
std::string omHeader() { return B().str("").str("").s; }
std::string omSchema(const std::string& extra = "") {
  return B().u16(1).str("Example").str("c").str(std::string("\x04\x05\x06", 3)).raw(extra).s;
}
std::string omChannel() {
  std::string map = B().str("foo").str("bar").s;
  return B().u16(1).u16(1).str("example").str("a").u32(static_cast<uint32_t>(map.size())).raw(map).s;
}
std::string omMessage() { return B().u16(1).u32(10).u64(2).u64(1).raw(std::string("\x01\x02\x03", 3)).s; }

// Finishes a hand-built unchunked, summary-less file: DataEnd(crc), Footer(0,0,crc), magic.
std::string finishNoSummary(std::string data) {
  B b;
  b.raw(data);
  b.rec(0x0F, B().u32(crc32(data)).s);
  size_t footer = b.s.size();
  b.u8(0x02).u64(20).u64(0).u64(0);
  b.u32(crc32(b.s, footer));
  b.raw(kMagicStr);
  return b.s;
}

struct Got {
  uint16_t ch;
  uint32_t seq;
  uint64_t log_time, publish_time;
  std::string data;
  bool operator==(const Got&) const = default;
};

void PrintTo(const Got& g, std::ostream* os) {
  *os << "{ch " << g.ch << " seq " << g.seq << " t " << g.log_time << "/" << g.publish_time << " data[" << g.data.size()
      << "]}";
}

struct Scanned {
  ReadError e;
  std::vector<Got> msgs;
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  std::vector<MetadataRecord> metadata;
  std::vector<Attachment> attachments;
  Summary summary;
};

Scanned scanBytes(std::string bytes) {
  Scanned r;
  Reader rd = Reader::fromBytes(std::move(bytes));
  Reader::Visitor v;
  v.schema = [&](const Schema& s) { r.schemas.push_back(s); };
  v.channel = [&](const Channel& c) { r.channels.push_back(c); };
  v.message = [&](const Message& m) {
    r.msgs.push_back({m.channel_id, m.sequence, m.log_time, m.publish_time, std::string(m.data)});
  };
  v.metadata = [&](const MetadataRecord& m) { r.metadata.push_back(m); };
  v.attachment = [&](const Attachment& a) { r.attachments.push_back(a); };
  r.e = rd.scan(v);
  r.summary = rd.summary();
  return r;
}

// ---------------------------------------------------------------- sample content

struct Sample {
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  std::vector<Got> msgs;  // in write order
  MetadataRecord md;
  Attachment att;
};

Sample sampleContent(int n) {
  Sample s;
  s.schemas = {{1, "terrace.Pose", "jsonschema", "{\"type\":\"object\"}"}, {2, "terrace.Cmd", "protobuf", std::string("\x0a\x03\x00\xff", 4)}};
  s.channels = {{1, 1, "/pose", "json", {{"qos", "reliable"}, {"a", "z"}}},
                {2, 2, "/cmd", "protobuf", {}},
                {7, 0, "/raw", "", {{"k", "v"}}},
                {3, 1, "/pose2", "json", {}},
                {9, 0, "/silent", "cbor", {}}};  // never gets a message
  const uint16_t ids[] = {1, 2, 7, 3};
  for (int i = 0; i < n; ++i) {
    Got g;
    g.ch = ids[(i * 5 + i / 3) % 4];
    g.seq = static_cast<uint32_t>(i);
    g.log_time = 1000 + static_cast<uint64_t>((i * 7919) % 97);  // unsorted log times
    g.publish_time = 5000 + static_cast<uint64_t>(i);
    g.data.assign(static_cast<size_t>(i % 23), 'x');
    for (size_t k = 0; k < g.data.size(); ++k) g.data[k] = static_cast<char>('a' + (i * 3 + k) % 26);
    s.msgs.push_back(g);
  }
  s.md = {"calibration", {{"arm", "left"}, {"gain", "0.5"}}};
  s.att = {77, 78, "scenario.yaml", "application/yaml", "seed: 42\nsteps: 10\n"};
  return s;
}

// Writes `s`: metadata after message n/3, attachment after 2n/3; flushChunk every `flush_every`
// messages if nonzero (boundaries are then exactly at multiples of flush_every as long as the
// metadata/attachment positions are multiples of it too).
void writeSample(Writer& w, const Sample& s, int flush_every) {
  for (const auto& sc : s.schemas) w.addSchema(sc);
  for (const auto& c : s.channels) w.addChannel(c);
  const int n = static_cast<int>(s.msgs.size());
  for (int i = 0; i < n; ++i) {
    if (i == n / 3) w.writeMetadata(s.md);
    if (i == 2 * n / 3) w.writeAttachment(s.att);
    const Got& g = s.msgs[i];
    Message m;
    m.channel_id = g.ch;
    m.sequence = g.seq;
    m.log_time = g.log_time;
    m.publish_time = g.publish_time;
    m.data = g.data;
    w.write(m);
    if (flush_every && (i + 1) % flush_every == 0) w.flushChunk();
  }
  w.close();
}

std::string sampleBytes(const WriterOptions& o, const Sample& s, int flush_every = 0) {
  Writer w;
  w.openMemory(o);
  writeSample(w, s, flush_every);
  return w.bytes();
}

std::string tempPath(const std::string& name) {
  return std::string(TERRACE_BINARY_DIR) + "/" + name + "." + std::to_string(::getpid()) + ".mcap.tmp";
}

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

bool isSubsequence(const std::vector<Got>& sub, const std::vector<Got>& all) {
  size_t j = 0;
  for (const Got& g : sub) {
    while (j < all.size() && !(all[j] == g)) ++j;
    if (j == all.size()) return false;
    ++j;
  }
  return true;
}

// ---------------------------------------------------------------- 1. conformance

TEST(McapConformance, OneMessageByteForByte) {
  B data;
  data.raw(kMagicStr);
  data.rec(0x01, omHeader());
  data.rec(0x03, omSchema());
  data.rec(0x04, omChannel());
  data.rec(0x05, omMessage());
  const std::string expected = finishNoSummary(data.s);
  ASSERT_EQ(expected.size(), 190u);
  ASSERT_EQ(crc32(data.s), 4213219615u);          // data_section_crc from the spec
  ASSERT_EQ(rdU32(expected, 190 - 8 - 4), 1875167664u);  // summary_crc from the spec

  WriterOptions o;
  o.chunked = false;
  o.summary = false;
  Writer w;
  w.openMemory(o);
  w.addSchema({1, "Example", "c", std::string("\x04\x05\x06", 3)});
  w.addChannel({1, 1, "example", "a", {{"foo", "bar"}}});
  Message m;
  m.channel_id = 1;
  m.sequence = 10;
  m.log_time = 2;
  m.publish_time = 1;
  m.data = std::string_view("\x01\x02\x03", 3);
  w.write(m);
  w.close();
  EXPECT_EQ(w.messageCount(), 1u);
  ASSERT_EQ(w.bytes().size(), 190u);
  EXPECT_TRUE(w.bytes() == expected);

  Scanned r = scanBytes(w.bytes());
  ASSERT_TRUE(r.e.ok()) << r.e.toString();
  ASSERT_EQ(r.msgs.size(), 1u);
  EXPECT_EQ(r.msgs[0], (Got{1, 10, 2, 1, std::string("\x01\x02\x03", 3)}));
  ASSERT_EQ(r.schemas.size(), 1u);
  EXPECT_EQ(r.schemas[0], (Schema{1, "Example", "c", std::string("\x04\x05\x06", 3)}));
  ASSERT_EQ(r.channels.size(), 1u);
  EXPECT_EQ(r.channels[0].metadata, (std::vector<std::pair<std::string, std::string>>{{"foo", "bar"}}));
  EXPECT_FALSE(r.summary.present);
  EXPECT_EQ(r.summary.data_section_crc, 4213219615u);
  EXPECT_EQ(r.summary.summary_crc, 1875167664u);
}

// ---------------------------------------------------------------- 2. round trips

void checkRoundTrip(const WriterOptions& o, const Sample& s) {
  Writer w;
  w.openMemory(o);
  writeSample(w, s, 0);
  const std::string bytes = w.bytes();
  Scanned r = scanBytes(bytes);
  ASSERT_TRUE(r.e.ok()) << r.e.toString();

  // content
  ASSERT_EQ(r.msgs.size(), s.msgs.size());
  EXPECT_TRUE(r.msgs == s.msgs);
  EXPECT_EQ(r.schemas, s.schemas);
  std::vector<Channel> used(s.channels.begin(), s.channels.end() - (o.chunked ? 1 : 0));
  if (o.chunked) {  // channels are delivered in first-message order, /silent never appears in the data
    std::vector<Channel> order;
    for (const Got& g : s.msgs)
      if (std::none_of(order.begin(), order.end(), [&](const Channel& c) { return c.id == g.ch; }))
        order.push_back(*std::find_if(s.channels.begin(), s.channels.end(), [&](const Channel& c) { return c.id == g.ch; }));
    EXPECT_EQ(r.channels, order);
  } else {
    EXPECT_EQ(r.channels, s.channels);
  }
  ASSERT_EQ(r.metadata.size(), 1u);
  EXPECT_EQ(r.metadata[0], s.md);
  ASSERT_EQ(r.attachments.size(), 1u);
  EXPECT_EQ(r.attachments[0], s.att);

  // statistics
  const Summary& sm = r.summary;
  ASSERT_TRUE(sm.present);
  ASSERT_TRUE(sm.has_statistics);
  EXPECT_EQ(sm.message_count, s.msgs.size());
  EXPECT_EQ(sm.schema_count, s.schemas.size());
  EXPECT_EQ(sm.channel_count, s.channels.size());
  EXPECT_EQ(sm.attachment_count, 1u);
  EXPECT_EQ(sm.metadata_count, 1u);
  EXPECT_EQ(sm.chunk_count, w.chunkCount());
  EXPECT_EQ(sm.chunk_count, sm.chunks.size());
  if (o.chunked) {
    EXPECT_GE(sm.chunk_count, 4u);
  } else {
    EXPECT_EQ(sm.chunk_count, 0u);
  }
  uint64_t tmin = UINT64_MAX, tmax = 0;
  std::map<uint16_t, uint64_t> counts;
  for (const Got& g : s.msgs) {
    tmin = std::min(tmin, g.log_time);
    tmax = std::max(tmax, g.log_time);
    ++counts[g.ch];
  }
  EXPECT_EQ(sm.message_start_time, tmin);
  EXPECT_EQ(sm.message_end_time, tmax);
  EXPECT_EQ(sm.channel_message_counts, counts);
  EXPECT_EQ(sm.schemas.size(), s.schemas.size());
  for (const Schema& sc : s.schemas) EXPECT_EQ(sm.schemas.at(sc.id), sc);
  EXPECT_EQ(sm.channels.size(), s.channels.size());
  for (const Channel& c : s.channels) EXPECT_EQ(sm.channels.at(c.id), c);
  ASSERT_EQ(sm.attachments.size(), 1u);
  EXPECT_EQ(bytes.at(sm.attachments[0].offset), '\x09');
  EXPECT_EQ(sm.attachments[0].name, s.att.name);
  EXPECT_EQ(sm.attachments[0].data_size, s.att.data.size());
  ASSERT_EQ(sm.metadata.size(), 1u);
  EXPECT_EQ(bytes.at(sm.metadata[0].offset), '\x0C');
  EXPECT_EQ(sm.metadata[0].length, 9 + rdU64(bytes, sm.metadata[0].offset + 1));

  // summary offsets: one per group, in the documented order, each pointing at its group
  std::vector<uint8_t> groups;
  for (const auto& g : sm.offsets) {
    groups.push_back(g.group_opcode);
    EXPECT_EQ(static_cast<uint8_t>(bytes.at(g.group_start)), g.group_opcode);
  }
  std::vector<uint8_t> want = {0x03, 0x04};
  if (o.chunked) want.push_back(0x08);
  want.insert(want.end(), {0x0A, 0x0D, 0x0B});
  EXPECT_EQ(groups, want);

  // chunk indexes point at real chunks; message indexes point at the right messages
  Reader rd = Reader::fromBytes(bytes);
  ASSERT_TRUE(rd.scan({}).ok());
  std::map<uint16_t, std::vector<uint32_t>> seq_by_index;  // channel -> sequences via MessageIndex
  for (const ChunkIndexInfo& ci : sm.chunks) {
    ASSERT_EQ(bytes.at(ci.chunk_start_offset), '\x06');
    EXPECT_EQ(ci.chunk_length, 9 + rdU64(bytes, ci.chunk_start_offset + 1));
    EXPECT_EQ(ci.compression, o.compression == Compression::Zstd ? "zstd" : "");
    std::string recs;
    ReadError e = rd.loadChunk(ci.chunk_start_offset, recs);
    ASSERT_TRUE(e.ok()) << e.toString();
    EXPECT_EQ(recs.size(), ci.uncompressed_size);
    EXPECT_LE(recs.size(), o.chunk_size + 200);
    ASSERT_FALSE(ci.message_index_offsets.empty());
    EXPECT_EQ(ci.message_index_offsets.front().second, ci.chunk_start_offset + ci.chunk_length);  // follow the chunk
    uint64_t mi_total = 0, cmin = UINT64_MAX, cmax = 0;
    uint16_t prev_id = 0;
    bool first = true;
    for (const auto& [ch, off] : ci.message_index_offsets) {
      EXPECT_TRUE(first || ch > prev_id);  // sorted by channel id
      first = false;
      prev_id = ch;
      ASSERT_EQ(bytes.at(off), '\x07');
      const uint64_t len = rdU64(bytes, off + 1);
      mi_total += 9 + len;
      EXPECT_EQ(rdU16(bytes, off + 9), ch);
      const uint32_t alen = rdU32(bytes, off + 11);
      ASSERT_EQ(alen % 16, 0u);
      ASSERT_EQ(len, 6u + alen);
      ASSERT_GT(alen, 0u);
      for (uint32_t k = 0; k < alen / 16; ++k) {
        const uint64_t lt = rdU64(bytes, off + 15 + 16 * k), mo = rdU64(bytes, off + 15 + 16 * k + 8);
        ASSERT_LE(mo + 31, recs.size());
        ASSERT_EQ(recs.at(mo), '\x05');
        EXPECT_EQ(rdU16(recs, mo + 9), ch);
        EXPECT_EQ(rdU64(recs, mo + 15), lt);
        seq_by_index[ch].push_back(rdU32(recs, mo + 11));
        cmin = std::min(cmin, lt);
        cmax = std::max(cmax, lt);
      }
    }
    EXPECT_EQ(mi_total, ci.message_index_length);
    EXPECT_EQ(ci.message_start_time, cmin);
    EXPECT_EQ(ci.message_end_time, cmax);
  }
  if (o.chunked) {
    std::map<uint16_t, std::vector<uint32_t>> want_seq;
    for (const Got& g : s.msgs) want_seq[g.ch].push_back(g.seq);
    EXPECT_EQ(seq_by_index, want_seq);  // every message indexed exactly once, in write order
  }
}

TEST(McapRoundTrip, ChunkedZstd) {
  WriterOptions o;
  o.profile = "terrace";
  o.library = "terrace-mcap test";
  o.chunk_size = 700;
  checkRoundTrip(o, sampleContent(300));
  Reader rd = Reader::fromBytes(sampleBytes(o, sampleContent(10)));
  EXPECT_EQ(rd.profile(), "terrace");
  EXPECT_EQ(rd.library(), "terrace-mcap test");
}

TEST(McapRoundTrip, ChunkedNone) {
  WriterOptions o;
  o.compression = Compression::None;
  o.chunk_size = 500;
  checkRoundTrip(o, sampleContent(300));
}

TEST(McapRoundTrip, ChunkedZstdNoCrc) {
  WriterOptions o;
  o.chunk_size = 600;
  o.data_crc = false;
  o.chunk_crc = false;
  checkRoundTrip(o, sampleContent(200));
}

TEST(McapRoundTrip, UnchunkedWithSummary) {
  WriterOptions o;
  o.chunked = false;
  checkRoundTrip(o, sampleContent(100));
}

TEST(McapRoundTrip, EmptyFile) {
  for (bool summary : {true, false}) {
    WriterOptions o;
    o.summary = summary;
    Writer w;
    w.openMemory(o);
    w.close();
    Scanned r = scanBytes(w.bytes());
    ASSERT_TRUE(r.e.ok()) << r.e.toString();
    EXPECT_TRUE(r.msgs.empty());
    EXPECT_EQ(r.summary.present, summary);
    EXPECT_EQ(r.summary.message_count, 0u);
  }
}

TEST(McapRoundTrip, FileModeFlushChunkReachesDisk) {
  const std::string path = tempPath("flush");
  Sample s = sampleContent(40);
  WriterOptions o;
  {
    Writer w;
    w.open(path, o);
    for (const auto& sc : s.schemas) w.addSchema(sc);
    for (const auto& c : s.channels) w.addChannel(c);
    for (int i = 0; i < 20; ++i) {
      Message m;
      m.channel_id = s.msgs[i].ch;
      m.sequence = s.msgs[i].seq;
      m.log_time = s.msgs[i].log_time;
      m.publish_time = s.msgs[i].publish_time;
      m.data = s.msgs[i].data;
      w.write(m);
    }
    w.flushChunk();
    // As after a SIGKILL: the file on disk holds the header and the first chunk.
    Scanned r = scanBytes(readFile(path));
    EXPECT_EQ(r.e.status, ReadStatus::Truncated) << r.e.toString();
    EXPECT_EQ(r.msgs, std::vector<Got>(s.msgs.begin(), s.msgs.begin() + 20));
    w.close();
  }
  Scanned r = scanBytes(readFile(path));
  EXPECT_TRUE(r.e.ok()) << r.e.toString();
  EXPECT_EQ(r.msgs.size(), 20u);
  Reader rd(path);
  EXPECT_TRUE(rd.scan({}).ok());
  ::unlink(path.c_str());
}

TEST(McapApi, Errors) {
  Writer w;
  try {
    w.open("/nonexistent-dir/x.mcap", {});
    FAIL() << "open should throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.mcap"), std::string::npos);
  }
  try {
    Reader r("/nonexistent-dir/y.mcap");
    FAIL() << "Reader should throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/y.mcap"), std::string::npos);
  }
  w.openMemory({});
  EXPECT_THROW(w.addSchema({0, "s", "e", ""}), Error);
  w.addSchema({1, "s", "e", ""});
  EXPECT_THROW(w.addSchema({1, "s", "e", ""}), Error);
  EXPECT_THROW(w.addChannel({1, 5, "/t", "json", {}}), Error);
  w.addChannel({1, 1, "/t", "json", {}});
  EXPECT_THROW(w.addChannel({1, 1, "/t", "json", {}}), Error);
  Message m;
  m.channel_id = 2;
  EXPECT_THROW(w.write(m), Error);
  w.close();
  EXPECT_THROW(w.write(m), Error);
}

// ---------------------------------------------------------------- 3. determinism

TEST(McapDeterminism, SameCallsSameBytes) {
  for (Compression c : {Compression::Zstd, Compression::None}) {
    WriterOptions o;
    o.compression = c;
    o.chunk_size = 1000;
    const Sample s = sampleContent(500);
    const std::string a = sampleBytes(o, s), b = sampleBytes(o, s);
    EXPECT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b);
    // file mode writes the same bytes as memory mode
    const std::string path = tempPath("determinism");
    {
      Writer w;
      w.open(path, o);
      writeSample(w, s, 0);
    }
    EXPECT_TRUE(readFile(path) == a);
    ::unlink(path.c_str());
  }
}

// ---------------------------------------------------------------- 4. truncation

void checkTruncation(const WriterOptions& o, int flush_every) {
  const Sample s = sampleContent(30);  // metadata at 10, attachment at 20: multiples of flush_every
  const std::string full = sampleBytes(o, s, flush_every);
  Scanned whole = scanBytes(full);
  ASSERT_TRUE(whole.e.ok()) << whole.e.toString();
  ASSERT_EQ(whole.msgs, s.msgs);
  if (o.chunked) {
    ASSERT_EQ(whole.summary.chunks.size(), 30u / flush_every);
  }
  for (size_t cut = 0; cut < full.size(); ++cut) {
    Scanned r = scanBytes(full.substr(0, cut));
    ASSERT_EQ(r.e.status, ReadStatus::Truncated) << "cut " << cut << ": " << r.e.toString();
    ASSERT_LE(r.e.offset, cut);
    ASSERT_FALSE(r.e.record.empty());
    ASSERT_LE(r.msgs.size(), s.msgs.size());
    ASSERT_TRUE(std::equal(r.msgs.begin(), r.msgs.end(), s.msgs.begin())) << "cut " << cut;
    if (o.chunked) {
      ASSERT_EQ(r.msgs.size() % flush_every, 0u) << "cut " << cut << " split a chunk";
    }
  }
}

TEST(McapTruncation, EveryOffsetChunkedZstd) {
  WriterOptions o;
  o.chunk_size = 1 << 20;
  checkTruncation(o, 5);
}

TEST(McapTruncation, EveryOffsetChunkedNone) {
  WriterOptions o;
  o.compression = Compression::None;
  o.chunk_size = 1 << 20;
  checkTruncation(o, 5);
}

TEST(McapTruncation, EveryOffsetUnchunked) {
  WriterOptions o;
  o.chunked = false;
  checkTruncation(o, 0);
}

// ---------------------------------------------------------------- 5. bit flips

void checkBitFlips(const WriterOptions& o) {
  const Sample s = sampleContent(24);
  const std::string full = sampleBytes(o, s, 4);
  Scanned whole = scanBytes(full);
  ASSERT_TRUE(whole.e.ok()) << whole.e.toString();
  const auto& chunks = whole.summary.chunks;
  ASSERT_EQ(chunks.size(), 6u);
  size_t corrupt = 0, truncated = 0, rejected_at_chunk = 0, semantically_unchanged = 0;
  for (size_t byte = 0; byte < full.size(); ++byte) {
    int chunk = -1;
    for (size_t k = 0; k < chunks.size(); ++k)
      if (byte >= chunks[k].chunk_start_offset && byte < chunks[k].chunk_start_offset + chunks[k].chunk_length)
        chunk = static_cast<int>(k);
    for (int bit = 0; bit < 8; ++bit) {
      std::string bad = full;
      bad[byte] = static_cast<char>(bad[byte] ^ (1 << bit));
      Scanned r = scanBytes(bad);
      ASSERT_NE(r.e.status, ReadStatus::Ok) << "flip byte " << byte << " bit " << bit << " went unnoticed";
      (r.e.status == ReadStatus::Corrupt ? corrupt : truncated)++;
      if (chunk >= 0) {
        ASSERT_EQ(r.e.status, ReadStatus::Corrupt) << "flip byte " << byte << " bit " << bit << ": " << r.e.toString();
        // Messages only come from intact chunks: never a modified message. (A flip outside the
        // chunks, e.g. MessageIndex opcode 0x07 -> Message 0x05, can surface a bogus top-level
        // message before the data-section CRC reports Corrupt; the status is never Ok.)
        ASSERT_TRUE(isSubsequence(r.msgs, s.msgs)) << "flip byte " << byte << " bit " << bit << ": " << r.e.toString();
        if (byte >= chunks[chunk].chunk_start_offset + 9) {  // header fields or records
          ASSERT_TRUE(std::equal(r.msgs.begin(), r.msgs.end(), s.msgs.begin())) << "flip byte " << byte << " bit " << bit;
          const size_t before = 4 * static_cast<size_t>(chunk);
          if (r.msgs.size() == before) {  // the damaged chunk delivered nothing and was named
            ASSERT_EQ(r.e.record, "Chunk");
            ASSERT_EQ(r.e.offset, chunks[chunk].chunk_start_offset);
            ++rejected_at_chunk;
          } else {
            // Only possible when the flip did not change the decompressed records (zstd ignores
            // e.g. the frame header's unused bit); the data-section CRC then reports Corrupt.
            ASSERT_EQ(o.compression, Compression::Zstd) << "flip byte " << byte << " bit " << bit;
            ASSERT_GE(r.msgs.size(), before + 4);
            ++semantically_unchanged;
          }
        }
      }
    }
  }
  EXPECT_GT(corrupt, 0u);
  ::testing::Test::RecordProperty("flips_corrupt", static_cast<int>(corrupt));
  ::testing::Test::RecordProperty("flips_truncated", static_cast<int>(truncated));
  std::printf("[bitflip] %zu flips: %zu Corrupt, %zu Truncated; in-chunk flips rejected at the chunk: %zu, "
              "zstd-ignored bits caught later by the data CRC: %zu\n",
              full.size() * 8, corrupt, truncated, rejected_at_chunk, semantically_unchanged);
}

TEST(McapBitFlip, EveryBitChunkedZstd) {
  WriterOptions o;
  o.chunk_size = 1 << 20;
  checkBitFlips(o);
}

TEST(McapBitFlip, EveryBitChunkedNone) {
  WriterOptions o;
  o.compression = Compression::None;
  o.chunk_size = 1 << 20;
  checkBitFlips(o);
}

TEST(McapBitFlip, GarbageNeverCrashes) {
  // Random garbage after a valid magic + header, and pathological lengths.
  uint64_t x = 0x9E3779B97F4A7C15ull;
  for (int iter = 0; iter < 3000; ++iter) {
    B b;
    b.raw(kMagicStr).rec(0x01, omHeader());
    const int n = iter % 200;
    for (int i = 0; i < n; ++i) {
      x ^= x << 13;
      x ^= x >> 7;
      x ^= x << 17;
      b.u8(static_cast<uint8_t>(x));
    }
    Scanned r = scanBytes(b.s);
    ASSERT_NE(r.e.status, ReadStatus::Ok);
  }
  // A chunk claiming 1 GiB uncompressed from a few bytes, and one claiming more than 1 GiB.
  for (uint64_t usize : {uint64_t(1) << 30, (uint64_t(1) << 30) + 1, ~uint64_t(0)}) {
    B chunk;
    chunk.u64(0).u64(0).u64(usize).u32(0).str("zstd").u64(4).u32(0xFD2FB528u);
    B b;
    b.raw(kMagicStr).rec(0x01, omHeader()).rec(0x06, chunk.s);
    Scanned r = scanBytes(finishNoSummary(b.s));
    EXPECT_EQ(r.e.status, ReadStatus::Corrupt) << r.e.toString();
  }
  // Huge record length.
  B b;
  b.raw(kMagicStr).rec(0x01, omHeader()).u8(0x05).u64(~uint64_t(0)).u32(0);
  EXPECT_EQ(scanBytes(b.s).e.status, ReadStatus::Truncated);
  EXPECT_EQ(scanBytes(b.s).e.record, "Message");
}

// ---------------------------------------------------------------- 6. unknown opcodes and other rules

TEST(McapRules, UnknownOpcodesOutsideChunksAreSkipped) {
  B data;
  data.raw(kMagicStr);
  data.rec(0x01, omHeader());
  data.rec(0x80, "private project record");
  data.rec(0x03, omSchema("newer-schema-field"));  // extra trailing bytes: ignored
  data.rec(0xFF, "");
  data.rec(0x04, omChannel());
  data.rec(0x7F, B().u64(12345).s);  // reserved for future spec records
  data.rec(0x05, omMessage());
  Scanned r = scanBytes(finishNoSummary(data.s));
  ASSERT_TRUE(r.e.ok()) << r.e.toString();
  ASSERT_EQ(r.msgs.size(), 1u);
  EXPECT_EQ(r.msgs[0], (Got{1, 10, 2, 1, std::string("\x01\x02\x03", 3)}));
  ASSERT_EQ(r.schemas.size(), 1u);
  EXPECT_EQ(r.schemas[0].data, std::string("\x04\x05\x06", 3));
}

std::string chunkOf(const std::string& records, uint64_t start = 2, uint64_t end = 2) {
  return B().u64(start).u64(end).u64(records.size()).u32(crc32(records)).str("").u64(records.size()).raw(records).s;
}

TEST(McapRules, CorruptCases) {
  auto build = [](const std::vector<std::pair<uint8_t, std::string>>& recs) {
    B data;
    data.raw(kMagicStr).rec(0x01, omHeader());
    for (const auto& [op, c] : recs) data.rec(op, c);
    return scanBytes(finishNoSummary(data.s));
  };
  // A valid chunk is accepted.
  std::string good = B().rec(0x03, omSchema()).rec(0x04, omChannel()).rec(0x05, omMessage()).s;
  Scanned ok = build({{0x06, chunkOf(good)}});
  ASSERT_TRUE(ok.e.ok()) << ok.e.toString();
  EXPECT_EQ(ok.msgs.size(), 1u);
  // A private record inside a chunk.
  std::string priv = B().rec(0x03, omSchema()).rec(0x04, omChannel()).rec(0x80, "x").rec(0x05, omMessage()).s;
  Scanned r = build({{0x06, chunkOf(priv)}});
  EXPECT_EQ(r.e.status, ReadStatus::Corrupt);
  EXPECT_EQ(r.e.record, "Chunk");
  EXPECT_TRUE(r.msgs.empty() && r.channels.empty());  // nothing delivered from the bad chunk
  // Metadata inside a chunk.
  r = build({{0x06, chunkOf(B().rec(0x0C, B().str("m").u32(0).s).s)}});
  EXPECT_EQ(r.e.status, ReadStatus::Corrupt);
  // Wrong message_start_time in the chunk.
  r = build({{0x06, chunkOf(good, 1, 2)}});
  EXPECT_EQ(r.e.status, ReadStatus::Corrupt);
  // Message before its channel (outside and inside chunks).
  r = build({{0x03, omSchema()}, {0x05, omMessage()}, {0x04, omChannel()}});
  EXPECT_EQ(r.e.status, ReadStatus::Corrupt);
  EXPECT_EQ(r.e.record, "Message");
  r = build({{0x06, chunkOf(B().rec(0x03, omSchema()).rec(0x05, omMessage()).rec(0x04, omChannel()).s)}});
  EXPECT_EQ(r.e.status, ReadStatus::Corrupt);
  // Opcode 0x00.
  r = build({{0x00, "zz"}});
  EXPECT_EQ(r.e.status, ReadStatus::Corrupt);
  EXPECT_EQ(r.e.offset, 8u + 9 + 8);
  // Channel whose schema is unknown.
  r = build({{0x04, omChannel()}});
  EXPECT_EQ(r.e.status, ReadStatus::Corrupt);
  // Missing DataEnd: file ends after the messages.
  B nodataend;
  nodataend.raw(kMagicStr).rec(0x01, omHeader()).rec(0x03, omSchema());
  EXPECT_EQ(scanBytes(nodataend.s).e.status, ReadStatus::Truncated);
  // Bytes after the trailing magic.
  B d;
  d.raw(kMagicStr).rec(0x01, omHeader());
  std::string extra = finishNoSummary(d.s) + "x";
  EXPECT_EQ(scanBytes(extra).e.status, ReadStatus::Corrupt);
  // Bad data section CRC.
  std::string f = finishNoSummary(d.s);
  std::string badcrc = f;
  badcrc[8 + 9 + 8 + 9] ^= 1;  // DataEnd.data_section_crc
  EXPECT_EQ(scanBytes(badcrc).e.status, ReadStatus::Corrupt);
  EXPECT_EQ(scanBytes(badcrc).e.record, "DataEnd");
}

}  // namespace
