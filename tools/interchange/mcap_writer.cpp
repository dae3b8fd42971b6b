#include "tools/interchange/mcap_writer.h"

#include <zlib.h>
#include <zstd.h>

#include <stdexcept>

namespace aerocosim {
namespace {

// Opcodes of the MCAP records written here.
enum Op : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};
const std::string kMagic("\x89MCAP0\r\n", 8);

/// A record's content, little-endian.
class Content {
 public:
  Content& u(uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) s_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
    return *this;
  }
  Content& u8(uint8_t v) { return u(v, 1); }
  Content& u16(uint16_t v) { return u(v, 2); }
  Content& u32(uint32_t v) { return u(v, 4); }
  Content& u64(uint64_t v) { return u(v, 8); }
  Content& raw(const std::string& b) {
    s_ += b;
    return *this;
  }
  Content& str(const std::string& v) { return u32(static_cast<uint32_t>(v.size())).raw(v); }
  Content& bytes64(const std::string& v) { return u64(v.size()).raw(v); }
  Content& map(const std::map<std::string, std::string>& m) {
    Content entries;
    for (const auto& [k, v] : m) entries.str(k).str(v);
    return str(entries.s_);  // a uint32 byte length, then the entries
  }
  template <typename V>
  Content& idMap(const std::map<uint16_t, V>& m) {
    u32(static_cast<uint32_t>(m.size() * (2 + sizeof(uint64_t))));
    for (const auto& [k, v] : m) u16(k).u64(v);
    return *this;
  }
  const std::string& bytes() const { return s_; }

 private:
  std::string s_;
};

std::string record(uint8_t op, const Content& c) {
  Content r;
  r.u8(op).u64(c.bytes().size()).raw(c.bytes());
  return r.bytes();
}

uint32_t crc32Of(uint32_t crc, const std::string& b) {
  return static_cast<uint32_t>(::crc32(crc, reinterpret_cast<const Bytef*>(b.data()), static_cast<uInt>(b.size())));
}

}  // namespace

McapWriter::McapWriter(const std::string& path, const std::string& library, int zstd_level)
    : out_(path), zstd_level_(zstd_level) {
  put(kMagic);
  put(record(kHeader, Content().str("").str(library)));  // no profile: not ros1 / ros2
}

void McapWriter::put(const std::string& bytes) {
  out_.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  data_crc_ = crc32Of(data_crc_, bytes);
  offset_ += bytes.size();
}

uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding, const std::string& data) {
  const auto id = static_cast<uint16_t>(schema_records_.size() + 1);
  const std::string r = record(kSchema, Content().u16(id).str(name).str(encoding).str(data));
  schema_records_.push_back(r);
  put(r);  // in the data section before any chunk that uses it, and again in the summary
  return id;
}

uint16_t McapWriter::addChannel(const std::string& topic, uint16_t schema_id, const std::string& message_encoding,
                                const std::map<std::string, std::string>& metadata) {
  if (channel_records_.size() >= 65535) throw std::runtime_error("MCAP holds at most 65535 channels");
  const auto id = static_cast<uint16_t>(channel_records_.size());
  const std::string r =
      record(kChannel, Content().u16(id).u16(schema_id).str(topic).str(message_encoding).map(metadata));
  channel_records_.push_back(r);
  // Written at once, outside the open chunk: the chunk comes later in the file, so every
  // message follows its channel.
  put(r);
  return id;
}

void McapWriter::addMetadata(const std::string& name, const std::map<std::string, std::string>& values) {
  const std::string r = record(kMetadata, Content().str(name).map(values));
  metadata_.push_back({offset_, r.size(), name});
  put(r);
}

void McapWriter::write(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
                       const std::string& data) {
  if (chunk_.empty()) chunk_start_ = chunk_end_ = log_time_ns;
  chunk_start_ = std::min(chunk_start_, log_time_ns);
  chunk_end_ = std::max(chunk_end_, log_time_ns);
  chunk_messages_[channel_id].emplace_back(log_time_ns, chunk_.size());
  chunk_ += record(kMessage, Content().u16(channel_id).u32(sequence).u64(log_time_ns).u64(publish_time_ns).raw(data));
  ++message_count_;
  ++per_channel_[channel_id];
  first_time_ = std::min(first_time_, log_time_ns);
  last_time_ = std::max(last_time_, log_time_ns);
  if (chunk_.size() >= kChunkBytes) flushChunk();
}

void McapWriter::flushChunk() {
  if (chunk_.empty()) return;
  std::string compressed(ZSTD_compressBound(chunk_.size()), '\0');
  const std::size_t n = ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(), chunk_.size(), zstd_level_);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  compressed.resize(n);
  ChunkIndex ix{};
  ix.start_time = chunk_start_;
  ix.end_time = chunk_end_;
  ix.offset = offset_;
  ix.compressed_size = compressed.size();
  ix.uncompressed_size = chunk_.size();
  const std::string chunk = record(kChunk, Content()
                                               .u64(chunk_start_)
                                               .u64(chunk_end_)
                                               .u64(chunk_.size())
                                               .u32(crc32Of(0, chunk_))
                                               .str("zstd")
                                               .bytes64(compressed));
  put(chunk);
  ix.length = chunk.size();
  const uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_messages_) {
    Content c;
    c.u16(channel).u32(static_cast<uint32_t>(entries.size() * 16));
    for (const auto& [time, at] : entries) c.u64(time).u64(at);
    ix.message_index_offsets[channel] = offset_;
    put(record(kMessageIndex, c));
  }
  ix.message_index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(ix);
  chunk_.clear();
  chunk_messages_.clear();
}

void McapWriter::commit() {
  flushChunk();
  put(record(kDataEnd, Content().u32(data_crc_)));
  // The summary, group by group; each group's place is given by a summary offset.
  const uint64_t summary_start = offset_;
  uint32_t summary_crc = 0;
  std::vector<std::string> offsets;
  auto group = [&](uint8_t op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const uint64_t start = offset_;
    for (const auto& r : records) {
      out_.stream().write(r.data(), static_cast<std::streamsize>(r.size()));
      summary_crc = crc32Of(summary_crc, r);
      offset_ += r.size();
    }
    offsets.push_back(record(kSummaryOffset, Content().u8(op).u64(start).u64(offset_ - start)));
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  group(kStatistics, {record(kStatistics, Content()
                                              .u64(message_count_)
                                              .u16(static_cast<uint16_t>(schema_records_.size()))
                                              .u32(static_cast<uint32_t>(channel_records_.size()))
                                              .u32(0)  // attachments
                                              .u32(static_cast<uint32_t>(metadata_.size()))
                                              .u32(static_cast<uint32_t>(chunk_indexes_.size()))
                                              .u64(message_count_ ? first_time_ : 0)
                                              .u64(message_count_ ? last_time_ : 0)
                                              .idMap(per_channel_))});
  std::vector<std::string> metadata_indexes;
  for (const auto& m : metadata_)
    metadata_indexes.push_back(record(kMetadataIndex, Content().u64(m.offset).u64(m.length).str(m.name)));
  group(kMetadataIndex, metadata_indexes);
  std::vector<std::string> chunk_indexes;
  for (const auto& ix : chunk_indexes_)
    chunk_indexes.push_back(record(kChunkIndex, Content()
                                                    .u64(ix.start_time)
                                                    .u64(ix.end_time)
                                                    .u64(ix.offset)
                                                    .u64(ix.length)
                                                    .idMap(ix.message_index_offsets)
                                                    .u64(ix.message_index_length)
                                                    .str("zstd")
                                                    .u64(ix.compressed_size)
                                                    .u64(ix.uncompressed_size)));
  group(kChunkIndex, chunk_indexes);
  const uint64_t summary_offset_start = offset_;
  for (const auto& r : offsets) {
    out_.stream().write(r.data(), static_cast<std::streamsize>(r.size()));
    summary_crc = crc32Of(summary_crc, r);
    offset_ += r.size();
  }
  // The footer: its CRC covers the summary, the offsets and the footer up to the CRC itself.
  Content footer;
  footer.u8(kFooter).u64(8 + 8 + 4).u64(summary_start).u64(offsets.empty() ? 0 : summary_offset_start);
  summary_crc = crc32Of(summary_crc, footer.bytes());
  footer.u32(summary_crc).raw(kMagic);
  out_.stream().write(footer.bytes().data(), static_cast<std::streamsize>(footer.bytes().size()));
  out_.commit();
}

}  // namespace aerocosim
