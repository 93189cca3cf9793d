// terrace::mcap — a self-contained MCAP writer and reader (MCAP spec v0, "0" magic).
//
// Writer: byte-deterministic output (same calls -> same bytes), chunked or unchunked,
// zstd or no compression, full summary section (Schema, Channel, ChunkIndex,
// AttachmentIndex, MetadataIndex, Statistics groups + SummaryOffsets).
// Reader: whole file in memory, sequential scan of the data section that never trusts
// the summary for content and is robust against arbitrary (truncated, corrupted) input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace terrace::mcap {

// Thrown by Writer on I/O failure or API misuse, and by Reader when the file cannot be read.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Record opcodes (spec section "Records").
enum class Op : uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0A,
  Statistics = 0x0B,
  Metadata = 0x0C,
  MetadataIndex = 0x0D,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};
// "Header", "Chunk", ... ; "Reserved(0x12)" / "Private(0x80)" / "Invalid(0x00)" otherwise.
std::string opcodeName(uint8_t opcode);

inline constexpr char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum class Compression { None, Zstd };

struct Schema {
  uint16_t id = 0;
  std::string name, encoding;
  std::string data;
  bool operator==(const Schema&) const = default;
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic, message_encoding;
  std::vector<std::pair<std::string, std::string>> metadata;  // written in the given order
  bool operator==(const Channel&) const = default;
};

// `data` is borrowed: the writer copies it during write(); a reader's Message points into the
// reader's buffers and is valid only during the visitor call.
struct Message {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0, publish_time = 0;
  std::string_view data;
};

struct Attachment {
  uint64_t log_time = 0, create_time = 0;
  std::string name, media_type, data;
  bool operator==(const Attachment&) const = default;
};

struct MetadataRecord {
  std::string name;
  std::vector<std::pair<std::string, std::string>> entries;  // written in the given order
  bool operator==(const MetadataRecord&) const = default;
};

struct WriterOptions {
  std::string profile;            // Header.profile
  std::string library;            // Header.library
  bool chunked = true;            // false: Schema/Channel/Message records go straight into the data section
  bool summary = true;            // false: no summary section; Footer(0, 0, crc)
  Compression compression = Compression::Zstd;
  int zstd_level = 3;
  size_t chunk_size = 256 * 1024; // uncompressed bytes of records before a chunk is closed
  bool data_crc = true;           // compute DataEnd.data_section_crc (and Footer.summary_crc)
  bool chunk_crc = true;          // compute Chunk.uncompressed_crc and Attachment.crc
};

// Writes to a file path through a POSIX fd, or to an in-memory buffer.
// Schema/Channel records are written inside the chunk holding the channel's first message
// (chunked mode) or straight into the data section when added (unchunked mode), and are
// repeated in the summary. Not thread-safe.
class Writer {
 public:
  Writer();
  ~Writer();  // finishes the file (close()) if still open; errors are swallowed
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Opens path for writing (creates/truncates). Throws Error with path + strerror on failure.
  void open(const std::string& path, const WriterOptions&);
  void openMemory(const WriterOptions&);      // bytes() returns the file content after close()
  void addSchema(const Schema&);              // id must be new and nonzero
  void addChannel(const Channel&);            // id must be new; schema must exist (or 0)
  void write(const Message&);                 // channel must exist; goes into the open chunk
  void writeMetadata(const MetadataRecord&);  // Metadata record in the data section (closes the open chunk first)
  void writeAttachment(const Attachment&);    // same, with AttachmentIndex in the summary
  // Closes the open chunk now: writes Chunk + its MessageIndex records, then write(2)s all
  // pending bytes to the fd, so a SIGKILL after this returns leaves the chunk on disk.
  void flushChunk();
  void close();                               // flushChunk, DataEnd, summary, SummaryOffsets, Footer, magic
  bool isOpen() const;
  const std::string& bytes() const;           // memory mode only (after close())
  uint64_t messageCount() const;
  uint64_t chunkCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ---------------------------------------------------------------- reader

enum class ReadStatus { Ok, Truncated, Corrupt };
const char* toString(ReadStatus);

struct ReadError {
  ReadStatus status = ReadStatus::Ok;
  uint64_t offset = 0;   // byte offset in the file of the bad record
  std::string record;    // opcode name of the bad record ("Chunk", "Message", "Footer", "magic", ...)
  std::string what;      // human-readable detail
  bool ok() const { return status == ReadStatus::Ok; }
  std::string toString() const;  // "Corrupt at 1234 (Chunk): chunk CRC mismatch"
};

struct ChunkIndexInfo {
  uint64_t message_start_time = 0, message_end_time = 0;
  uint64_t chunk_start_offset = 0, chunk_length = 0;  // chunk_length includes the 9-byte prefix
  std::vector<std::pair<uint16_t, uint64_t>> message_index_offsets;  // channel id -> MessageIndex record offset
  uint64_t message_index_length = 0;
  std::string compression;
  uint64_t compressed_size = 0, uncompressed_size = 0;
};

struct AttachmentIndexInfo {
  uint64_t offset = 0, length = 0, log_time = 0, create_time = 0, data_size = 0;
  std::string name, media_type;
};

struct MetadataIndexInfo {
  uint64_t offset = 0, length = 0;
  std::string name;
};

struct SummaryOffsetInfo {
  uint8_t group_opcode = 0;
  uint64_t group_start = 0, group_length = 0;
};

struct Summary {
  bool present = false;         // the file has a summary section
  bool has_statistics = false;  // ... containing a Statistics record (fields below)
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0, attachment_count = 0, metadata_count = 0, chunk_count = 0;
  uint64_t message_start_time = 0, message_end_time = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
  std::map<uint16_t, Schema> schemas;
  std::map<uint16_t, Channel> channels;
  std::vector<ChunkIndexInfo> chunks;
  std::vector<AttachmentIndexInfo> attachments;
  std::vector<MetadataIndexInfo> metadata;
  std::vector<SummaryOffsetInfo> offsets;
  uint64_t summary_start = 0, summary_offset_start = 0;  // from the Footer
  uint32_t data_section_crc = 0, summary_crc = 0;
};

class Reader {
 public:
  // Reads the whole file into memory. Throws Error only when the file cannot be opened/read.
  explicit Reader(const std::string& path);
  // With `map`, the file is mmap()ed instead of read: for seeking through a large
  // log (readIndex, chunkMessages), where only the chunks asked for are touched.
  // The file must not shrink while the Reader lives.
  Reader(const std::string& path, bool map);
  static Reader fromBytes(std::string bytes);
  Reader(Reader&&) noexcept;
  Reader& operator=(Reader&&) noexcept;
  ~Reader();

  // Valid after the Header has been parsed (the constructor tries; scan() re-parses).
  const std::string& profile() const;
  const std::string& library() const;
  std::string_view bytes() const { return {base_, size_}; }

  struct Visitor {
    std::function<void(const Schema&)> schema;
    std::function<void(const Channel&)> channel;
    std::function<void(const Message&)> message;
    std::function<void(const MetadataRecord&)> metadata;
    std::function<void(const Attachment&)> attachment;
  };
  // Sequential scan of the data section from the start; never trusts the summary for content.
  // Calls the visitors in file order. A chunk's records are delivered only after the whole
  // chunk has been read, its CRC checked (if nonzero) and all its records parsed, so a damaged
  // chunk delivers nothing. Each Schema/Channel is delivered once (identical repeats are
  // skipped, conflicting ones are Corrupt). Stops at the first problem and returns it; Ok when
  // the file is complete and every check passed.
  ReadError scan(const Visitor&);
  const Summary& summary() const { return summary_; }
  // Chunks fully read and validated by the last scan() (a truncated log has no summary to say so).
  uint64_t chunksRead() const;

  // Indexed access helper: decompresses (and CRC-checks) the Chunk record starting at
  // `chunk_offset` into `records` (the uncompressed records; MessageIndex offsets are relative
  // to its start). Returns status Ok on success.
  ReadError loadChunk(uint64_t chunk_offset, std::string& records);

  // Seeking, not scanning: the summary section found through the Footer
  // (schemas, channels, chunk and metadata indexes; the data section is not
  // read or checked). Fails on a file without a complete footer and summary.
  ReadError readIndex();
  // The Message records of one indexed chunk, in chunk order (views into a buffer
  // that lives only during the call).
  ReadError chunkMessages(const ChunkIndexInfo& chunk, const std::function<void(const Message&)>& visit);
  // The Metadata record an index entry points at.
  ReadError metadataAt(const MetadataIndexInfo& index, MetadataRecord& out);

 private:
  explicit Reader(std::string bytes, int);
  void parseHeader();
  struct State;
  struct Storage;                     // the bytes read, or the mapping
  std::unique_ptr<Storage> storage_;  // heap-held, so base_ survives a move
  const char* base_ = nullptr;
  size_t size_ = 0;
  std::string profile_, library_;
  Summary summary_;
  std::unique_ptr<State> st_;
};

}  // namespace terrace::mcap
