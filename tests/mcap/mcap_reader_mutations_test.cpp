// The MCAP reader on damaged files: every mutation of a well-formed file (bytes overwritten,
// inserted, removed, the file cut) is read through or refused with std::runtime_error
// naming the file, never another exception, a crash or a hang (issue 41; the ASan build
// runs it too). tests/robustness/hostile_mcap.py has the hand-made cases with their
// messages.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>

#include "viewplan/mcap/reader.hpp"
#include "viewplan/mcap/writer.hpp"

namespace viewplan {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A file as the recorder writes them: two channels, chunks of a few messages, a summary.
std::string WellFormed(const std::string& path) {
  {
    mcap::Writer writer(path, {.chunk_size = 120});
    const auto schema = writer.AddSchema("pkg/msg/A", "ros2msg", "int32 a\n");
    const auto a = writer.AddChannel(schema, "/a", "cdr", {{"offered_qos_profiles", "x"}});
    const auto b = writer.AddChannel(schema, "/b", "cdr", {});
    for (std::uint8_t i = 0; i < 30; ++i) {
      const std::uint8_t payload[] = {0, 1, 0, 0, i};
      writer.Write(i % 2 ? b : a, 1000 + i, 1000 + i, payload, sizeof payload);
    }
    writer.Finish();
  }
  return Slurp(path);
}

/// One random damage: a few bytes overwritten (often a length field's), bytes inserted or
/// removed, or the file cut.
std::string Damaged(std::string bytes, std::mt19937_64& rng) {
  const auto at = [&](std::size_t size) {
    return std::uniform_int_distribution<std::size_t>(0, size - 1)(rng);
  };
  const std::size_t where = at(bytes.size());
  switch (at(4)) {
    case 0:
      for (std::size_t i = 0, n = 1 + at(8); i < n && where + i < bytes.size(); ++i) {
        bytes[where + i] = static_cast<char>(rng());
      }
      break;
    case 1:
      bytes.insert(where, std::string(1 + at(16), static_cast<char>(rng())));
      break;
    case 2:
      bytes.erase(where, 1 + at(16));
      break;
    default:
      bytes.resize(where);
  }
  return bytes;
}

TEST(McapReaderMutations, EveryDamagedFileIsReadOrRefusedNamingIt) {
  const std::string good = (fs::temp_directory_path() / "mcap_mutations_good.mcap").string();
  const std::string path = (fs::temp_directory_path() / "mcap_mutations.mcap").string();
  const std::string bytes = WellFormed(good);
  std::mt19937_64 rng(41);
  int refused = 0, read = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int trial = 0; trial < 20000; ++trial) {
    const std::string damaged = Damaged(bytes, rng);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << damaged;
    try {
      mcap::Reader reader(path);
      std::size_t messages = 0;
      reader.ForEachMessage([&](const mcap::MessageView& message) {
        ++messages;
        ASSERT_LE(message.size, damaged.size());
      });
      ++read;
    } catch (const std::runtime_error& error) {
      ++refused;
      ASSERT_NE(std::string(error.what()).find(path), std::string::npos)
          << "trial " << trial << ": " << error.what();
    }
  }
  fs::remove(good);
  fs::remove(path);
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%d damaged files refused, %d read through\n", refused, read);
  EXPECT_GT(refused, 1000) << "the damage seldom breaks the file: the test tests little";
  EXPECT_GT(read, 0);
  EXPECT_LT(took, 30.0) << "20 000 small files, each read at once";
}

}  // namespace
}  // namespace viewplan
