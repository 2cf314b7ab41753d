#include "viewplan/mcap/reader.hpp"

#include <stdexcept>
#include <utility>

namespace viewplan::mcap {

namespace {

constexpr char kMagic[] = "\x89MCAP0\r\n";
constexpr std::size_t kMagicSize = 8;
constexpr std::size_t kFooterSize = 1 + 8 + 8 + 8 + 4;

// A record that is not as MCAP's specification has it: Parse names the record's offset.
using Malformed = std::out_of_range;

}  // namespace

namespace detail {

// Reads little-endian fields from a record's content; throws Malformed when it runs past
// the end.
class Cursor {
 public:
  explicit Cursor(const std::string& bytes, std::size_t at = 0, std::size_t end = std::string::npos)
      : bytes_(bytes), at_(at), end_(end == std::string::npos ? bytes.size() : end) {}
  std::uint64_t Number(int size) {
    Need(static_cast<std::size_t>(size));
    std::uint64_t value = 0;
    for (int i = 0; i < size; ++i) {
      value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[at_ + i])) << (8 * i);
    }
    at_ += static_cast<std::size_t>(size);
    return value;
  }
  std::uint8_t U8() { return static_cast<std::uint8_t>(Number(1)); }
  std::uint16_t U16() { return static_cast<std::uint16_t>(Number(2)); }
  std::uint32_t U32() { return static_cast<std::uint32_t>(Number(4)); }
  std::uint64_t U64() { return Number(8); }
  std::string Text() { return Bytes(U32()); }
  std::string Bytes(std::size_t size) {
    Need(size);
    std::string bytes = bytes_.substr(at_, size);
    at_ += size;
    return bytes;
  }
  std::map<std::string, std::string> TextMap() {
    const std::size_t size = U32();
    const std::size_t end = at_ + size;
    if (end > end_) throw Malformed("a map past the end of its record");
    std::map<std::string, std::string> entries;
    while (at_ < end) {
      std::string key = Text();
      entries[std::move(key)] = Text();
    }
    return entries;
  }
  std::size_t at() const { return at_; }
  std::size_t left() const { return end_ - at_; }
  const char* data() const { return bytes_.data() + at_; }
  void Skip(std::size_t size) {
    Need(size);
    at_ += size;
  }

 private:
  void Need(std::size_t size) const {
    if (size > end_ - at_) throw Malformed("a field past the end of its record");
  }
  const std::string& bytes_;
  std::size_t at_, end_;
};

}  // namespace detail

using detail::Cursor;

Reader::Reader(const std::string& path) : path_(path), file_(path, std::ios::binary) {
  if (!file_) Fail("cannot be read");
  file_.seekg(0, std::ios::end);
  size_ = static_cast<std::uint64_t>(file_.tellg());
  if (size_ < 2 * kMagicSize + kFooterSize) {
    Fail("too short to be an MCAP file (" + std::to_string(size_) + " bytes)");
  }
  std::string head(kMagicSize, '\0'), tail(kMagicSize + kFooterSize, '\0');
  file_.seekg(0);
  file_.read(head.data(), kMagicSize);
  file_.seekg(static_cast<std::streamoff>(size_ - tail.size()));
  file_.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  const std::uint64_t footer_at = size_ - tail.size();
  if (!file_) Fail("cannot be read");
  if (head != std::string(kMagic, kMagicSize)) Fail("no MCAP magic at byte 0 (not MCAP)");
  if (tail.substr(kFooterSize) != std::string(kMagic, kMagicSize)) {
    Fail("no MCAP magic at its end, byte " + std::to_string(footer_at + kFooterSize) +
         " (not finished, or cut short)");
  }
  try {
    Cursor footer(tail);
    if (footer.U8() != 0x02) Fail("no footer at byte " + std::to_string(footer_at));
    footer.U64();
    const std::uint64_t summary_start = footer.U64();
    if (summary_start == 0) return;  // no summary: schemas and channels come with the data
    const std::uint64_t summary_end = footer_at;
    if (summary_start < kMagicSize || summary_start >= summary_end) {
      Fail("its footer (byte " + std::to_string(footer_at) + ") puts the summary at byte " +
           std::to_string(summary_start) + ", outside the file's records");
    }
    std::string summary(summary_end - summary_start, '\0');
    file_.seekg(static_cast<std::streamoff>(summary_start));
    file_.read(summary.data(), static_cast<std::streamsize>(summary.size()));
    Parse(summary, summary_start, nullptr, /*in_chunk=*/false);
  } catch (const Malformed& error) {
    Fail(error.what());
  }
}

void Reader::Fail(const std::string& why) const {
  throw std::runtime_error("mcap: " + path_ + ": " + why);
}

void Reader::Parse(const std::string& bytes, std::uint64_t offset,
                   const MessageCallback& on_message, bool in_chunk) {
  Cursor records(bytes);
  while (records.left() > 0) {
    const std::uint64_t at = offset + records.at();
    try {
      const std::uint8_t opcode = records.U8();
      const std::uint64_t length = records.U64();
      if (length > records.left()) {
        throw Malformed("it runs past the end of the file (" + std::to_string(length) +
                        " bytes long)");
      }
      Cursor content(bytes, records.at(), records.at() + length);
      records.Skip(length);
      if (!ParseRecord(opcode, content, offset, on_message, in_chunk)) return;
    } catch (const Malformed& error) {
      Fail("the record at byte " + std::to_string(at) + ": " + error.what());
    }
  }
}

bool Reader::ParseRecord(std::uint8_t opcode, Cursor& content, std::uint64_t offset,
                         const MessageCallback& on_message, bool in_chunk) {
  switch (opcode) {
    case 0x03: {  // Schema
      Schema schema;
      schema.id = content.U16();
      schema.name = content.Text();
      schema.encoding = content.Text();
      schema.data = content.Text();
      schemas_[schema.id] = std::move(schema);
      return true;
    }
    case 0x04: {  // Channel; its schema comes before it (0: none)
      Channel channel;
      channel.id = content.U16();
      channel.schema_id = content.U16();
      channel.topic = content.Text();
      channel.message_encoding = content.Text();
      channel.metadata = content.TextMap();
      if (channel.schema_id != 0 && schemas_.count(channel.schema_id) == 0) {
        throw Malformed("channel " + std::to_string(channel.id) + " (" + channel.topic +
                        ") has schema " + std::to_string(channel.schema_id) +
                        ", which no schema record before it defines");
      }
      channels_[channel.id] = std::move(channel);
      return true;
    }
    case 0x05:  // Message
      if (on_message) ReadMessage(content, on_message);
      return true;
    case 0x06:  // Chunk
      if (in_chunk) throw Malformed("a chunk inside a chunk");
      if (on_message) ReadChunk(content, offset, on_message);
      return true;
    case 0x0F:  // Data End
    case 0x02:  // Footer
      return false;
    default:  // attachments, metadata, indexes, statistics: not needed
      return true;
  }
}

void Reader::ReadMessage(Cursor& content, const MessageCallback& on_message) const {
  MessageView message;
  message.channel_id = content.U16();
  message.sequence = content.U32();
  message.log_time = content.U64();
  message.publish_time = content.U64();
  message.data = reinterpret_cast<const std::uint8_t*>(content.data());
  message.size = content.left();
  if (channels_.count(message.channel_id) == 0) {
    throw Malformed("a message of channel " + std::to_string(message.channel_id) +
                    ", which no channel record before it defines");
  }
  on_message(message);
}

void Reader::ReadChunk(Cursor& content, std::uint64_t offset, const MessageCallback& on_message) {
  content.Skip(8 + 8 + 8 + 4);  // start and end time, uncompressed size and CRC
  const std::string compression = content.Text();
  if (!compression.empty()) {
    throw Malformed("a chunk compressed with " + compression +
                    " (only uncompressed chunks are read; `mcap convert --compression none` "
                    "makes them)");
  }
  const std::uint64_t size = content.U64();
  if (size != content.left()) throw Malformed("a chunk whose records are not its size");
  const std::uint64_t records_at = offset + content.at();
  Parse(content.Bytes(size), records_at, on_message, /*in_chunk=*/true);
}

void Reader::ForEachMessage(const std::function<void(const MessageView&)>& on_message) {
  // The data section, record by record: a chunk at a time in memory.
  file_.clear();
  file_.seekg(kMagicSize);
  std::uint64_t at = kMagicSize;
  while (at + 9 <= size_) {
    std::string head(9, '\0');
    file_.read(head.data(), 9);
    if (!file_) Fail("cannot be read at byte " + std::to_string(at));
    Cursor fields(head);
    const std::uint8_t opcode = fields.U8();
    const std::uint64_t length = fields.U64();
    if (opcode == 0x0F || opcode == 0x02) return;  // Data End, Footer: the data is over
    if (length > size_ - at - 9) {
      Fail("the record at byte " + std::to_string(at) + ": it runs past the end of the file (" +
           std::to_string(length) + " bytes long)");
    }
    std::string record = head + std::string(length, '\0');
    file_.read(record.data() + 9, static_cast<std::streamsize>(length));
    if (!file_) Fail("cannot be read at byte " + std::to_string(at));
    Parse(record, at, on_message, /*in_chunk=*/false);
    at += 9 + length;
  }
  Fail("no Data End record");
}

}  // namespace viewplan::mcap
