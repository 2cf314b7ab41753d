#include "viewplan/mcap/reader.hpp"

#include <stdexcept>
#include <utility>

namespace viewplan::mcap {

namespace {

constexpr char kMagic[] = "\x89MCAP0\r\n";
constexpr std::size_t kMagicSize = 8;
constexpr std::size_t kFooterSize = 1 + 8 + 8 + 8 + 4;

// Reads little-endian fields from a record's content; throws when it runs past the end.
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
  std::string Text() {
    const std::size_t size = U32();
    Need(size);
    std::string text = bytes_.substr(at_, size);
    at_ += size;
    return text;
  }
  std::map<std::string, std::string> TextMap() {
    const std::size_t end = at_ + U32();
    if (end > end_) throw std::out_of_range("a map past the end of its record");
    std::map<std::string, std::string> entries;
    while (at_ < end) {
      std::string key = Text();
      entries[std::move(key)] = Text();
    }
    return entries;
  }
  std::size_t at() const { return at_; }
  std::size_t left() const { return end_ - at_; }
  void Skip(std::size_t size) {
    Need(size);
    at_ += size;
  }

 private:
  void Need(std::size_t size) const {
    if (size > end_ - at_) throw std::out_of_range("a field past the end of its record");
  }
  const std::string& bytes_;
  std::size_t at_, end_;
};

}  // namespace

Reader::Reader(const std::string& path) : path_(path), file_(path, std::ios::binary) {
  if (!file_) Fail("cannot be read");
  file_.seekg(0, std::ios::end);
  size_ = static_cast<std::uint64_t>(file_.tellg());
  if (size_ < 2 * kMagicSize + kFooterSize) Fail("too short to be an MCAP file");
  std::string head(kMagicSize, '\0'), tail(kMagicSize + kFooterSize, '\0');
  file_.seekg(0);
  file_.read(head.data(), kMagicSize);
  file_.seekg(static_cast<std::streamoff>(size_ - tail.size()));
  file_.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  if (!file_ || head != std::string(kMagic, kMagicSize) ||
      tail.substr(kFooterSize) != std::string(kMagic, kMagicSize)) {
    Fail("no MCAP magic at its start and end (not MCAP, or not finished)");
  }
  try {
    Cursor footer(tail);
    if (footer.U8() != 0x02) Fail("no footer before the end magic");
    footer.U64();
    const std::uint64_t summary_start = footer.U64();
    if (summary_start == 0) return;  // no summary: schemas and channels come with the data
    const std::uint64_t summary_end = size_ - tail.size();
    if (summary_start >= summary_end) Fail("its footer points past the summary");
    std::string summary(summary_end - summary_start, '\0');
    file_.seekg(static_cast<std::streamoff>(summary_start));
    file_.read(summary.data(), static_cast<std::streamsize>(summary.size()));
    Parse(summary, nullptr);
  } catch (const std::out_of_range& error) {
    Fail(error.what());
  }
}

void Reader::Fail(const std::string& why) const {
  throw std::runtime_error("mcap: " + path_ + ": " + why);
}

void Reader::Parse(const std::string& bytes,
                   const std::function<void(const MessageView&)>& on_message) {
  Cursor records(bytes);
  while (records.left() > 0) {
    const std::uint8_t opcode = records.U8();
    const std::uint64_t length = records.U64();
    if (length > records.left()) Fail("a record runs past the end");
    Cursor content(bytes, records.at(), records.at() + length);
    records.Skip(length);
    if (opcode == 0x03) {  // Schema
      Schema schema;
      schema.id = content.U16();
      schema.name = content.Text();
      schema.encoding = content.Text();
      schema.data = content.Text();
      schemas_[schema.id] = std::move(schema);
    } else if (opcode == 0x04) {  // Channel
      Channel channel;
      channel.id = content.U16();
      channel.schema_id = content.U16();
      channel.topic = content.Text();
      channel.message_encoding = content.Text();
      channel.metadata = content.TextMap();
      channels_[channel.id] = std::move(channel);
    } else if (opcode == 0x05 && on_message) {  // Message
      MessageView message;
      message.channel_id = content.U16();
      message.sequence = content.U32();
      message.log_time = content.U64();
      message.publish_time = content.U64();
      message.data = reinterpret_cast<const std::uint8_t*>(bytes.data() + content.at());
      message.size = content.left();
      if (channels_.count(message.channel_id) == 0) Fail("a message of an unknown channel");
      on_message(message);
    } else if (opcode == 0x06 &&
               on_message) {  // Chunk: start, end, size, CRC, compression, records
      content.Skip(8 + 8 + 8 + 4);
      const std::string compression = content.Text();
      if (!compression.empty()) {
        Fail("a chunk compressed with " + compression +
             " (only uncompressed chunks are read; `mcap convert --compression none` makes them)");
      }
      const std::uint64_t size = content.U64();
      if (size != content.left()) Fail("a chunk whose records are not its size");
      Parse(bytes.substr(content.at(), size), on_message);
    } else if (opcode == 0x0F || opcode == 0x02) {  // Data End, Footer
      return;
    }
  }
}

void Reader::ForEachMessage(const std::function<void(const MessageView&)>& on_message) {
  // The data section, record by record: a chunk at a time in memory.
  file_.clear();
  file_.seekg(kMagicSize);
  std::uint64_t at = kMagicSize;
  while (at + 9 <= size_) {
    std::string head(9, '\0');
    file_.read(head.data(), 9);
    if (!file_) Fail("cannot be read");
    Cursor fields(head);
    const std::uint8_t opcode = fields.U8();
    const std::uint64_t length = fields.U64();
    if (opcode == 0x0F || opcode == 0x02) return;  // Data End, Footer: the data is over
    if (length > size_ - at - 9) Fail("a record runs past the end");
    std::string record = head + std::string(length, '\0');
    file_.read(record.data() + 9, static_cast<std::streamsize>(length));
    if (!file_) Fail("cannot be read");
    try {
      Parse(record, on_message);
    } catch (const std::out_of_range& error) {
      Fail(error.what());
    }
    at += 9 + length;
  }
  Fail("no Data End record");
}

}  // namespace viewplan::mcap
