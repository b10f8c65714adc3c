#pragma once
// Typed DDS writer of one derail topic, with explicit QoS and status counters. Runs on the DDS
// I/O thread (write may allocate inside Cyclone); take samples from the 200 Hz thread through
// an SpscRing.
#include "derail/dds/detail/writer_entity.hpp"

namespace derail::dds {

template <class T>
class Writer : public detail::TypedEntity<T, detail::WriterEntity> {
 public:
  DdsStatus write(const T& sample) {
    if (this->entity_.naming() == Naming::ros2) {
      const auto ros2 = to_ros2(sample);
      return this->entity_.write(&ros2);
    }
    return this->entity_.write(&sample);
  }
};

}  // namespace derail::dds
