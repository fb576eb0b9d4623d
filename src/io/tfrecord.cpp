#include "io/tfrecord.h"

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace mtc::io {
namespace {

constexpr std::array<uint32_t, 256> make_crc_table() {
  std::array<uint32_t, 256> t{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k)
      c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;  // reflected 0x1EDC6F41
    t[i] = c;
  }
  return t;
}
constexpr std::array<uint32_t, 256> kCrcTable = make_crc_table();

// Protobuf wire format: varints, keys (field << 3 | wire type), length-delimited fields.
void varint(std::vector<uint8_t>& out, uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<uint8_t>(v | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<uint8_t>(v));
}
void key(std::vector<uint8_t>& out, uint32_t field, uint32_t wire) {
  varint(out, (field << 3) | wire);
}
void fixed64(std::vector<uint8_t>& out, double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, 8);
  for (int k = 0; k < 8; ++k) out.push_back(static_cast<uint8_t>(bits >> (8 * k)));
}
void fixed32(std::vector<uint8_t>& out, float v) {
  uint32_t bits;
  std::memcpy(&bits, &v, 4);
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<uint8_t>(bits >> (8 * k)));
}
void bytes_field(std::vector<uint8_t>& out, uint32_t field, const uint8_t* p, size_t n) {
  key(out, field, 2);
  varint(out, n);
  out.insert(out.end(), p, p + n);
}

void put_le(std::vector<uint8_t>& out, uint64_t v, int bytes) {
  for (int k = 0; k < bytes; ++k) out.push_back(static_cast<uint8_t>(v >> (8 * k)));
}

}  // namespace

uint32_t crc32c(const uint8_t* data, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t k = 0; k < n; ++k) c = kCrcTable[(c ^ data[k]) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

uint32_t masked_crc32c(const uint8_t* data, size_t n) {
  const uint32_t c = crc32c(data, n);
  return ((c >> 15) | (c << 17)) + 0xa282ead8u;
}

std::vector<uint8_t> encode_scalar_event(
    double wall_time_s, int64_t step, const std::vector<std::pair<std::string, float>>& scalars) {
  // Event: wall_time = 1 (double), step = 2 (int64), summary = 5 (Summary).
  // Summary: value = 1 (repeated Value). Value: tag = 1 (string), simple_value = 2 (float).
  std::vector<uint8_t> summary;
  for (const auto& [tag, v] : scalars) {
    std::vector<uint8_t> value;
    bytes_field(value, 1, reinterpret_cast<const uint8_t*>(tag.data()), tag.size());
    key(value, 2, 5);
    fixed32(value, v);
    bytes_field(summary, 1, value.data(), value.size());
  }
  std::vector<uint8_t> event;
  key(event, 1, 1);
  fixed64(event, wall_time_s);
  key(event, 2, 0);
  varint(event, static_cast<uint64_t>(step));
  bytes_field(event, 5, summary.data(), summary.size());
  return event;
}

std::vector<uint8_t> encode_file_version_event(double wall_time_s) {
  static const char kVersion[] = "brain.Event:2";
  std::vector<uint8_t> event;
  key(event, 1, 1);
  fixed64(event, wall_time_s);
  bytes_field(event, 3, reinterpret_cast<const uint8_t*>(kVersion), sizeof kVersion - 1);
  return event;
}

EventWriter::EventWriter(const std::string& dir, double wall_time_s, const std::string& host) {
  path_ = (std::filesystem::path(dir) /
           fmt::format("events.out.tfevents.{}.{}", static_cast<int64_t>(wall_time_s), host))
              .string();
  f_ = std::fopen(path_.c_str(), "wb");
  if (!f_) throw std::runtime_error("cannot create TensorBoard event file '" + path_ + "'");
  write_record(encode_file_version_event(wall_time_s));
  flush();
}

EventWriter::~EventWriter() {
  if (f_) std::fclose(f_);
}

void EventWriter::write_record(const std::vector<uint8_t>& payload) {
  std::vector<uint8_t> rec;
  put_le(rec, payload.size(), 8);
  put_le(rec, masked_crc32c(rec.data(), 8), 4);
  rec.insert(rec.end(), payload.begin(), payload.end());
  put_le(rec, masked_crc32c(payload.data(), payload.size()), 4);
  if (std::fwrite(rec.data(), 1, rec.size(), f_) != rec.size()) {
    throw std::runtime_error("cannot write TensorBoard event file '" + path_ +
                             "': " + std::strerror(errno));
  }
}

void EventWriter::add_scalars(int64_t step, double wall_time_s,
                              const std::vector<std::pair<std::string, float>>& scalars) {
  write_record(encode_scalar_event(wall_time_s, step, scalars));
}

void EventWriter::flush() {
  if (std::fflush(f_) != 0) {
    throw std::runtime_error("cannot write TensorBoard event file '" + path_ +
                             "': " + std::strerror(errno));
  }
}

std::vector<std::vector<uint8_t>> read_tfrecords(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::vector<uint8_t> all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::vector<uint8_t>> out;
  size_t p = 0;
  auto le = [&](size_t at, int bytes) {
    uint64_t v = 0;
    for (int k = 0; k < bytes; ++k) v |= uint64_t{all[at + k]} << (8 * k);
    return v;
  };
  while (p < all.size()) {
    if (p + 12 > all.size()) throw std::runtime_error(path + ": truncated record header");
    const uint64_t n = le(p, 8);
    if (static_cast<uint32_t>(le(p + 8, 4)) != masked_crc32c(all.data() + p, 8)) {
      throw std::runtime_error(path + ": bad length CRC");
    }
    if (p + 12 + n + 4 > all.size()) throw std::runtime_error(path + ": truncated record");
    const uint8_t* data = all.data() + p + 12;
    if (static_cast<uint32_t>(le(p + 12 + n, 4)) != masked_crc32c(data, n)) {
      throw std::runtime_error(path + ": bad data CRC");
    }
    out.emplace_back(data, data + n);
    p += 12 + n + 4;
  }
  return out;
}

}  // namespace mtc::io
