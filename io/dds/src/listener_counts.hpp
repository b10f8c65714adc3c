#pragma once
// What the reader's and the writer's listeners share: Cyclone's listener threads store status
// counts in atomics that the owning (I/O) thread reads. Relaxed is enough: each counter is
// independent, and no data is published through them.
#include <dds/dds.h>

#include <atomic>

namespace derail::dds::detail {

inline constexpr auto kRelaxed = std::memory_order_relaxed;

template <class Member>
struct ClassOf;
template <class Class, class Value>
struct ClassOf<Value Class::*> {
  using type = Class;
};

// Listener callbacks that store a status's total_count (or current_count) in one counter of the
// listener's counters; Status is deduced from the dds_lset_* function they are given to.
template <auto Counter, class Status>
void store_total(dds_entity_t, const Status status, void* arg) {
  (static_cast<typename ClassOf<decltype(Counter)>::type*>(arg)->*Counter).store(status.total_count, kRelaxed);
}
template <auto Counter, class Status>
void store_current(dds_entity_t, const Status status, void* arg) {
  (static_cast<typename ClassOf<decltype(Counter)>::type*>(arg)->*Counter).store(status.current_count, kRelaxed);
}

}  // namespace derail::dds::detail
