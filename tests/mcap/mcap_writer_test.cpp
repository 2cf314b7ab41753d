// The MCAP writer's framing (mcap/), and the CDR bytes it is given (cdr_serialize.hpp).
// Whether real readers accept the files is mcap_check.mjs's question (ros2_mcap_recording).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "viewplan/mcap/crc32.hpp"
#include "viewplan/mcap/writer.hpp"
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

}  // namespace
}  // namespace viewplan
