#pragma once
// Typed DDS reader of one derail topic, with explicit QoS and status counters. Runs on the DDS
// I/O thread (take may allocate inside Cyclone); hand samples on through an SpscRing.
#include <cstddef>
#include <span>

#include "derail/dds/detail/reader_entity.hpp"
#include "derail/ring/spsc_ring.hpp"

namespace derail::dds {

template <class T>
class Reader : public detail::TypedEntity<T, detail::ReaderEntity> {
 public:
  // Non-blocking: whatever has arrived, oldest first, up to out.size().
  TakeResult take(std::span<T> out) {
    if (this->entity_.naming() == Naming::ros2) return take_ros2(out);
    return this->entity_.take(out.data(), sizeof(T), out.size());
  }

  // Non-blocking: moves arrived samples into `ring` while it has room (I/O thread = producer).
  template <std::size_t N>
  TakeResult take_into(ring::SpscRing<T, N>& ring) {
    T batch[kRingBatch];
    TakeResult total;
    for (;;) {
      const std::size_t room = N - ring.size();
      if (room == 0) break;
      const TakeResult got = take(std::span<T>(batch, room < kRingBatch ? room : kRingBatch));
      for (std::size_t i = 0; i < got.count; ++i) ring.try_push(batch[i]);
      total.count += got.count;
      total.status = got.status;
      if (got.status != DdsStatus::ok || got.count == 0) break;
    }
    return total;
  }

  InputState input_state() const { return this->entity_.input_state(); }

 private:
  static constexpr std::size_t kRingBatch = 16;

  // Takes ROS 2 samples in batches and converts them into `out`.
  TakeResult take_ros2(std::span<T> out) {
    typename Ros2Of<T>::Type batch[kRingBatch];
    TakeResult total;
    while (total.count < out.size()) {
      const std::size_t room = out.size() - total.count;
      const TakeResult got = this->entity_.take(batch, sizeof batch[0], room < kRingBatch ? room : kRingBatch);
      for (std::size_t i = 0; i < got.count; ++i) out[total.count + i] = from_ros2<T>(batch[i]);
      total.count += got.count;
      total.status = got.status;
      if (got.status != DdsStatus::ok || got.count == 0) break;
    }
    return total;
  }
};

}  // namespace derail::dds
