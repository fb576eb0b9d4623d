// libFuzzer target: checkpoint.pt / best.pt as `mtc train --resume` and `mtc eval` read them
// before libtorch sees a byte (rl/checkpoint_file.h: magic line, JSON header, checksum line,
// then the header checked against the run). libtorch's archive parser itself is not fuzzed
// here: it is a g++-built system library without coverage, and only a payload whose checksum
// matches (or a pre-format-2 file) ever reaches it.
//
// Each input is decoded twice: as it is (so a random flip must fail the checksum), and
// "resealed" with the checksum a writer would have computed, so the fuzzer explores the JSON
// header and the run checks instead of stopping at the checksum. What must hold:
//  - decoding succeeds or throws std::runtime_error: one line that names the file;
//  - a decoded header re-encodes (what a resume writes) to a file that decodes to the same
//    header and payload;
//  - a header belongs to its own run (checkpoint_mismatch(h, h) is ""), and comparing it with
//    another run gives one line naming the file, never an exception.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "env/config.h"
#include "rl/checkpoint_file.h"
#include "rl/train_config.h"

namespace {

using mtc::rl::CheckpointFile;
using mtc::rl::CheckpointHeader;

constexpr const char* kPath = "run/checkpoint.pt";  // stands for the file in messages
constexpr const char* kMagic = "mtc-checkpoint 2\n";

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "checkpoint_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

void check_message(const std::string& msg) {
  if (msg.empty() || msg.find('\n') != std::string::npos) fail("refusal is not one line", msg);
  if (msg.find(kPath) == std::string::npos) fail("refusal does not name the file", msg);
}

// The input with its checksum line replaced by the right one (or inserted when missing):
// magic + header line, then the payload as the rest.
std::string resealed(const std::string& bytes) {
  const size_t magic = std::string(kMagic).size();
  if (bytes.rfind(kMagic, 0) != 0) return "";
  const size_t head_end = bytes.find('\n', magic);
  if (head_end == std::string::npos) return "";
  std::string payload = bytes.substr(head_end + 1);
  if (payload.rfind("fnv1a64 ", 0) == 0) {
    const size_t nl = payload.find('\n');
    payload = nl == std::string::npos ? "" : payload.substr(nl + 1);
  }
  const std::string head = bytes.substr(0, head_end + 1);
  return head + "fnv1a64 " + mtc::rl::fnv1a64_hex(head + payload) + "\n" + payload;
}

bool same_number(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

bool same_header(const CheckpointHeader& a, const CheckpointHeader& b) {
  return a.env == b.env && a.observation == b.observation && a.model == b.model &&
         a.shape == b.shape && a.shape_digest == b.shape_digest && a.config == b.config &&
         a.iteration == b.iteration && a.env_steps == b.env_steps &&
         same_number(a.wall_s, b.wall_s) && same_number(a.best_eval, b.best_eval) &&
         a.best_iteration == b.best_iteration && a.weights_digest == b.weights_digest;
}

// Another run's identity: the ring's default run config.
const CheckpointHeader& other_run() {
  static const CheckpointHeader h = [] {
    mtc::rl::RunConfig r;
    r.env = mtc::env::default_config("ring");
    CheckpointHeader o;
    o.env = "ring", o.observation = r.env.observation, o.model = "cnn";
    o.config = mtc::rl::to_yaml(r);
    return o;
  }();
  return h;
}

void check_run_comparison(CheckpointHeader h) {
  try {
    const std::string self = mtc::rl::checkpoint_mismatch(h, h, kPath);
    if (!self.empty()) fail("a header does not belong to its own run", self);
    // Same identity as the other run, so the comparison reaches the configs.
    h.env = other_run().env, h.observation = other_run().observation;
    h.model = other_run().model, h.shape_digest = other_run().shape_digest;
    const std::string why = mtc::rl::checkpoint_mismatch(h, other_run(), kPath);
    if (!why.empty()) check_message(why);
  } catch (const std::exception& e) {
    fail("checkpoint_mismatch threw", e.what());
  }
}

void decode_and_check(const std::string& bytes) {
  CheckpointFile f;
  try {
    f = mtc::rl::decode_checkpoint(bytes, kPath);
  } catch (const std::runtime_error& e) {
    check_message(e.what());
    return;
  }
  if (f.legacy) return;  // a bare libtorch archive: nothing to check before libtorch
  const std::string again = mtc::rl::encode_checkpoint(f.header, f.payload);
  try {
    const CheckpointFile g = mtc::rl::decode_checkpoint(again, kPath);
    if (g.legacy || g.payload != f.payload || !same_header(g.header, f.header)) {
      fail("a decoded checkpoint re-encodes to another one", again);
    }
  } catch (const std::runtime_error& e) {
    fail("a decoded checkpoint re-encodes to a file that does not decode", e.what());
  }
  check_run_comparison(f.header);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  decode_and_check(bytes);
  const std::string sealed = resealed(bytes);
  if (!sealed.empty() && sealed != bytes) decode_and_check(sealed);
  return 0;
}
