// MCAP reader. See mcap.hpp for the contract.
//
// Robustness rules: every length is checked against the bytes that remain before anything is
// allocated or read; zstd output is bounded by the chunk's declared uncompressed_size (itself
// capped at 1 GiB) and the output buffer grows with the actual decompressed bytes, so a tiny
// input cannot make the reader allocate a large buffer up front.
#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zstd.h>

#include "logs/mcap/mcap.hpp"
#include "logs/mcap/mcap_internal.hpp"

namespace terrace::mcap {

using detail::Buf;

namespace {

constexpr uint64_t kMaxChunkUncompressed = uint64_t(1) << 30;  // 1 GiB
constexpr size_t kFooterRecordSize = 1 + 8 + 20;

// Bounds-checked little-endian cursor over a byte range.
struct Cur {
  const uint8_t* p;
  uint64_t n;

  bool need(uint64_t k) const { return k <= n; }
  template <class T>
  bool num(T& v) {
    if (n < sizeof(T)) return false;
    std::memcpy(&v, p, sizeof(T));
    p += sizeof(T);
    n -= sizeof(T);
    return true;
  }
  bool view(uint64_t len, std::string_view& out) {
    if (len > n) return false;
    out = std::string_view(reinterpret_cast<const char*>(p), static_cast<size_t>(len));
    p += len;
    n -= len;
    return true;
  }
  bool str32(std::string_view& out) {
    uint32_t len;
    return num(len) && view(len, out);
  }
  bool str32(std::string& out) {
    std::string_view v;
    if (!str32(v)) return false;
    out.assign(v);
    return true;
  }
  bool bytes64(std::string_view& out) {
    uint64_t len;
    return num(len) && view(len, out);
  }
  bool strMap(std::vector<std::pair<std::string, std::string>>& out) {
    uint32_t len;
    std::string_view body;
    if (!num(len) || !view(len, body)) return false;
    Cur m{reinterpret_cast<const uint8_t*>(body.data()), body.size()};
    out.clear();
    while (m.n > 0) {
      std::string_view k, v;
      if (!m.str32(k) || !m.str32(v)) return false;
      out.emplace_back(std::string(k), std::string(v));
    }
    return true;
  }
};

ReadError err(ReadStatus s, uint64_t off, std::string rec, std::string what) {
  ReadError e;
  e.status = s;
  e.offset = off;
  e.record = std::move(rec);
  e.what = std::move(what);
  return e;
}

bool parseSchema(Cur c, Schema& s) {
  std::string_view data;
  return c.num(s.id) && c.str32(s.name) && c.str32(s.encoding) && c.str32(data) && (s.data.assign(data), true);
}

bool parseChannel(Cur c, Channel& ch) {
  return c.num(ch.id) && c.num(ch.schema_id) && c.str32(ch.topic) && c.str32(ch.message_encoding) &&
         c.strMap(ch.metadata);
}

bool parseMessage(Cur c, Message& m) {
  if (!(c.num(m.channel_id) && c.num(m.sequence) && c.num(m.log_time) && c.num(m.publish_time))) return false;
  m.data = std::string_view(reinterpret_cast<const char*>(c.p), static_cast<size_t>(c.n));
  return true;
}

std::string parseChunkIndex(Cur c, ChunkIndexInfo& ci) {
  uint32_t mlen;
  std::string_view map;
  if (!(c.num(ci.message_start_time) && c.num(ci.message_end_time) && c.num(ci.chunk_start_offset) &&
        c.num(ci.chunk_length) && c.num(mlen) && c.view(mlen, map) && c.num(ci.message_index_length) &&
        c.str32(ci.compression) && c.num(ci.compressed_size) && c.num(ci.uncompressed_size)))
    return "ChunkIndex fields exceed the record";
  if (mlen % 10 != 0) return "ChunkIndex message_index_offsets length is not a multiple of 10";
  Cur m{reinterpret_cast<const uint8_t*>(map.data()), map.size()};
  while (m.n > 0) {
    uint16_t id;
    uint64_t off;
    m.num(id);
    m.num(off);
    ci.message_index_offsets.emplace_back(id, off);
  }
  return {};
}

struct Event {
  uint8_t kind;  // 0 schema, 1 channel, 2 message
  uint32_t idx;
};

struct SeenRecord {
  uint64_t offset, length;
};

bool seen(const std::vector<SeenRecord>& v, uint64_t off, uint64_t len) {
  auto it = std::lower_bound(v.begin(), v.end(), off, [](const SeenRecord& r, uint64_t o) { return r.offset < o; });
  return it != v.end() && it->offset == off && it->length == len;
}

}  // namespace

const char* toString(ReadStatus s) {
  switch (s) {
    case ReadStatus::Ok: return "Ok";
    case ReadStatus::Truncated: return "Truncated";
    case ReadStatus::Corrupt: return "Corrupt";
  }
  return "?";
}

std::string ReadError::toString() const {
  if (status == ReadStatus::Ok) return "Ok";
  return std::string(mcap::toString(status)) + " at " + std::to_string(offset) + " (" + record + "): " + what;
}

struct Reader::State {
  ZSTD_DCtx* dctx = nullptr;
  Buf decomp;
  std::map<uint16_t, Schema> schemas;
  std::map<uint16_t, Channel> channels;
  std::vector<uint8_t> chan_known = std::vector<uint8_t>(65536, 0);
  std::vector<Schema> pend_schemas;
  std::vector<Channel> pend_channels;
  std::vector<Message> pend_msgs;
  std::vector<Event> events;
  std::vector<SeenRecord> seen_chunks, seen_attachments, seen_metadata;

  ~State() {
    if (dctx) ZSTD_freeDCtx(dctx);
  }

  void reset() {
    schemas.clear();
    channels.clear();
    std::fill(chan_known.begin(), chan_known.end(), 0);
    seen_chunks.clear();
    seen_attachments.clear();
    seen_metadata.clear();
  }

  // Decompresses a zstd frame of exactly `usize` bytes into decomp. Returns "" or an error.
  std::string unzstd(const uint8_t* src, size_t csize, uint64_t usize) {
    unsigned long long fcs = ZSTD_getFrameContentSize(src, csize);
    if (fcs == ZSTD_CONTENTSIZE_ERROR) return "records are not a zstd frame";
    if (fcs != ZSTD_CONTENTSIZE_UNKNOWN && fcs != usize) return "zstd frame content size differs from uncompressed_size";
    if (!dctx) {
      dctx = ZSTD_createDCtx();
      if (!dctx) throw std::bad_alloc();
    }
    ZSTD_DCtx_reset(dctx, ZSTD_reset_session_only);
    size_t cap = static_cast<size_t>(std::min<uint64_t>(usize, std::max<uint64_t>(uint64_t(1) << 16, uint64_t(csize) * 8)));
    decomp.resize(cap);
    ZSTD_inBuffer in{src, csize, 0};
    ZSTD_outBuffer out{decomp.data(), cap, 0};
    for (;;) {
      if (out.pos == out.size && out.size < usize) {  // grow with the actual output
        size_t nc = static_cast<size_t>(std::min<uint64_t>(usize, uint64_t(out.size) * 2 + 4096));
        decomp.resize(nc);
        out.dst = decomp.data();
        out.size = nc;
      }
      const size_t in_before = in.pos, out_before = out.pos;
      size_t r;
      if (out.pos == out.size) {  // full at usize: any further output means the frame is too large
        uint8_t probe;
        ZSTD_outBuffer po{&probe, 1, 0};
        r = ZSTD_decompressStream(dctx, &po, &in);
        if (ZSTD_isError(r)) return std::string("zstd: ") + ZSTD_getErrorName(r);
        if (po.pos != 0) return "decompressed data larger than uncompressed_size";
      } else {
        r = ZSTD_decompressStream(dctx, &out, &in);
        if (ZSTD_isError(r)) return std::string("zstd: ") + ZSTD_getErrorName(r);
      }
      if (r == 0 && in.pos == in.size) break;  // frame(s) complete and flushed, all input used
      // With input left or output space free, zstd always makes progress; no progress means
      // the frame needs input that is not there.
      if (in.pos == in_before && out.pos == out_before) return "zstd frame is incomplete";
    }
    if (out.pos != usize) return "decompressed size differs from uncompressed_size";
    decomp.resize(out.pos);
    return {};
  }

  // Parses a Chunk record's content and yields its uncompressed records.
  // On failure returns a non-empty message.
  std::string decodeChunk(const uint8_t* content, uint64_t len, uint64_t& ms, uint64_t& me,
                                 std::string_view& records) {
    Cur c{content, len};
    uint64_t usize;
    uint32_t ucrc;
    std::string_view comp, recs;
    if (!(c.num(ms) && c.num(me) && c.num(usize) && c.num(ucrc) && c.str32(comp)))
      return "chunk header fields exceed the record";
    if (!c.bytes64(recs)) return "chunk records length exceeds the record";
    if (usize > kMaxChunkUncompressed) return "uncompressed_size " + std::to_string(usize) + " exceeds 1 GiB";
    if (comp.empty()) {
      if (recs.size() != usize) return "uncompressed chunk: records length differs from uncompressed_size";
      records = recs;
    } else if (comp == "zstd") {
      std::string e = unzstd(reinterpret_cast<const uint8_t*>(recs.data()), recs.size(), usize);
      if (!e.empty()) return e;
      records = decomp.view();
    } else {
      std::string shown(comp.substr(0, 32));
      for (char& ch : shown)
        if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) > 0x7e) ch = '?';
      return "unsupported chunk compression \"" + shown + "\"";
    }
    if (ucrc != 0 && detail::crc32(records.data(), records.size()) != ucrc) return "chunk CRC mismatch";
    return {};
  }
};

struct Reader::Storage {
  std::string owned;
  void* map = nullptr;
  size_t map_size = 0;
  ~Storage() {
    if (map) ::munmap(map, map_size);
  }
};

Reader::Reader(std::string bytes, int) : storage_(std::make_unique<Storage>()), st_(std::make_unique<State>()) {
  storage_->owned = std::move(bytes);
  base_ = storage_->owned.data();
  size_ = storage_->owned.size();
  parseHeader();
}

Reader::Reader(const std::string& path, bool map) : Reader(std::string(), 0) {
  if (!map) {
    *this = Reader(path);
    return;
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error("mcap reader: cannot open " + path + ": " + std::strerror(errno));
  struct stat sb {};
  if (::fstat(fd, &sb) != 0) {
    const int e = errno;
    ::close(fd);
    throw Error("mcap reader: cannot stat " + path + ": " + std::strerror(e));
  }
  if (sb.st_size > 0) {
    void* m = ::mmap(nullptr, static_cast<size_t>(sb.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
    if (m == MAP_FAILED) {
      const int e = errno;
      ::close(fd);
      throw Error("mcap reader: cannot map " + path + ": " + std::strerror(e));
    }
    storage_->map = m;
    storage_->map_size = static_cast<size_t>(sb.st_size);
    base_ = static_cast<const char*>(m);
    size_ = storage_->map_size;
  }
  ::close(fd);
  parseHeader();
}

void Reader::parseHeader() {
  // Best-effort header parse so profile()/library() work before scan().
  const auto* d = reinterpret_cast<const uint8_t*>(base_);
  if (size_ >= 17 && std::memcmp(d, kMagic, 8) == 0 && d[8] == static_cast<uint8_t>(Op::Header)) {
    uint64_t len;
    std::memcpy(&len, d + 9, 8);
    if (len <= size_ - 17) {
      Cur c{d + 17, len};
      std::string p, l;
      if (c.str32(p) && c.str32(l)) {
        profile_ = std::move(p);
        library_ = std::move(l);
      }
    }
  }
}

Reader::Reader(const std::string& path) : st_(std::make_unique<State>()) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error("mcap reader: cannot open " + path + ": " + std::strerror(errno));
  std::string bytes;
  struct stat sb {};
  if (::fstat(fd, &sb) == 0 && sb.st_size > 0) bytes.reserve(static_cast<size_t>(sb.st_size));
  char buf[1 << 16];
  for (;;) {
    ssize_t r = ::read(fd, buf, sizeof buf);
    if (r < 0) {
      if (errno == EINTR) continue;
      int e = errno;
      ::close(fd);
      throw Error("mcap reader: cannot read " + path + ": " + std::strerror(e));
    }
    if (r == 0) break;
    bytes.append(buf, static_cast<size_t>(r));
  }
  ::close(fd);
  *this = Reader(std::move(bytes), 0);
}

Reader Reader::fromBytes(std::string bytes) { return Reader(std::move(bytes), 0); }
Reader::Reader(Reader&&) noexcept = default;
Reader& Reader::operator=(Reader&&) noexcept = default;
Reader::~Reader() = default;

const std::string& Reader::profile() const { return profile_; }
const std::string& Reader::library() const { return library_; }

ReadError Reader::loadChunk(uint64_t off, std::string& records) {
  const auto* d = reinterpret_cast<const uint8_t*>(base_);
  const uint64_t size = size_;
  if (off > size || size - off < 9) return err(ReadStatus::Truncated, off, "Chunk", "chunk offset past end of file");
  if (d[off] != static_cast<uint8_t>(Op::Chunk))
    return err(ReadStatus::Corrupt, off, opcodeName(d[off]), "not a Chunk record");
  uint64_t len;
  std::memcpy(&len, d + off + 1, 8);
  if (len > size - off - 9) return err(ReadStatus::Truncated, off, "Chunk", "chunk extends past end of file");
  uint64_t ms, me;
  std::string_view recs;
  std::string e = st_->decodeChunk(d + off + 9, len, ms, me, recs);
  if (!e.empty()) return err(ReadStatus::Corrupt, off, "Chunk", e);
  records.assign(recs);
  return {};
}

uint64_t Reader::chunksRead() const { return st_->seen_chunks.size(); }

ReadError Reader::readIndex() {
  summary_ = Summary{};
  const auto* d = reinterpret_cast<const uint8_t*>(base_);
  const uint64_t size = size_;
  if (size < 8 + kFooterRecordSize + 8 || std::memcmp(d + size - 8, kMagic, 8) != 0 ||
      d[size - 8 - kFooterRecordSize] != static_cast<uint8_t>(Op::Footer))
    return err(ReadStatus::Truncated, size, "Footer", "no footer: the file is not complete (scan it instead)");
  const uint64_t footer = size - 8 - kFooterRecordSize;
  Cur f{d + footer + 9, kFooterRecordSize - 9};
  uint64_t summary_start = 0, offset_start = 0;
  f.num(summary_start), f.num(offset_start);
  if (summary_start == 0) return err(ReadStatus::Corrupt, footer, "Footer", "the file has no summary section");
  const uint64_t end = offset_start != 0 ? offset_start : footer;
  if (summary_start > end || end > footer) return err(ReadStatus::Corrupt, footer, "Footer", "summary offsets out of range");
  for (uint64_t pos = summary_start; pos < end;) {
    if (end - pos < 9) return err(ReadStatus::Corrupt, pos, "summary", "record prefix overruns the summary");
    const uint8_t op = d[pos];
    uint64_t len;
    std::memcpy(&len, d + pos + 1, 8);
    if (len > end - pos - 9) return err(ReadStatus::Corrupt, pos, opcodeName(op), "record overruns the summary");
    Cur c{d + pos + 9, len};
    switch (static_cast<Op>(op)) {
      case Op::Schema: {
        Schema sc;
        if (!parseSchema(c, sc)) return err(ReadStatus::Corrupt, pos, "Schema", "fields exceed the record");
        summary_.schemas.emplace(sc.id, sc);
        break;
      }
      case Op::Channel: {
        Channel ch;
        if (!parseChannel(c, ch)) return err(ReadStatus::Corrupt, pos, "Channel", "fields exceed the record");
        summary_.channels.emplace(ch.id, ch);
        break;
      }
      case Op::ChunkIndex: {
        ChunkIndexInfo ci;
        if (std::string e = parseChunkIndex(c, ci); !e.empty()) return err(ReadStatus::Corrupt, pos, "ChunkIndex", e);
        summary_.chunks.push_back(std::move(ci));
        break;
      }
      case Op::MetadataIndex: {
        MetadataIndexInfo m;
        if (!(c.num(m.offset) && c.num(m.length) && c.str32(m.name)))
          return err(ReadStatus::Corrupt, pos, "MetadataIndex", "fields exceed the record");
        summary_.metadata.push_back(std::move(m));
        break;
      }
      default: break;  // statistics, attachment indexes, ...: not needed to seek
    }
    pos += 9 + len;
  }
  summary_.present = true;
  summary_.summary_start = summary_start;
  summary_.summary_offset_start = offset_start;
  return {};
}

ReadError Reader::chunkMessages(const ChunkIndexInfo& ci, const std::function<void(const Message&)>& visit) {
  std::string records;
  if (ReadError e = loadChunk(ci.chunk_start_offset, records); !e.ok()) return e;
  Cur r{reinterpret_cast<const uint8_t*>(records.data()), records.size()};
  while (r.n > 0) {
    uint8_t op;
    uint64_t len;
    if (!r.num(op) || !r.num(len) || len > r.n)
      return err(ReadStatus::Corrupt, ci.chunk_start_offset, "Chunk", "inner record overruns the chunk");
    Cur ic{r.p, len};
    r.p += len;
    r.n -= len;
    if (op != static_cast<uint8_t>(Op::Message)) continue;
    Message m;
    if (!parseMessage(ic, m)) return err(ReadStatus::Corrupt, ci.chunk_start_offset, "Chunk", "inner Message fields exceed the record");
    visit(m);
  }
  return {};
}

ReadError Reader::metadataAt(const MetadataIndexInfo& mi, MetadataRecord& out) {
  const auto* d = reinterpret_cast<const uint8_t*>(base_);
  const uint64_t size = size_;
  if (mi.offset > size || mi.length < 9 || mi.length > size - mi.offset || d[mi.offset] != static_cast<uint8_t>(Op::Metadata))
    return err(ReadStatus::Corrupt, mi.offset, "Metadata", "the MetadataIndex does not point at a Metadata record");
  Cur c{d + mi.offset + 9, mi.length - 9};
  if (!c.str32(out.name) || !c.strMap(out.entries)) return err(ReadStatus::Corrupt, mi.offset, "Metadata", "fields exceed the record");
  return {};
}

ReadError Reader::scan(const Visitor& vis) {
  State& st = *st_;
  st.reset();
  summary_ = Summary{};
  const auto* d = reinterpret_cast<const uint8_t*>(base_);
  const uint64_t size = size_;

  // ---- leading magic
  if (size < 8) {
    if (std::memcmp(d, kMagic, size) == 0) return err(ReadStatus::Truncated, 0, "magic", "file ends inside the magic");
    return err(ReadStatus::Corrupt, 0, "magic", "bad magic");
  }
  if (std::memcmp(d, kMagic, 8) != 0) return err(ReadStatus::Corrupt, 0, "magic", "bad magic");

  // A file that ends with a well-formed Footer + magic is complete; a record that overruns it
  // is then a corrupt length rather than a truncation.
  bool trailer_complete = false;
  if (size >= 8 + kFooterRecordSize + 8 && std::memcmp(d + size - 8, kMagic, 8) == 0 &&
      d[size - 8 - kFooterRecordSize] == static_cast<uint8_t>(Op::Footer)) {
    uint64_t flen;
    std::memcpy(&flen, d + size - 8 - kFooterRecordSize + 1, 8);
    trailer_complete = flen == 20;
  }

  uint64_t pos = 8;
  uint8_t op = 0;
  uint64_t len = 0;
  // Reads the record prefix at pos; on failure returns a non-Ok error.
  auto next = [&](const char* expect) -> ReadError {
    const ReadStatus ts = trailer_complete ? ReadStatus::Corrupt : ReadStatus::Truncated;
    if (pos == size) return err(ts, pos, expect, std::string("file ends before ") + expect);
    if (size - pos < 9) return err(ts, pos, opcodeName(d[pos]), "file ends inside a record prefix");
    op = d[pos];
    std::memcpy(&len, d + pos + 1, 8);
    if (len > size - pos - 9)
      return err(ts, pos, opcodeName(op),
                 "record length " + std::to_string(len) + " exceeds the " + std::to_string(size - pos - 9) +
                     " bytes that remain" + (trailer_complete ? " (the file has a complete footer)" : ""));
    return {};
  };
  auto corrupt = [&](std::string what) { return err(ReadStatus::Corrupt, pos, opcodeName(op), std::move(what)); };

  // ---- Header
  if (ReadError e = next("Header"); !e.ok()) return e;
  if (op != static_cast<uint8_t>(Op::Header)) return corrupt("first record is not a Header");
  {
    Cur c{d + pos + 9, len};
    if (!c.str32(profile_) || !c.str32(library_)) return corrupt("Header fields exceed the record");
  }
  pos += 9 + len;

  // Registration helpers (shared by the data section and chunks). Return "" or an error.
  auto addSchema = [&](Schema&& s, bool& fresh) -> std::string {
    fresh = false;
    if (s.id == 0) return "schema id 0 is reserved";
    auto it = st.schemas.find(s.id);
    if (it != st.schemas.end()) return it->second == s ? "" : "conflicting Schema records for id " + std::to_string(s.id);
    st.schemas.emplace(s.id, std::move(s));
    fresh = true;
    return {};
  };
  auto addChannel = [&](Channel&& ch, bool& fresh) -> std::string {
    fresh = false;
    if (ch.schema_id != 0 && !st.schemas.count(ch.schema_id))
      return "channel " + std::to_string(ch.id) + " references unknown schema " + std::to_string(ch.schema_id);
    auto it = st.channels.find(ch.id);
    if (it != st.channels.end())
      return it->second == ch ? "" : "conflicting Channel records for id " + std::to_string(ch.id);
    st.chan_known[ch.id] = 1;
    st.channels.emplace(ch.id, std::move(ch));
    fresh = true;
    return {};
  };

  // ---- data section
  for (;;) {
    if (ReadError e = next("DataEnd"); !e.ok()) return e;
    const uint8_t* content = d + pos + 9;
    Cur c{content, len};
    switch (static_cast<Op>(op)) {
      case Op::Header: return corrupt("second Header record");
      case Op::Footer: return corrupt("Footer before DataEnd");
      case Op::Schema: {
        Schema s;
        if (!parseSchema(c, s)) return corrupt("Schema fields exceed the record");
        const uint16_t id = s.id;
        bool fresh;
        if (std::string e = addSchema(std::move(s), fresh); !e.empty()) return corrupt(e);
        if (fresh && vis.schema) vis.schema(st.schemas.at(id));
        break;
      }
      case Op::Channel: {
        Channel ch;
        if (!parseChannel(c, ch)) return corrupt("Channel fields exceed the record");
        const uint16_t id = ch.id;
        bool fresh;
        if (std::string e = addChannel(std::move(ch), fresh); !e.empty()) return corrupt(e);
        if (fresh && vis.channel) vis.channel(st.channels.at(id));
        break;
      }
      case Op::Message: {
        Message m;
        if (!parseMessage(c, m)) return corrupt("Message fields exceed the record");
        if (!st.chan_known[m.channel_id]) return corrupt("message on unknown channel " + std::to_string(m.channel_id));
        if (vis.message) vis.message(m);
        break;
      }
      case Op::Chunk: {
        uint64_t ms = 0, me = 0;
        std::string_view recs;
        if (std::string e = st.decodeChunk(content, len, ms, me, recs); !e.empty()) return corrupt(e);
        st.pend_schemas.clear();
        st.pend_channels.clear();
        st.pend_msgs.clear();
        st.events.clear();
        uint64_t tmin = UINT64_MAX, tmax = 0;
        Cur r{reinterpret_cast<const uint8_t*>(recs.data()), recs.size()};
        while (r.n > 0) {
          const uint64_t roff = recs.size() - r.n;
          uint8_t iop;
          uint64_t ilen;
          if (!r.num(iop) || !r.num(ilen) || ilen > r.n)
            return corrupt("inner record at records offset " + std::to_string(roff) + " overruns the chunk");
          Cur ic{r.p, ilen};
          r.p += ilen;
          r.n -= ilen;
          auto inner = [&](const std::string& what) {
            return corrupt("inner " + opcodeName(iop) + " at records offset " + std::to_string(roff) + ": " + what);
          };
          if (iop == static_cast<uint8_t>(Op::Schema)) {
            Schema s;
            if (!parseSchema(ic, s)) return inner("fields exceed the record");
            const uint16_t id = s.id;
            bool fresh;
            if (std::string e = addSchema(std::move(s), fresh); !e.empty()) return inner(e);
            if (fresh) {
              st.events.push_back({0, static_cast<uint32_t>(st.pend_schemas.size())});
              st.pend_schemas.push_back(st.schemas.at(id));
            }
          } else if (iop == static_cast<uint8_t>(Op::Channel)) {
            Channel ch;
            if (!parseChannel(ic, ch)) return inner("fields exceed the record");
            const uint16_t id = ch.id;
            bool fresh;
            if (std::string e = addChannel(std::move(ch), fresh); !e.empty()) return inner(e);
            if (fresh) {
              st.events.push_back({1, static_cast<uint32_t>(st.pend_channels.size())});
              st.pend_channels.push_back(st.channels.at(id));
            }
          } else if (iop == static_cast<uint8_t>(Op::Message)) {
            Message m;
            if (!parseMessage(ic, m)) return inner("fields exceed the record");
            if (!st.chan_known[m.channel_id]) return inner("message on unknown channel " + std::to_string(m.channel_id));
            tmin = std::min(tmin, m.log_time);
            tmax = std::max(tmax, m.log_time);
            st.events.push_back({2, static_cast<uint32_t>(st.pend_msgs.size())});
            st.pend_msgs.push_back(m);
          } else {
            return inner("record type not allowed inside a chunk");
          }
        }
        if (!st.pend_msgs.empty() && (tmin != ms || tmax != me))
          return corrupt("message_start_time/message_end_time do not match the chunk's messages");
        st.seen_chunks.push_back({pos, 9 + len});
        for (const Event& ev : st.events) {
          if (ev.kind == 0) {
            if (vis.schema) vis.schema(st.pend_schemas[ev.idx]);
          } else if (ev.kind == 1) {
            if (vis.channel) vis.channel(st.pend_channels[ev.idx]);
          } else if (vis.message) {
            vis.message(st.pend_msgs[ev.idx]);
          }
        }
        break;
      }
      case Op::MessageIndex: {
        uint16_t ch;
        uint32_t alen;
        if (!c.num(ch) || !c.num(alen) || alen > c.n || alen % 16 != 0)
          return corrupt("MessageIndex array length inconsistent with the record");
        break;
      }
      case Op::Attachment: {
        Attachment a;
        std::string_view data;
        uint32_t acrc;
        if (!(c.num(a.log_time) && c.num(a.create_time) && c.str32(a.name) && c.str32(a.media_type) &&
              c.bytes64(data)))
          return corrupt("Attachment fields exceed the record");
        const uint64_t crc_len = static_cast<uint64_t>(c.p - content);
        if (!c.num(acrc)) return corrupt("Attachment crc field missing");
        if (acrc != 0 && detail::crc32(content, crc_len) != acrc) return corrupt("attachment CRC mismatch");
        st.seen_attachments.push_back({pos, 9 + len});
        if (vis.attachment) {
          a.data.assign(data);
          vis.attachment(a);
        }
        break;
      }
      case Op::Metadata: {
        MetadataRecord md;
        if (!c.str32(md.name) || !c.strMap(md.entries)) return corrupt("Metadata fields exceed the record");
        st.seen_metadata.push_back({pos, 9 + len});
        if (vis.metadata) vis.metadata(md);
        break;
      }
      case Op::DataEnd: {
        uint32_t dcrc;
        if (!c.num(dcrc)) return corrupt("DataEnd fields exceed the record");
        summary_.data_section_crc = dcrc;
        if (dcrc != 0 && detail::crc32(d, pos) != dcrc) return corrupt("data section CRC mismatch");
        break;
      }
      default:
        if (op == 0) return corrupt("invalid opcode 0x00");
        break;  // index records out of place, reserved and private opcodes: skipped
    }
    pos += 9 + len;
    if (op == static_cast<uint8_t>(Op::DataEnd)) break;
  }

  // ---- summary section, summary offsets, footer
  const uint64_t after_data_end = pos;
  uint64_t first_summary = 0, first_offset = 0;
  uint64_t footer_pos = 0;
  uint64_t f_summary_start = 0, f_offset_start = 0;
  uint32_t f_crc = 0;
  for (;;) {
    if (ReadError e = next("Footer"); !e.ok()) return e;
    Cur c{d + pos + 9, len};
    if (op == static_cast<uint8_t>(Op::Footer)) {
      if (!(c.num(f_summary_start) && c.num(f_offset_start) && c.num(f_crc)))
        return corrupt("Footer fields exceed the record");
      footer_pos = pos;
      pos += 9 + len;
      break;
    }
    if (op == static_cast<uint8_t>(Op::SummaryOffset)) {
      if (first_offset == 0) first_offset = pos;
      SummaryOffsetInfo so;
      if (!(c.num(so.group_opcode) && c.num(so.group_start) && c.num(so.group_length)))
        return corrupt("SummaryOffset fields exceed the record");
      summary_.offsets.push_back(so);
      pos += 9 + len;
      continue;
    }
    if (op == 0) return corrupt("invalid opcode 0x00");
    if (op >= 0x10) {  // reserved / private: skipped, but part of the section it sits in
      if (first_offset == 0 && first_summary == 0) first_summary = pos;
      pos += 9 + len;
      continue;
    }
    if (first_offset != 0) return corrupt("summary record after the SummaryOffset records");
    if (first_summary == 0) first_summary = pos;
    switch (static_cast<Op>(op)) {
      case Op::Schema: {
        Schema s;
        if (!parseSchema(c, s)) return corrupt("Schema fields exceed the record");
        if (s.id == 0) return corrupt("schema id 0 is reserved");
        auto ds = st.schemas.find(s.id);
        if (ds != st.schemas.end() && !(ds->second == s)) return corrupt("summary Schema differs from the data section");
        auto [it, inserted] = summary_.schemas.emplace(s.id, s);
        if (!inserted && !(it->second == s)) return corrupt("conflicting Schema records in the summary");
        break;
      }
      case Op::Channel: {
        Channel ch;
        if (!parseChannel(c, ch)) return corrupt("Channel fields exceed the record");
        auto dc = st.channels.find(ch.id);
        if (dc != st.channels.end() && !(dc->second == ch)) return corrupt("summary Channel differs from the data section");
        auto [it, inserted] = summary_.channels.emplace(ch.id, ch);
        if (!inserted && !(it->second == ch)) return corrupt("conflicting Channel records in the summary");
        break;
      }
      case Op::ChunkIndex: {
        ChunkIndexInfo ci;
        if (std::string e = parseChunkIndex(c, ci); !e.empty()) return corrupt(e);
        if (!seen(st.seen_chunks, ci.chunk_start_offset, ci.chunk_length))
          return corrupt("ChunkIndex does not point at a Chunk record of the data section");
        summary_.chunks.push_back(std::move(ci));
        break;
      }
      case Op::AttachmentIndex: {
        AttachmentIndexInfo a;
        if (!(c.num(a.offset) && c.num(a.length) && c.num(a.log_time) && c.num(a.create_time) &&
              c.num(a.data_size) && c.str32(a.name) && c.str32(a.media_type)))
          return corrupt("AttachmentIndex fields exceed the record");
        if (!seen(st.seen_attachments, a.offset, a.length))
          return corrupt("AttachmentIndex does not point at an Attachment record");
        summary_.attachments.push_back(std::move(a));
        break;
      }
      case Op::MetadataIndex: {
        MetadataIndexInfo m;
        if (!(c.num(m.offset) && c.num(m.length) && c.str32(m.name)))
          return corrupt("MetadataIndex fields exceed the record");
        if (!seen(st.seen_metadata, m.offset, m.length))
          return corrupt("MetadataIndex does not point at a Metadata record");
        summary_.metadata.push_back(std::move(m));
        break;
      }
      case Op::Statistics: {
        if (summary_.has_statistics) return corrupt("second Statistics record");
        Summary& s = summary_;
        uint32_t mlen;
        std::string_view map;
        if (!(c.num(s.message_count) && c.num(s.schema_count) && c.num(s.channel_count) &&
              c.num(s.attachment_count) && c.num(s.metadata_count) && c.num(s.chunk_count) &&
              c.num(s.message_start_time) && c.num(s.message_end_time) && c.num(mlen) && c.view(mlen, map)))
          return corrupt("Statistics fields exceed the record");
        if (mlen % 10 != 0) return corrupt("Statistics channel_message_counts length is not a multiple of 10");
        Cur m{reinterpret_cast<const uint8_t*>(map.data()), map.size()};
        while (m.n > 0) {
          uint16_t id;
          uint64_t cnt;
          m.num(id);
          m.num(cnt);
          if (!s.channel_message_counts.emplace(id, cnt).second)
            return corrupt("duplicate channel in Statistics channel_message_counts");
        }
        s.has_statistics = true;
        break;
      }
      default:
        return corrupt("record type not allowed in the summary section");
    }
    pos += 9 + len;
  }

  // ---- trailing magic
  if (size - pos < 8) {
    if (std::memcmp(d + pos, kMagic, size - pos) == 0)
      return err(ReadStatus::Truncated, pos, "magic", "file ends inside the trailing magic");
    return err(ReadStatus::Corrupt, pos, "magic", "bad trailing magic");
  }
  if (std::memcmp(d + pos, kMagic, 8) != 0) return err(ReadStatus::Corrupt, pos, "magic", "bad trailing magic");
  if (size - pos > 8)
    return err(ReadStatus::Corrupt, pos + 8, "magic", std::to_string(size - pos - 8) + " bytes after the trailing magic");

  // ---- footer consistency and summary CRC
  pos = footer_pos;
  op = static_cast<uint8_t>(Op::Footer);
  summary_.summary_start = f_summary_start;
  summary_.summary_offset_start = f_offset_start;
  summary_.summary_crc = f_crc;
  summary_.present = first_summary != 0;
  if (f_summary_start != first_summary)
    return corrupt("summary_start " + std::to_string(f_summary_start) + " but the summary starts at " +
                   std::to_string(first_summary));
  if (f_offset_start != first_offset)
    return corrupt("summary_offset_start " + std::to_string(f_offset_start) + " but the summary offsets start at " +
                   std::to_string(first_offset));
  for (const SummaryOffsetInfo& so : summary_.offsets) {
    const uint64_t lo = after_data_end, hi = first_offset;
    if (so.group_start < lo || so.group_start > hi || so.group_length > hi - so.group_start ||
        so.group_length < 9 || d[so.group_start] != so.group_opcode)
      return corrupt("SummaryOffset for " + opcodeName(so.group_opcode) + " does not describe a summary group");
  }
  if (f_crc != 0 && detail::crc32(d + after_data_end, footer_pos + 1 + 8 + 16 - after_data_end) != f_crc)
    return corrupt("summary CRC mismatch");
  return {};
}

}  // namespace terrace::mcap
