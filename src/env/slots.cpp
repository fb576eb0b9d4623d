#include "env/slots.h"

#include <algorithm>

namespace mtc::env {

RvSlots::RvSlots(int32_t slots, int32_t capacity)
    : queue_(static_cast<size_t>(capacity), -1),
      in_queue_(static_cast<size_t>(capacity), 0),
      serial_(static_cast<size_t>(capacity), -1),
      slot_vehicle_(static_cast<size_t>(slots), -1),
      controlled_(static_cast<size_t>(capacity), 0) {}

void RvSlots::reset() {
  queue_len_ = 0;
  std::fill(in_queue_.begin(), in_queue_.end(), 0);
  std::fill(slot_vehicle_.begin(), slot_vehicle_.end(), -1);
  std::fill(controlled_.begin(), controlled_.end(), 0);
}

void RvSlots::update(const sim::State& s) {
  // Drop RVs that left (or whose id now belongs to another vehicle), keeping the order.
  int32_t n = 0;
  for (int32_t k = 0; k < queue_len_; ++k) {
    const int32_t id = queue_[k];
    const bool present = s.active[id] && s.is_rv[id] && s.serial[id] == serial_[id];
    if (present) {
      queue_[n++] = id;
    } else {
      in_queue_[id] = 0;
    }
  }
  queue_len_ = n;
  // Append newly seen RVs in id order.
  for (int32_t id = 0; id < s.capacity(); ++id) {
    if (s.active[id] && s.is_rv[id] && !in_queue_[id]) {
      in_queue_[id] = 1;
      serial_[id] = s.serial[id];
      queue_[queue_len_++] = id;
    }
  }
  for (int32_t k = 0; k < num_slots(); ++k) {
    const int32_t old = slot_vehicle_[k];
    if (old >= 0) controlled_[old] = 0;
  }
  for (int32_t k = 0; k < num_slots(); ++k) {
    slot_vehicle_[k] = k < queue_len_ ? queue_[k] : -1;
    if (slot_vehicle_[k] >= 0) controlled_[slot_vehicle_[k]] = 1;
  }
}

}  // namespace mtc::env
