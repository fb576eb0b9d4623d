// TensorBoard event files: CRC32C check value, framing read back, protobuf fields decoded.
#include "io/tfrecord.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>

namespace mtc {
namespace {

TEST(TfRecord, Crc32cCheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(io::crc32c(reinterpret_cast<const uint8_t*>(s), 9), 0xE3069283u);  // the standard check
  EXPECT_EQ(io::crc32c(nullptr, 0), 0u);
  // RFC 3720 (iSCSI) test vector: 32 bytes of zeros.
  uint8_t zeros[32] = {0};
  EXPECT_EQ(io::crc32c(zeros, 32), 0x8A9136AAu);
}

// A minimal protobuf reader for the test: (field, wire type, value or bytes).
struct Field {
  uint32_t number = 0, wire = 0;
  uint64_t varint = 0;
  std::vector<uint8_t> bytes;
};
std::vector<Field> parse(const std::vector<uint8_t>& b) {
  std::vector<Field> out;
  size_t p = 0;
  auto read_varint = [&]() {
    uint64_t v = 0;
    for (int shift = 0;; shift += 7) {
      const uint8_t c = b.at(p++);
      v |= uint64_t{c & 0x7Fu} << shift;
      if (!(c & 0x80)) break;
    }
    return v;
  };
  while (p < b.size()) {
    const uint64_t k = read_varint();
    Field f;
    f.number = static_cast<uint32_t>(k >> 3);
    f.wire = static_cast<uint32_t>(k & 7);
    if (f.wire == 0) f.varint = read_varint();
    if (f.wire == 1) f.bytes.assign(b.begin() + p, b.begin() + p + 8), p += 8;
    if (f.wire == 5) f.bytes.assign(b.begin() + p, b.begin() + p + 4), p += 4;
    if (f.wire == 2) {
      const uint64_t n = read_varint();
      f.bytes.assign(b.begin() + p, b.begin() + p + n);
      p += n;
    }
    out.push_back(f);
  }
  return out;
}

TEST(TfRecord, EventFileRoundTrip) {
  const auto dir = std::filesystem::temp_directory_path() / "mtc_tb_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::string path;
  {
    io::EventWriter w(dir.string(), 1700000000.5);
    w.add_scalars(7, 1700000001.0, {{"episode_reward_mean", 1.25f}, {"kl", 0.02f}});
    w.flush();
    path = w.path();
  }
  EXPECT_NE(path.find("events.out.tfevents.1700000000"), std::string::npos);
  const auto records = io::read_tfrecords(path);
  ASSERT_EQ(records.size(), 2u);
  // First event: wall_time and file_version "brain.Event:2".
  const auto first = parse(records[0]);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[1].number, 3u);
  EXPECT_EQ(std::string(first[1].bytes.begin(), first[1].bytes.end()), "brain.Event:2");
  // Second: step 7 and a summary with the two tagged scalars.
  const auto ev = parse(records[1]);
  ASSERT_EQ(ev.size(), 3u);
  double wall;
  std::memcpy(&wall, ev[0].bytes.data(), 8);
  EXPECT_EQ(wall, 1700000001.0);
  EXPECT_EQ(ev[1].number, 2u);
  EXPECT_EQ(ev[1].varint, 7u);
  EXPECT_EQ(ev[2].number, 5u);
  const auto values = parse(ev[2].bytes);
  ASSERT_EQ(values.size(), 2u);
  const auto v0 = parse(values[0].bytes);
  EXPECT_EQ(std::string(v0[0].bytes.begin(), v0[0].bytes.end()), "episode_reward_mean");
  float x;
  std::memcpy(&x, v0[1].bytes.data(), 4);
  EXPECT_EQ(x, 1.25f);
  // A flipped byte is caught by the CRCs.
  {
    std::FILE* f = std::fopen(path.c_str(), "r+b");
    std::fseek(f, 20, SEEK_SET);
    std::fputc(0x55, f);
    std::fclose(f);
  }
  EXPECT_THROW(io::read_tfrecords(path), std::runtime_error);
}

}  // namespace
}  // namespace mtc
