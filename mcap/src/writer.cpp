#include "viewplan/mcap/writer.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "viewplan/mcap/crc32.hpp"

namespace viewplan::mcap {

namespace {

constexpr char kMagic[] = "\x89MCAP0\r\n";  // 8 bytes, without the string's NUL

// Opcodes (spec: "Records").
enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Little-endian fields, as every MCAP integer is; strings and byte arrays with a uint32
// length in front, maps with a uint32 length of their entries in bytes.
void Put(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}
void U8(std::string& out, std::uint8_t value) { Put(out, value, 1); }
void U16(std::string& out, std::uint16_t value) { Put(out, value, 2); }
void U32(std::string& out, std::uint32_t value) { Put(out, value, 4); }
void U64(std::string& out, std::uint64_t value) { Put(out, value, 8); }
void Text(std::string& out, const std::string& text) {
  U32(out, static_cast<std::uint32_t>(text.size()));
  out += text;
}
template <class Entries, class PutEntry>
void Map(std::string& out, const Entries& entries, PutEntry put) {
  std::string body;
  for (const auto& [key, value] : entries) put(body, key, value);
  Text(out, body);
}

/// opcode, uint64 length, content.
std::string Record(Opcode opcode, const std::string& content) {
  std::string record;
  U8(record, opcode);
  U64(record, content.size());
  return record + content;
}

}  // namespace

Writer::Writer(const std::string& path, const WriterOptions& options)
    : path_(path), options_(options), file_(path, std::ios::binary | std::ios::trunc) {
  Check("create");
  Emit(std::string(kMagic, 8));
  std::string header;
  Text(header, options_.profile);
  Text(header, options_.library);
  Emit(Record(kHeader, header));
}

void Writer::Check(const char* what) {
  if (!file_) throw std::runtime_error("mcap: could not " + std::string(what) + " " + path_);
}

void Writer::Emit(const std::string& bytes) {
  file_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  Check("write");
  offset_ += bytes.size();
  data_crc_ = Crc32(bytes.data(), bytes.size(), data_crc_);
}

std::uint16_t Writer::AddSchema(const std::string& name, const std::string& encoding,
                                const std::string& data) {
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);
  std::string schema;
  U16(schema, id);
  Text(schema, name);
  Text(schema, encoding);
  Text(schema, data);
  schema_records_.push_back(Record(kSchema, schema));
  chunk_ += schema_records_.back();  // before any message of it, for streaming readers
  return id;
}

std::uint16_t Writer::AddChannel(std::uint16_t schema_id, const std::string& topic,
                                 const std::string& message_encoding,
                                 const std::map<std::string, std::string>& metadata) {
  const auto id = static_cast<std::uint16_t>(channel_records_.size());
  std::string channel;
  U16(channel, id);
  U16(channel, schema_id);
  Text(channel, topic);
  Text(channel, message_encoding);
  Map(channel, metadata, [](std::string& out, const std::string& key, const std::string& value) {
    Text(out, key);
    Text(out, value);
  });
  channel_records_.push_back(Record(kChannel, channel));
  chunk_ += channel_records_.back();
  sequence_.push_back(0);
  return id;
}

void Writer::Write(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                   const std::uint8_t* data, std::size_t size) {
  if (finished_) throw std::logic_error("mcap: Write() after Finish()");
  if (channel_id >= sequence_.size()) throw std::logic_error("mcap: no such channel");
  std::string message;
  U16(message, channel_id);
  U32(message, sequence_[channel_id]++);
  U64(message, log_time);
  U64(message, publish_time);
  message.append(reinterpret_cast<const char*>(data), size);
  if (chunk_index_.empty()) chunk_start_ = chunk_end_ = log_time;
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_[channel_id].emplace_back(log_time, chunk_.size());
  chunk_ += Record(kMessage, message);
  if (message_count_ == 0) start_time_ = end_time_ = log_time;
  start_time_ = std::min(start_time_, log_time);
  end_time_ = std::max(end_time_, log_time);
  ++message_count_;
  if (chunk_.size() >= options_.chunk_size) CloseChunk();
}

// A Chunk record of the records gathered, then a Message Index per channel in it.
void Writer::CloseChunk() {
  if (chunk_.empty()) return;
  if (chunk_index_.empty()) chunk_start_ = chunk_end_ = 0;  // only schemas and channels
  ChunkIndex index{chunk_start_, chunk_end_, offset_, 0, 0, chunk_.size(), {}};
  std::string chunk;
  U64(chunk, chunk_start_);
  U64(chunk, chunk_end_);
  U64(chunk, chunk_.size());  // uncompressed size
  U32(chunk, Crc32(chunk_.data(), chunk_.size()));
  Text(chunk, "");  // no compression
  U64(chunk, chunk_.size());
  chunk += chunk_;
  const std::string record = Record(kChunk, chunk);
  index.length = record.size();
  Emit(record);
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    std::string message_index;
    U16(message_index, channel);
    Map(message_index, entries, [](std::string& out, std::uint64_t time, std::uint64_t at) {
      U64(out, time);
      U64(out, at);
    });
    index.index_offsets[channel] = offset_;
    Emit(Record(kMessageIndex, message_index));
  }
  index.index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(index);
  chunk_.clear();
  chunk_index_.clear();
}

std::string Writer::StatisticsRecord() const {
  std::string statistics;
  U64(statistics, message_count_);
  U16(statistics, static_cast<std::uint16_t>(schema_records_.size()));
  U32(statistics, static_cast<std::uint32_t>(channel_records_.size()));
  U32(statistics, 0);  // attachments
  U32(statistics, 0);  // metadata
  U32(statistics, static_cast<std::uint32_t>(chunk_indexes_.size()));
  U64(statistics, start_time_);
  U64(statistics, end_time_);
  std::map<std::uint16_t, std::uint64_t> counts;
  for (std::size_t channel = 0; channel < sequence_.size(); ++channel) {
    counts[static_cast<std::uint16_t>(channel)] = sequence_[channel];
  }
  Map(statistics, counts, [](std::string& out, std::uint16_t channel, std::uint64_t count) {
    U16(out, channel);
    U64(out, count);
  });
  return Record(kStatistics, statistics);
}

void Writer::Finish() {
  if (finished_) return;
  CloseChunk();
  std::string data_end;
  U32(data_end, data_crc_);
  Emit(Record(kDataEnd, data_end));

  // The summary: one group of records per opcode, each found through a Summary Offset.
  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0;
  const auto emit_summary = [&](const std::string& bytes) {
    Emit(bytes);
    summary_crc = Crc32(bytes.data(), bytes.size(), summary_crc);
  };
  std::vector<std::string> offsets;
  const auto group = [&](Opcode opcode, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = offset_;
    for (const std::string& record : records) emit_summary(record);
    std::string summary_offset;
    U8(summary_offset, opcode);
    U64(summary_offset, start);
    U64(summary_offset, offset_ - start);
    offsets.push_back(Record(kSummaryOffset, summary_offset));
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  group(kStatistics, {StatisticsRecord()});
  std::vector<std::string> chunk_indexes;
  for (const ChunkIndex& index : chunk_indexes_) {
    std::string record;
    U64(record, index.start_time);
    U64(record, index.end_time);
    U64(record, index.offset);
    U64(record, index.length);
    Map(record, index.index_offsets, [](std::string& out, std::uint16_t channel, std::uint64_t at) {
      U16(out, channel);
      U64(out, at);
    });
    U64(record, index.index_length);
    Text(record, "");
    U64(record, index.records_size);  // compressed size: the same, uncompressed
    U64(record, index.records_size);
    chunk_indexes.push_back(Record(kChunkIndex, record));
  }
  group(kChunkIndex, chunk_indexes);
  const std::uint64_t summary_offset_start = offset_;
  for (const std::string& record : offsets) emit_summary(record);

  // The footer's CRC covers the summary up to and including its own two offsets.
  std::string footer;
  U8(footer, kFooter);
  U64(footer, 8 + 8 + 4);
  U64(footer, summary_start);
  U64(footer, summary_offset_start);
  summary_crc = Crc32(footer.data(), footer.size(), summary_crc);
  U32(footer, summary_crc);
  Emit(footer);
  Emit(std::string(kMagic, 8));
  file_.close();
  Check("close");
  finished_ = true;
}

}  // namespace viewplan::mcap
