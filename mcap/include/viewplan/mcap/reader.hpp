// A reader of MCAP files, the half `viewplan replay` needs: the summary's schemas and
// channels, then every message in file order. Chunks must be uncompressed (as this
// project's writer.hpp writes them; `mcap convert --compression none` makes any file so);
// attachments, metadata and indexes are skipped. Reads the file as it goes: its memory
// is a chunk's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <string>

namespace viewplan::mcap {

struct Schema {
  std::uint16_t id = 0;
  std::string name, encoding, data;
};

struct Channel {
  std::uint16_t id = 0, schema_id = 0;
  std::string topic, message_encoding;
  std::map<std::string, std::string> metadata;
};

/// A message as read; `data` is valid only during the callback that is given it.
struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0, publish_time = 0;  ///< [ns]
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

namespace detail {
class Cursor;
}

class Reader {
 public:
  using MessageCallback = std::function<void(const MessageView&)>;

  /// Opens `path`, checks its magic at both ends and reads the schemas and channels of its
  /// summary (a file without a summary has them in its data section). Throws
  /// std::runtime_error "mcap: <path>: <why>", naming the byte where a record is not as
  /// MCAP's specification has it (one that runs past the end, a channel or message that
  /// points to a schema or channel no record before it defines, a chunk in a chunk).
  explicit Reader(const std::string& path);

  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }

  /// Calls `on_message` for every message, in the order of the file; a schema or channel
  /// met in the data section is added first. Throws std::runtime_error as the constructor.
  void ForEachMessage(const MessageCallback& on_message);

 private:
  /// The records in `bytes`, which start at byte `offset` of the file (a data section's
  /// record, the summary or a chunk's records), `on_message` for messages (none: skipped,
  /// and the chunks too).
  void Parse(const std::string& bytes, std::uint64_t offset, const MessageCallback& on_message,
             bool in_chunk);
  /// One record's content (Parse's); false at the end of the data (Data End, Footer).
  bool ParseRecord(std::uint8_t opcode, detail::Cursor& content, std::uint64_t offset,
                   const MessageCallback& on_message, bool in_chunk);
  void ReadMessage(detail::Cursor& content, const MessageCallback& on_message) const;
  void ReadChunk(detail::Cursor& content, std::uint64_t offset, const MessageCallback& on_message);
  [[noreturn]] void Fail(const std::string& why) const;

  std::string path_;
  std::ifstream file_;
  std::uint64_t size_ = 0;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
};

}  // namespace viewplan::mcap
