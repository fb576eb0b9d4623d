#pragma once
// The processes of one distributed training job, on torch.distributed's c10d: a Gloo
// process group over TCP, rendezvous through a TCPStore (several hosts: MASTER_ADDR and
// MASTER_PORT, rank 0 serves it) or a FileStore (one host, or a shared file system).
//
// Only the collectives the trainer needs, on byte buffers of the same size on every rank:
// all-gather (the rollout slices, the summed gradient chunks), all-to-all (the gradient
// shards' chunks, rl/shard_reduce.h) and broadcast from rank 0 (the config and the start
// state). No all-reduce: Gloo's reduction order depends on the ring and the chunking, and
// floating-point sums depend on the order.
//
// Faults: every collective waits at most `timeout_s`. Before each collective a rank records
// its collective count in the store; when one fails (a peer died: Gloo sees the connection
// close at once; a peer hung: the timeout), the error names the ranks that had not reached
// it, or rank 0 when the TCPStore it serves is gone.
#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace mtc::rl {

struct DistSpec {
  int rank = 0, world = 1;
  std::string master_addr;  // TCPStore at master_addr:master_port when not empty
  int master_port = 0;
  std::string store_file;  // else a FileStore here
  double timeout_s = 300;  // start-up and every collective
  // The network interface Gloo binds (GLOO_SOCKET_IFNAME, as torch.distributed reads it);
  // empty: the loopback address when the master is local, else the host name's address.
  std::string interface;
};

// A job started by a launcher: RANK / WORLD_SIZE (torchrun, mpirun wrappers, mtc's own
// --nproc) or SLURM_PROCID / SLURM_NTASKS, with MASTER_ADDR / MASTER_PORT or
// MTC_STORE_FILE. nullopt when there is no job (WORLD_SIZE unset, or one task). Throws
// std::invalid_argument naming the variable when one is malformed or missing.
std::optional<DistSpec> dist_spec_from_environment(double timeout_s);

class ProcessGroup {
 public:
  // Rendezvous; throws one line (port in use, master unreachable, a rank missing) within
  // spec.timeout_s.
  explicit ProcessGroup(const DistSpec& spec);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const { return spec_.rank; }
  int world() const { return spec_.world; }

  // Every rank passes `bytes` bytes; out receives world x bytes, rank r's at r x bytes.
  // `what` names the exchange in errors.
  void allgather(const void* in, size_t bytes, void* out, const char* what);
  // in: world blocks of `bytes` (block q goes to rank q); out: world blocks (block r came
  // from rank r).
  void alltoall(const void* in, size_t bytes, void* out, const char* what);
  // Strings of any length (two collectives: the lengths, then the padded bytes).
  std::vector<std::string> allgather_strings(const std::string& mine, const char* what);
  // Rank 0's string on every rank (`mine` is ignored elsewhere).
  std::string broadcast(const std::string& mine, const char* what);

  // The rendezvous store, for coordination beside the collectives (rl/work_queue.h). Safe
  // from several threads. Failures throw one line naming the store.
  int64_t store_add(const std::string& key, int64_t delta);
  void store_set(const std::string& key, const std::string& value);
  std::optional<std::string> store_get(const std::string& key);  // nullopt: not set (yet)
  double timeout_s() const { return spec_.timeout_s; }

  // Bytes this rank sent into and received from collectives so far (the benchmark's
  // message sizes; the wire traffic of a ring all-gather is (world - 1) / world of `in`).
  uint64_t bytes_in() const { return bytes_in_; }
  uint64_t bytes_out() const { return bytes_out_; }

 private:
  // Marks this rank as at collective number ++seq_, then runs it; errors become one line.
  void run(const char* what, const std::function<void()>& collective);
  [[noreturn]] void fail(const char* what, const std::string& cause);

  [[noreturn]] void store_failed(const std::exception& e);

  struct Impl;  // c10d's store and Gloo group (their headers stay in process_group.cpp)
  DistSpec spec_;
  std::unique_ptr<Impl> impl_;
  uint64_t seq_ = 0, bytes_in_ = 0, bytes_out_ = 0;
  std::mutex store_mutex_;  // c10d's store clients are not for concurrent calls
};

}  // namespace mtc::rl
