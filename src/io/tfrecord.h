#pragma once
// TensorBoard event files without TensorFlow: TFRecord framing (length, masked CRC32C of
// the length, payload, masked CRC32C of the payload) around hand-encoded Event protobufs
// holding scalar summaries. TensorBoard reads `events.out.tfevents.*` files in a run folder.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace mtc::io {

// CRC-32C (Castagnoli), as TFRecord uses it.
uint32_t crc32c(const uint8_t* data, size_t n);
// TFRecord's masked CRC: rotate right by 15 and add 0xa282ead8.
uint32_t masked_crc32c(const uint8_t* data, size_t n);

// Protobuf bytes of an Event{wall_time, step, summary{value{tag, simple_value}...}}.
std::vector<uint8_t> encode_scalar_event(double wall_time_s, int64_t step,
                                         const std::vector<std::pair<std::string, float>>& scalars);
// Protobuf bytes of the first Event of a file: {wall_time, file_version: "brain.Event:2"}.
std::vector<uint8_t> encode_file_version_event(double wall_time_s);

class EventWriter {
 public:
  // Creates <dir>/events.out.tfevents.<unix seconds>.<host> and writes the version event.
  // Throws std::runtime_error naming the path if it cannot.
  EventWriter(const std::string& dir, double wall_time_s, const std::string& host = "mtc");
  ~EventWriter();
  EventWriter(const EventWriter&) = delete;
  EventWriter& operator=(const EventWriter&) = delete;

  void add_scalars(int64_t step, double wall_time_s,
                   const std::vector<std::pair<std::string, float>>& scalars);
  void flush();
  const std::string& path() const { return path_; }

 private:
  void write_record(const std::vector<uint8_t>& payload);
  std::FILE* f_ = nullptr;
  std::string path_;
};

// Reads back every record payload of a TFRecord file, checking both CRCs (for tests and
// tools); throws std::runtime_error on a corrupt or truncated file.
std::vector<std::vector<uint8_t>> read_tfrecords(const std::string& path);

}  // namespace mtc::io
