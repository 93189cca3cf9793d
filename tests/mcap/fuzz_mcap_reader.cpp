// libFuzzer target: the MCAP reader must survive any input (no crash, no hang, no OOB, bounded memory).
#include <cstddef>
#include <cstdint>
#include <string>

#include "logs/mcap/mcap.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace terrace::mcap;
  Reader r = Reader::fromBytes(std::string(reinterpret_cast<const char*>(data), size));
  uint64_t sink = 0;
  Reader::Visitor v;
  v.schema = [&](const Schema& s) { sink += s.id + s.name.size() + s.data.size(); };
  v.channel = [&](const Channel& c) { sink += c.id + c.topic.size() + c.metadata.size(); };
  v.message = [&](const Message& m) {
    sink += m.channel_id + m.log_time + m.data.size();
    if (!m.data.empty()) sink += static_cast<uint8_t>(m.data.front()) + static_cast<uint8_t>(m.data.back());
  };
  v.metadata = [&](const MetadataRecord& m) { sink += m.name.size() + m.entries.size(); };
  v.attachment = [&](const Attachment& a) { sink += a.data.size(); };
  ReadError e = r.scan(v);
  const Summary& s = r.summary();
  sink += static_cast<uint64_t>(e.status) + e.record.size() + s.chunks.size() + r.profile().size();
  for (const ChunkIndexInfo& ci : s.chunks) {  // indexed access on whatever the summary claims
    std::string recs;
    sink += r.loadChunk(ci.chunk_start_offset, recs).ok() ? recs.size() : 1;
  }
  volatile uint64_t keep = sink;
  (void)keep;
  return 0;
}
