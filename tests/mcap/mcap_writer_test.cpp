// The MCAP writer's framing and the reader that reads it back (mcap/), and the CDR bytes
// they carry (cdr_serialize.hpp, cdr_deserialize.hpp).
// Whether real readers accept the files is mcap_check.mjs's question
// (mcap_recording_read_by_foxglove).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "viewplan/mcap/crc32.hpp"
#include "viewplan/mcap/reader.hpp"
#include "viewplan/mcap/writer.hpp"
#include "viewplan/transport/cdr_deserialize.hpp"
#include "viewplan/transport/cdr_serialize.hpp"
#include "viewplan/wire/geometry_msgs/msg/PoseStamped.hpp"
#include "viewplan/wire/sensor_msgs/msg/JointState.hpp"

namespace viewplan {
namespace {

std::uint64_t U64At(const std::string& bytes, std::size_t at) {
  std::uint64_t value = 0;
  std::memcpy(&value, bytes.data() + at, sizeof value);  // little-endian host and file
  return value;
}

TEST(Crc32, IsTheIeeeCrcOfTheCheckString) {
  const std::string check = "123456789";
  EXPECT_EQ(mcap::Crc32(check.data(), check.size()), 0xCBF43926u);
  // In two parts, continued.
  EXPECT_EQ(mcap::Crc32(check.data() + 4, 5, mcap::Crc32(check.data(), 4)), 0xCBF43926u);
}

// Eight bytes a step gives the byte-at-a-time CRC (the definition, here) of every length,
// alignment and split.
TEST(Crc32, EightBytesAStepIsTheByteAtATimeCrc) {
  const auto bitwise = [](const std::string& bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (const char c : bytes) {
      crc ^= static_cast<std::uint8_t>(c);
      for (int bit = 0; bit < 8; ++bit) crc = (crc & 1) ? 0xEDB88320u ^ (crc >> 1) : crc >> 1;
    }
    return ~crc;
  };
  std::mt19937 rng(38);
  std::string bytes(300, '\0');
  for (char& c : bytes) c = static_cast<char>(rng());
  for (std::size_t begin = 0; begin < 9; ++begin) {
    for (std::size_t length = 0; begin + length <= bytes.size(); length += 7) {
      const std::string part = bytes.substr(begin, length);
      ASSERT_EQ(mcap::Crc32(part.data(), part.size()), bitwise(part)) << begin << " " << length;
      const std::size_t split = length / 3;
      EXPECT_EQ(mcap::Crc32(part.data() + split, length - split, mcap::Crc32(part.data(), split)),
                bitwise(part));
    }
  }
}

TEST(McapWriter, FramesTheFileWithMagicAndAFooterThatFindsTheSummary) {
  const std::string path = (std::filesystem::temp_directory_path() / "mcap_writer_test.mcap");
  {
    mcap::Writer writer(path, {.chunk_size = 64});  // a chunk per message or two
    const auto schema = writer.AddSchema("std_msgs/msg/Empty", "ros2msg", "");
    const auto channel = writer.AddChannel(schema, "/a", "cdr", {{"k", "v"}});
    const std::uint8_t payload[] = {0, 1, 0, 0, 42};
    for (std::uint64_t t = 0; t < 5; ++t) writer.Write(channel, 100 + t, 100 + t, payload, 5);
    writer.Finish();
    EXPECT_EQ(writer.message_count(), 5u);
  }
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(path);
  const std::string magic("\x89MCAP0\r\n", 8);
  ASSERT_GT(bytes.size(), 16 + 29u);
  EXPECT_EQ(bytes.substr(0, 8), magic);
  EXPECT_EQ(bytes.substr(bytes.size() - 8), magic);
  // Footer: opcode 0x02, length 20, summary start, summary offset start, CRC.
  const std::size_t footer = bytes.size() - 8 - 29;
  ASSERT_EQ(bytes[footer], 0x02);
  EXPECT_EQ(U64At(bytes, footer + 1), 20u);
  const std::uint64_t summary = U64At(bytes, footer + 9);
  const std::uint64_t offsets = U64At(bytes, footer + 17);
  ASSERT_LT(summary, offsets);
  ASSERT_LT(offsets, footer);
  EXPECT_EQ(bytes[summary], 0x03);  // the summary starts with the schemas
  EXPECT_EQ(bytes[offsets], 0x0E);  // and its offsets with a Summary Offset
  // Just before the summary: Data End, whose CRC is that of everything before it.
  const std::size_t data_end = summary - 13;
  ASSERT_EQ(bytes[data_end], 0x0F);
  std::uint32_t data_crc = 0;
  std::memcpy(&data_crc, bytes.data() + data_end + 9, 4);
  EXPECT_EQ(data_crc, mcap::Crc32(bytes.data(), data_end));
  std::uint32_t summary_crc = 0;
  std::memcpy(&summary_crc, bytes.data() + footer + 25, 4);
  EXPECT_EQ(summary_crc, mcap::Crc32(bytes.data() + summary, footer + 25 - summary));
}

TEST(CdrSerialize, AlignsEachPrimitiveFromTheBodyAndCountsWhatCdrSizeCounts) {
  wire::geometry_msgs::msg::PoseStamped pose;
  pose.header.stamp.sec = 7;
  pose.header.frame_id = "world";  // 4 + 6 bytes: the doubles after it are padded to 8
  pose.pose.position.x = 1.5;
  const std::vector<std::uint8_t> bytes = transport::CdrSerialize(pose);
  ASSERT_EQ(bytes.size(), transport::CdrSize(pose));
  EXPECT_EQ((std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 4)),
            (std::vector<std::uint8_t>{0, 1, 0, 0}));
  // Body: sec (4) nanosec (4) length 6 (4) "world\0" (6), padding to 24, then x.
  EXPECT_EQ(bytes[4 + 8], 6);
  EXPECT_EQ(std::string(bytes.begin() + 4 + 12, bytes.begin() + 4 + 17), "world");
  double x = 0;
  std::memcpy(&x, bytes.data() + 4 + 24, sizeof x);
  EXPECT_EQ(x, 1.5);

  wire::sensor_msgs::msg::JointState joints;
  joints.name = {"wide_pan", "wide_tilt"};
  joints.position = {0.25, -0.5};
  EXPECT_EQ(transport::CdrSerialize(joints).size(), transport::CdrSize(joints));
}

TEST(McapReader, ReadsBackWhatTheWriterWroteInOrder) {
  const std::string path = (std::filesystem::temp_directory_path() / "mcap_reader_test.mcap");
  {
    mcap::Writer writer(path, {.chunk_size = 100});
    const auto schema = writer.AddSchema("pkg/msg/A", "ros2msg", "int32 a\n");
    const auto a = writer.AddChannel(schema, "/a", "cdr", {{"offered_qos_profiles", "x"}});
    const auto b = writer.AddChannel(schema, "/b", "cdr", {});
    for (std::uint8_t i = 0; i < 20; ++i) {
      const std::uint8_t payload[] = {0, 1, 0, 0, i};
      writer.Write(i % 2 ? b : a, 1000 + i, 1000 + i, payload, sizeof payload);
    }
    writer.Finish();
  }
  mcap::Reader reader(path);
  ASSERT_EQ(reader.channels().size(), 2u);
  EXPECT_EQ(reader.channels().at(0).topic, "/a");
  EXPECT_EQ(reader.channels().at(0).metadata.at("offered_qos_profiles"), "x");
  EXPECT_EQ(reader.schemas().at(1).data, "int32 a\n");
  std::vector<std::uint8_t> order;
  reader.ForEachMessage([&](const mcap::MessageView& message) {
    ASSERT_EQ(message.size, 5u);
    EXPECT_EQ(message.log_time, 1000u + message.data[4]);
    EXPECT_EQ(message.channel_id, message.data[4] % 2);
    EXPECT_EQ(message.sequence, message.data[4] / 2u);  // per channel
    order.push_back(message.data[4]);
  });
  std::filesystem::remove(path);
  ASSERT_EQ(order.size(), 20u);
  for (std::uint8_t i = 0; i < 20; ++i) EXPECT_EQ(order[i], i);
}

TEST(McapReader, RefusesAFileThatIsNotMcapNamingIt) {
  const std::string path = (std::filesystem::temp_directory_path() / "mcap_not_mcap.mcap");
  std::ofstream(path) << std::string(100, 'x');
  try {
    mcap::Reader reader(path);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
  std::filesystem::remove(path);
}

TEST(CdrDeserialize, ReadsBackWhatCdrSerializeWrote) {
  wire::sensor_msgs::msg::JointState joints;
  joints.header.stamp = {12, 345};
  joints.header.frame_id = "head";
  joints.name = {"wide_pan", "wide_tilt"};
  joints.position = {0.25, -0.5};
  joints.velocity = {1e-3};
  const std::vector<std::uint8_t> bytes = transport::CdrSerialize(joints);
  EXPECT_EQ(
      transport::CdrDeserialize<wire::sensor_msgs::msg::JointState>(bytes.data(), bytes.size()),
      joints);
  // A payload cut short is refused, not read past its end.
  EXPECT_THROW(
      transport::CdrDeserialize<wire::sensor_msgs::msg::JointState>(bytes.data(), bytes.size() - 3),
      std::invalid_argument);
  const std::vector<std::uint8_t> big_endian = {0x00, 0x00, 0x00, 0x00};
  EXPECT_THROW(transport::CdrDeserialize<wire::sensor_msgs::msg::JointState>(big_endian.data(),
                                                                             big_endian.size()),
               std::invalid_argument);
}

}  // namespace
}  // namespace viewplan
