#pragma once
// The owners of Cyclone entity handles (dds_entity_t, > 0 when held) that Domain, Participant and
// the topic entities are made of, so that those declare no copy, move or destructor of their own.
// Not for direct use.
#include <atomic>
#include <cstdint>
#include <utility>

namespace derail::dds::detail {

// Owns one entity: deleted when reset or dropped (with its children: a domain takes its
// participants, a participant its topics, readers and writers), moved with its owner, never
// copied. Deleting an entity already deleted with its parent only returns an error code.
class UniqueEntity {
 public:
  UniqueEntity() = default;
  ~UniqueEntity() { reset(); }
  UniqueEntity(const UniqueEntity&) = delete;
  UniqueEntity& operator=(const UniqueEntity&) = delete;
  UniqueEntity(UniqueEntity&& other) noexcept : handle_(other.release()) {}
  UniqueEntity& operator=(UniqueEntity&& other) noexcept {
    reset(other.release());
    return *this;
  }

  // Deletes the entity held (dds_delete), then holds `handle`.
  void reset(std::int32_t handle = 0) noexcept;
  std::int32_t release() noexcept { return std::exchange(handle_, 0); }
  std::int32_t get() const { return handle_; }
  bool held() const { return handle_ > 0; }

 private:
  std::int32_t handle_ = 0;
};

// An entity handle, not owned, that any one thread may take once (the domain's probe
// participant): moved with its owner, which is left with 0.
class HandleToTake {
 public:
  HandleToTake() = default;
  HandleToTake(HandleToTake&& other) noexcept : handle_(other.take()) {}
  HandleToTake& operator=(HandleToTake&& other) noexcept {
    handle_.store(other.take());
    return *this;
  }

  void put(std::int32_t handle) { handle_.store(handle); }
  std::int32_t take() { return handle_.exchange(0); }

 private:
  std::atomic<std::int32_t> handle_{0};
};

}  // namespace derail::dds::detail
