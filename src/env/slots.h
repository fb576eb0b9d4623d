#pragma once
// RV slots: the controlled RVs, first come first served. Every RV present joins a FIFO
// queue when first seen (new RVs of one step in id order); the first K of the queue are the
// slots, so when an RV leaves, the ones behind it move up (the reference's rl_veh list). An
// RV beyond K drives and looks like an HV.
#include <cstdint>
#include <vector>

#include "sim/state.h"

namespace mtc::env {

class RvSlots {
 public:
  RvSlots(int32_t slots, int32_t capacity);
  void reset();
  // Re-reads which RVs are present after a step (or the warm-up).
  void update(const sim::State& s);
  int32_t num_slots() const { return static_cast<int32_t>(slot_vehicle_.size()); }
  int32_t vehicle(int32_t slot) const { return slot_vehicle_[slot]; }  // -1: empty
  // (capacity) 1 for vehicles in a slot: they are drawn as RVs and take actions.
  const uint8_t* controlled() const { return controlled_.data(); }
  int32_t queued() const { return queue_len_; }

 private:
  std::vector<int32_t> queue_;  // (capacity) RV ids in order of arrival, first queue_len_ valid
  int32_t queue_len_ = 0;
  std::vector<uint8_t> in_queue_;  // (capacity)
  std::vector<int32_t> serial_;    // (capacity) serial when queued: detects a reused id
  std::vector<int32_t> slot_vehicle_;
  std::vector<uint8_t> controlled_;
};

}  // namespace mtc::env
