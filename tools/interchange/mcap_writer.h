#pragma once
/// @file
/// An MCAP file written record by record (the format of the MCAP specification, version 0:
/// Foxglove, PlotJuggler and the `mcap` tools open it). Messages go into chunks of about
/// kChunkBytes, each compressed with zstd and followed by its message indexes; the file ends
/// with the summary (schemas, channels, statistics, metadata and chunk indexes, each group
/// found by a summary offset) and a footer whose CRC covers it, so a reader can seek by time
/// and topic without reading the data. Debian has no MCAP library: this follows the
/// specification's record layouts (little-endian; strings and maps with a uint32 byte length).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "cosim/output_file.h"

namespace aerocosim {

class McapWriter {
 public:
  static constexpr std::size_t kChunkBytes = std::size_t{1} << 20;  ///< uncompressed
  /// Starts the file (through OutputFile: it appears whole at commit(), or not at all).
  /// `library` names the writer in the header record.
  McapWriter(const std::string& path, const std::string& library, int zstd_level = 3);

  /// Returns the schema's id (from 1).
  uint16_t addSchema(const std::string& name, const std::string& encoding, const std::string& data);
  /// Returns the channel's id (from 0). `schema_id` 0: none.
  uint16_t addChannel(const std::string& topic, uint16_t schema_id, const std::string& message_encoding,
                      const std::map<std::string, std::string>& metadata = {});
  /// A Metadata record (name, key/value pairs), found through the summary's metadata index.
  void addMetadata(const std::string& name, const std::map<std::string, std::string>& values);
  /// One message; times in ns.
  void write(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
             const std::string& data);
  /// Writes the last chunk, the summary and the footer, and puts the file in place.
  void commit();

  uint64_t messages() const { return message_count_; }

 private:
  struct ChunkIndex {
    uint64_t start_time, end_time, offset, length, message_index_length, compressed_size, uncompressed_size;
    std::map<uint16_t, uint64_t> message_index_offsets;
  };
  void put(const std::string& record);  ///< to the file, counted in the data section's CRC
  void flushChunk();

  OutputFile out_;
  int zstd_level_;
  uint64_t offset_ = 0;  ///< bytes written so far
  uint32_t data_crc_ = 0;
  std::vector<std::string> schema_records_, channel_records_;
  struct Metadata {
    uint64_t offset, length;
    std::string name;
  };
  std::vector<Metadata> metadata_;
  std::vector<ChunkIndex> chunk_indexes_;
  // The open chunk: its records, and per channel (log time, offset in it) of each message.
  std::string chunk_;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_messages_;
  uint64_t chunk_start_ = 0, chunk_end_ = 0;
  // Statistics.
  uint64_t message_count_ = 0, first_time_ = UINT64_MAX, last_time_ = 0;
  std::map<uint16_t, uint64_t> per_channel_;
};

}  // namespace aerocosim
