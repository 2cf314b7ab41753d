// A writer of MCAP files (mcap.dev/spec, version 0): the container rosbag2 and Foxglove
// read. No MCAP library is packaged for Debian 12, so this is the writer's half of the
// spec, as much of it as a recording needs:
//
//   magic, Header, [Chunk of Schema/Channel/Message records, its Message Indexes]...,
//   Data End, summary (Schemas, Channels, Statistics, Chunk Indexes), Summary Offsets,
//   Footer, magic
//
// Chunks are not compressed (compression ""); every CRC is written. A file is valid only
// once Finish() has written its summary and footer: a writer destroyed before leaves a
// file without them, which indexed readers refuse (the recorder writes under a temporary
// name and renames a finished file). Tested against an independent reader, the npm
// package @mcap/core (tests/mcap/).
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace viewplan::mcap {

struct WriterOptions {
  std::string profile = "ros2";      ///< the Header's profile (the ros2 profile: cdr, ros2msg)
  std::string library = "viewplan";  ///< the Header's library
  /// A chunk is closed once its records reach this many bytes (rosbag2's default).
  std::size_t chunk_size = 768 * 1024;
};

class Writer {
 public:
  /// Creates (or empties) `path` and writes the magic and the Header. Throws
  /// std::runtime_error naming the file if it cannot be written.
  explicit Writer(const std::string& path, const WriterOptions& options = {});
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// A new schema (ids from 1; 0 means "no schema" in MCAP).
  std::uint16_t AddSchema(const std::string& name, const std::string& encoding,
                          const std::string& data);
  /// A new channel on schema `schema_id` (ids from 0).
  std::uint16_t AddChannel(std::uint16_t schema_id, const std::string& topic,
                           const std::string& message_encoding,
                           const std::map<std::string, std::string>& metadata);
  /// One message of `channel_id`; times in nanoseconds (since the Unix epoch, or from the
  /// start of a simulation). Its sequence number is the channel's count of messages so far.
  void Write(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
             const std::uint8_t* data, std::size_t size);
  /// Closes the last chunk and writes the summary and footer; the writer takes no more.
  /// Throws std::runtime_error if the file could not be written.
  void Finish();

  std::uint64_t message_count() const { return message_count_; }

 private:
  struct ChunkIndex {
    std::uint64_t start_time, end_time, offset, length, index_length, records_size;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  /// Appends to the file, counting its offset and the data section's CRC.
  void Emit(const std::string& bytes);
  void CloseChunk();
  std::string StatisticsRecord() const;
  void Check(const char* what);

  std::string path_;
  WriterOptions options_;
  std::ofstream file_;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  bool finished_ = false;

  // The open chunk: its records, time span, and each channel's (log time, offset) pairs.
  std::string chunk_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;

  // For the summary.
  std::vector<std::string> schema_records_, channel_records_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<std::uint32_t> sequence_;  // of each channel: its messages so far
  std::uint64_t message_count_ = 0, start_time_ = 0, end_time_ = 0;
};

}  // namespace viewplan::mcap
