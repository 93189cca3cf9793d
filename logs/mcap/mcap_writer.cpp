// MCAP writer. See mcap.hpp for the contract.
#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>
#include <zstd.h>

#include "logs/mcap/mcap.hpp"
#include "logs/mcap/mcap_internal.hpp"

namespace terrace::mcap {

namespace detail {
uint32_t crc32Update(uint32_t crc, const void* data, size_t n) {
  auto p = static_cast<const Bytef*>(data);
  uLong c = crc;
  while (n > 0) {
    uInt step = n > (1u << 30) ? (1u << 30) : static_cast<uInt>(n);
    c = ::crc32(c, p, step);
    p += step;
    n -= step;
  }
  return static_cast<uint32_t>(c);
}
}  // namespace detail

using detail::Buf;

std::string opcodeName(uint8_t op) {
  static const char* const kNames[] = {"Invalid(0x00)", "Header", "Footer", "Schema", "Channel",
                                       "Message", "Chunk", "MessageIndex", "ChunkIndex",
                                       "Attachment", "AttachmentIndex", "Statistics", "Metadata",
                                       "MetadataIndex", "SummaryOffset", "DataEnd"};
  if (op < 0x10) return kNames[op];
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s(0x%02X)", op < 0x80 ? "Reserved" : "Private", op);
  return buf;
}

namespace {

constexpr size_t kPendingFlushBytes = 1 << 20;  // unchunked mode: write(2) every ~1 MiB

struct IndexEntry {
  uint64_t log_time, offset;
};

struct ChanState {
  Channel ch;
  uint64_t message_count = 0;       // whole file
  bool written = false;             // Channel record already in the data section
  bool in_chunk = false;            // has messages in the open chunk
  std::vector<IndexEntry> index;    // open chunk's MessageIndex entries (capacity reused)
};

struct ChunkIndexRec {
  uint64_t start, end, offset, length;
  std::vector<std::pair<uint16_t, uint64_t>> mi_offsets;
  uint64_t mi_length;
  uint64_t compressed_size, uncompressed_size;
  bool zstd;
};

struct AttachmentIndexRec {
  uint64_t offset, length, log_time, create_time, data_size;
  std::string name, media_type;
};

struct MetadataIndexRec {
  uint64_t offset, length;
  std::string name;
};

void recordHeader(Buf& b, Op op, uint64_t len) {
  b.u8(static_cast<uint8_t>(op));
  b.u64(len);
}

// Starts a record whose length is patched by endRecord(); returns the position of the length.
size_t beginRecord(Buf& b, Op op) {
  b.u8(static_cast<uint8_t>(op));
  size_t at = b.size();
  b.u64(0);
  return at;
}
void endRecord(Buf& b, size_t len_at) { b.patchU64(len_at, b.size() - len_at - 8); }

void putMap(Buf& b, const std::vector<std::pair<std::string, std::string>>& m) {
  size_t at = b.size();
  b.u32(0);
  for (const auto& [k, v] : m) {
    b.str(k);
    b.str(v);
  }
  b.patchU32(at, static_cast<uint32_t>(b.size() - at - 4));
}

void putSchema(Buf& b, const Schema& s) {
  size_t at = beginRecord(b, Op::Schema);
  b.u16(s.id);
  b.str(s.name);
  b.str(s.encoding);
  b.str(s.data);
  endRecord(b, at);
}

void putChannel(Buf& b, const Channel& c) {
  size_t at = beginRecord(b, Op::Channel);
  b.u16(c.id);
  b.u16(c.schema_id);
  b.str(c.topic);
  b.str(c.message_encoding);
  putMap(b, c.metadata);
  endRecord(b, at);
}

inline void putMessage(Buf& b, const Message& m) {
  const size_t n = m.data.size();
  uint8_t* p = b.extend(9 + 22 + n);
  p[0] = static_cast<uint8_t>(Op::Message);
  uint64_t len = 22 + n;
  std::memcpy(p + 1, &len, 8);
  std::memcpy(p + 9, &m.channel_id, 2);
  std::memcpy(p + 11, &m.sequence, 4);
  std::memcpy(p + 15, &m.log_time, 8);
  std::memcpy(p + 23, &m.publish_time, 8);
  if (n) std::memcpy(p + 31, m.data.data(), n);
}

void checkLen32(size_t n, const char* what) {
  if (n > UINT32_MAX) throw Error(std::string("mcap writer: ") + what + " longer than 4 GiB");
}

}  // namespace

struct Writer::Impl {
  WriterOptions opt;
  bool open = false;
  bool memory = false;
  int fd = -1;
  std::string path;
  std::string mem;          // memory mode: final content

  Buf out;                  // pending output bytes (not yet written to fd)
  uint64_t flushed = 0;     // bytes already written to the fd
  uint32_t crc = 0;         // running CRC (data section, then summary)
  size_t crc_from = 0;      // out[0, crc_from) already folded into crc
  bool crc_on = false;

  // registries, indexed by id (0..65535) -> slot
  std::vector<int32_t> schema_slot, chan_slot;
  std::vector<Schema> schemas;
  std::vector<bool> schema_written;
  std::vector<ChanState> chans;

  // open chunk
  Buf chunk;                // uncompressed records
  uint64_t chunk_start = UINT64_MAX, chunk_end = 0;
  uint64_t chunk_msgs = 0;
  std::vector<int32_t> chunk_chans;  // slots with messages in the open chunk
  Buf compressed;
  ZSTD_CCtx* cctx = nullptr;

  // summary material
  std::vector<ChunkIndexRec> chunk_index;
  std::vector<AttachmentIndexRec> attachment_index;
  std::vector<MetadataIndexRec> metadata_index;
  uint64_t message_count = 0, msg_start = UINT64_MAX, msg_end = 0;

  ~Impl() {
    if (cctx) ZSTD_freeCCtx(cctx);
    if (fd >= 0) ::close(fd);
  }

  uint64_t pos() const { return flushed + out.size(); }

  void foldCrc() {
    if (crc_on && crc_from < out.size()) crc = detail::crc32Update(crc, out.data() + crc_from, out.size() - crc_from);
    crc_from = out.size();
  }

  void flushOut() {  // write(2) all pending bytes (fd mode)
    if (memory || out.size() == 0) return;
    foldCrc();
    const uint8_t* p = out.data();
    size_t n = out.size();
    while (n > 0) {
      ssize_t w = ::write(fd, p, n);
      if (w < 0) {
        if (errno == EINTR) continue;
        throw Error("mcap writer: write " + path + ": " + std::strerror(errno));
      }
      p += w;
      n -= static_cast<size_t>(w);
    }
    flushed += out.size();
    out.clear();
    crc_from = 0;
  }

  void start(const WriterOptions& o) {
    opt = o;
    if (opt.zstd_level < ZSTD_minCLevel() || opt.zstd_level > ZSTD_maxCLevel())
      throw Error("mcap writer: zstd_level out of range");
    open = true;
    out.clear();
    flushed = 0;
    crc = 0;
    crc_from = 0;
    crc_on = opt.data_crc;
    schema_slot.assign(65536, -1);
    chan_slot.assign(65536, -1);
    schemas.clear();
    schema_written.clear();
    chans.clear();
    chunk.clear();
    chunk_start = UINT64_MAX;
    chunk_end = 0;
    chunk_msgs = 0;
    chunk_chans.clear();
    chunk_index.clear();
    attachment_index.clear();
    metadata_index.clear();
    message_count = 0;
    msg_start = UINT64_MAX;
    msg_end = 0;
    mem.clear();
    if (opt.chunked) {
      if (opt.chunk_size == 0) opt.chunk_size = 1;
      chunk.reserve(std::min<size_t>(opt.chunk_size + 4096, size_t(64) << 20));
      if (opt.compression == Compression::Zstd && !cctx) {
        cctx = ZSTD_createCCtx();
        if (!cctx) throw std::bad_alloc();
      }
    }
    out.append(kMagic, 8);
    size_t at = beginRecord(out, Op::Header);
    out.str(opt.profile);
    out.str(opt.library);
    endRecord(out, at);
  }

  void requireOpen() const {
    if (!open) throw Error("mcap writer: not open");
  }

  void closeChunk() {
    if (!opt.chunked || chunk.size() == 0) return;
    const uint64_t chunk_offset = pos();
    const uint32_t ucrc = opt.chunk_crc ? detail::crc32(chunk.data(), chunk.size()) : 0;
    const bool zstd = opt.compression == Compression::Zstd;
    const uint8_t* rec = chunk.data();
    size_t rec_size = chunk.size();
    if (zstd) {
      compressed.resize(ZSTD_compressBound(chunk.size()));
      size_t r = ZSTD_compressCCtx(cctx, compressed.data(), compressed.size(), chunk.data(), chunk.size(),
                                   opt.zstd_level);
      if (ZSTD_isError(r)) throw Error(std::string("mcap writer: zstd: ") + ZSTD_getErrorName(r));
      rec = compressed.data();
      rec_size = r;
    }
    const std::string_view comp = zstd ? "zstd" : "";
    const uint64_t start = chunk_msgs ? chunk_start : 0, end = chunk_msgs ? chunk_end : 0;
    const uint64_t content = 8 + 8 + 8 + 4 + 4 + comp.size() + 8 + rec_size;
    recordHeader(out, Op::Chunk, content);
    out.u64(start);
    out.u64(end);
    out.u64(chunk.size());
    out.u32(ucrc);
    out.str(comp);
    out.u64(rec_size);
    out.append(rec, rec_size);

    ChunkIndexRec ci{};
    ci.start = start;
    ci.end = end;
    ci.offset = chunk_offset;
    ci.length = 9 + content;
    ci.compressed_size = rec_size;
    ci.uncompressed_size = chunk.size();
    ci.zstd = zstd;
    // MessageIndex records, one per channel in the chunk, sorted by channel id.
    std::sort(chunk_chans.begin(), chunk_chans.end(),
              [&](int32_t a, int32_t b) { return chans[a].ch.id < chans[b].ch.id; });
    const uint64_t mi_start = pos();
    ci.mi_offsets.reserve(chunk_chans.size());
    for (int32_t slot : chunk_chans) {
      ChanState& cs = chans[slot];
      ci.mi_offsets.emplace_back(cs.ch.id, pos());
      recordHeader(out, Op::MessageIndex, 2 + 4 + 16 * cs.index.size());
      out.u16(cs.ch.id);
      out.u32(static_cast<uint32_t>(16 * cs.index.size()));
      for (const IndexEntry& e : cs.index) {
        out.u64(e.log_time);
        out.u64(e.offset);
      }
      cs.index.clear();
      cs.in_chunk = false;
    }
    ci.mi_length = pos() - mi_start;
    chunk_index.push_back(std::move(ci));
    chunk_chans.clear();
    chunk.clear();
    chunk_start = UINT64_MAX;
    chunk_end = 0;
    chunk_msgs = 0;
  }

  void writeChannelDefinition(ChanState& cs, Buf& dst) {
    if (cs.ch.schema_id != 0) {
      int32_t ss = schema_slot[cs.ch.schema_id];
      if (!schema_written[ss]) {
        putSchema(dst, schemas[ss]);
        schema_written[ss] = true;
      }
    }
    putChannel(dst, cs.ch);
    cs.written = true;
  }

  void message(const Message& m) {
    requireOpen();
    int32_t slot = chan_slot[m.channel_id];
    if (slot < 0) throw Error("mcap writer: message on unknown channel " + std::to_string(m.channel_id));
    ChanState& cs = chans[slot];
    if (opt.chunked) {
      if (!cs.written) writeChannelDefinition(cs, chunk);
      if (!cs.in_chunk) {
        cs.in_chunk = true;
        chunk_chans.push_back(slot);
      }
      cs.index.push_back({m.log_time, chunk.size()});
      putMessage(chunk, m);
      if (m.log_time < chunk_start) chunk_start = m.log_time;
      if (m.log_time > chunk_end) chunk_end = m.log_time;
      ++chunk_msgs;
    } else {
      putMessage(out, m);
    }
    ++cs.message_count;
    ++message_count;
    if (m.log_time < msg_start) msg_start = m.log_time;
    if (m.log_time > msg_end) msg_end = m.log_time;
    if (opt.chunked) {
      if (chunk.size() >= opt.chunk_size) {
        closeChunk();
        flushOut();
      }
    } else if (!memory && out.size() >= kPendingFlushBytes) {
      flushOut();
    }
  }

  void writeSummaryAndFooter() {
    // DataEnd
    foldCrc();
    const uint32_t data_crc = opt.data_crc ? crc : 0;
    recordHeader(out, Op::DataEnd, 4);
    out.u32(data_crc);
    // summary CRC starts after DataEnd
    crc_from = out.size();
    crc = 0;

    uint64_t summary_start = 0, summary_offset_start = 0;
    std::vector<SummaryOffsetInfo> groups;
    auto group = [&](Op op, auto&& body) {
      uint64_t gs = pos();
      body();
      if (pos() > gs) groups.push_back({static_cast<uint8_t>(op), gs, pos() - gs});
    };
    if (opt.summary) {
      summary_start = pos();
      // Schemas and channels in id order.
      group(Op::Schema, [&] {
        for (uint32_t id = 1; id < 65536; ++id)
          if (schema_slot[id] >= 0) putSchema(out, schemas[schema_slot[id]]);
      });
      group(Op::Channel, [&] {
        for (uint32_t id = 0; id < 65536; ++id)
          if (chan_slot[id] >= 0) putChannel(out, chans[chan_slot[id]].ch);
      });
      group(Op::ChunkIndex, [&] {
        for (const ChunkIndexRec& ci : chunk_index) {
          size_t at = beginRecord(out, Op::ChunkIndex);
          out.u64(ci.start);
          out.u64(ci.end);
          out.u64(ci.offset);
          out.u64(ci.length);
          out.u32(static_cast<uint32_t>(10 * ci.mi_offsets.size()));
          for (const auto& [id, off] : ci.mi_offsets) {
            out.u16(id);
            out.u64(off);
          }
          out.u64(ci.mi_length);
          out.str(ci.zstd ? "zstd" : "");
          out.u64(ci.compressed_size);
          out.u64(ci.uncompressed_size);
          endRecord(out, at);
        }
      });
      group(Op::AttachmentIndex, [&] {
        for (const AttachmentIndexRec& a : attachment_index) {
          size_t at = beginRecord(out, Op::AttachmentIndex);
          out.u64(a.offset);
          out.u64(a.length);
          out.u64(a.log_time);
          out.u64(a.create_time);
          out.u64(a.data_size);
          out.str(a.name);
          out.str(a.media_type);
          endRecord(out, at);
        }
      });
      group(Op::MetadataIndex, [&] {
        for (const MetadataIndexRec& m : metadata_index) {
          size_t at = beginRecord(out, Op::MetadataIndex);
          out.u64(m.offset);
          out.u64(m.length);
          out.str(m.name);
          endRecord(out, at);
        }
      });
      group(Op::Statistics, [&] {
        size_t at = beginRecord(out, Op::Statistics);
        out.u64(message_count);
        out.u16(static_cast<uint16_t>(schemas.size()));
        out.u32(static_cast<uint32_t>(chans.size()));
        out.u32(static_cast<uint32_t>(attachment_index.size()));
        out.u32(static_cast<uint32_t>(metadata_index.size()));
        out.u32(static_cast<uint32_t>(chunk_index.size()));
        out.u64(message_count ? msg_start : 0);
        out.u64(message_count ? msg_end : 0);
        size_t map_at = out.size();
        out.u32(0);
        for (uint32_t id = 0; id < 65536; ++id) {
          int32_t s = chan_slot[id];
          if (s >= 0 && chans[s].message_count > 0) {
            out.u16(static_cast<uint16_t>(id));
            out.u64(chans[s].message_count);
          }
        }
        out.patchU32(map_at, static_cast<uint32_t>(out.size() - map_at - 4));
        endRecord(out, at);
      });
      summary_offset_start = pos();
      for (const SummaryOffsetInfo& g : groups) {
        recordHeader(out, Op::SummaryOffset, 1 + 8 + 8);
        out.u8(g.group_opcode);
        out.u64(g.group_start);
        out.u64(g.group_length);
      }
    }
    recordHeader(out, Op::Footer, 20);
    out.u64(summary_start);
    out.u64(summary_offset_start);
    foldCrc();
    out.u32(opt.data_crc ? crc : 0);
    out.append(kMagic, 8);
  }
};

Writer::Writer() : impl_(std::make_unique<Impl>()) {}

Writer::~Writer() {
  if (impl_ && impl_->open) {
    try {
      close();
    } catch (...) {
    }
  }
}

void Writer::open(const std::string& path, const WriterOptions& o) {
  if (impl_->open) throw Error("mcap writer: already open");
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("mcap writer: cannot open " + path + ": " + std::strerror(errno));
  impl_->fd = fd;
  impl_->path = path;
  impl_->memory = false;
  try {
    impl_->start(o);
  } catch (...) {
    ::close(impl_->fd);
    impl_->fd = -1;
    impl_->open = false;
    throw;
  }
}

void Writer::openMemory(const WriterOptions& o) {
  if (impl_->open) throw Error("mcap writer: already open");
  impl_->memory = true;
  impl_->path = "<memory>";
  impl_->start(o);
}

void Writer::addSchema(const Schema& s) {
  Impl& w = *impl_;
  w.requireOpen();
  if (s.id == 0) throw Error("mcap writer: schema id 0 is reserved");
  if (w.schema_slot[s.id] >= 0) throw Error("mcap writer: duplicate schema id " + std::to_string(s.id));
  checkLen32(s.name.size(), "schema name");
  checkLen32(s.encoding.size(), "schema encoding");
  checkLen32(s.data.size(), "schema data");
  w.schema_slot[s.id] = static_cast<int32_t>(w.schemas.size());
  w.schemas.push_back(s);
  w.schema_written.push_back(false);
  if (!w.opt.chunked) {
    putSchema(w.out, s);
    w.schema_written.back() = true;
  }
}

void Writer::addChannel(const Channel& c) {
  Impl& w = *impl_;
  w.requireOpen();
  if (w.chan_slot[c.id] >= 0) throw Error("mcap writer: duplicate channel id " + std::to_string(c.id));
  if (c.schema_id != 0 && w.schema_slot[c.schema_id] < 0)
    throw Error("mcap writer: channel " + std::to_string(c.id) + " references unknown schema " +
                std::to_string(c.schema_id));
  checkLen32(c.topic.size(), "channel topic");
  checkLen32(c.message_encoding.size(), "channel message_encoding");
  w.chan_slot[c.id] = static_cast<int32_t>(w.chans.size());
  w.chans.emplace_back();
  ChanState& cs = w.chans.back();
  cs.ch = c;
  if (!w.opt.chunked) w.writeChannelDefinition(cs, w.out);
}

void Writer::write(const Message& m) { impl_->message(m); }

void Writer::writeMetadata(const MetadataRecord& md) {
  Impl& w = *impl_;
  w.requireOpen();
  checkLen32(md.name.size(), "metadata name");
  w.closeChunk();
  uint64_t off = w.pos();
  size_t at = beginRecord(w.out, Op::Metadata);
  w.out.str(md.name);
  putMap(w.out, md.entries);
  endRecord(w.out, at);
  w.metadata_index.push_back({off, w.pos() - off, md.name});
  w.flushOut();
}

void Writer::writeAttachment(const Attachment& a) {
  Impl& w = *impl_;
  w.requireOpen();
  checkLen32(a.name.size(), "attachment name");
  checkLen32(a.media_type.size(), "attachment media_type");
  w.closeChunk();
  uint64_t off = w.pos();
  size_t at = beginRecord(w.out, Op::Attachment);
  size_t fields = w.out.size();
  w.out.u64(a.log_time);
  w.out.u64(a.create_time);
  w.out.str(a.name);
  w.out.str(a.media_type);
  w.out.u64(a.data.size());
  w.out.append(a.data.data(), a.data.size());
  uint32_t c = w.opt.chunk_crc ? detail::crc32(w.out.data() + fields, w.out.size() - fields) : 0;
  w.out.u32(c);
  endRecord(w.out, at);
  w.attachment_index.push_back({off, w.pos() - off, a.log_time, a.create_time, a.data.size(), a.name, a.media_type});
  w.flushOut();
}

void Writer::flushChunk() {
  Impl& w = *impl_;
  w.requireOpen();
  w.closeChunk();
  w.flushOut();
}

void Writer::close() {
  Impl& w = *impl_;
  if (!w.open) return;
  w.open = false;  // even if something below throws, the writer is finished
  w.closeChunk();
  w.writeSummaryAndFooter();
  if (w.memory) {
    w.mem.assign(reinterpret_cast<const char*>(w.out.data()), w.out.size());
    w.out.clear();
    w.crc_from = 0;
  } else {
    w.flushOut();
    int fd = w.fd;
    w.fd = -1;
    if (::close(fd) != 0) throw Error("mcap writer: close " + w.path + ": " + std::strerror(errno));
  }
}

bool Writer::isOpen() const { return impl_->open; }

const std::string& Writer::bytes() const {
  if (!impl_->memory) throw Error("mcap writer: bytes() is only available in memory mode");
  return impl_->mem;
}

uint64_t Writer::messageCount() const { return impl_->message_count; }
uint64_t Writer::chunkCount() const { return impl_->chunk_index.size(); }

}  // namespace terrace::mcap
