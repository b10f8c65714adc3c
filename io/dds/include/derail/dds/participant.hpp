#pragma once
// A domain participant in an open Domain: the parent of topics, readers and writers.
#include <cstdint>

#include "derail/dds/dds_status.hpp"
#include "derail/dds/detail/unique_entity.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/naming.hpp"

namespace derail::dds {

// Move-only; the participant is deleted with it.
class Participant {
 public:
  // The domain must be open: a participant on a domain id without one would make Cyclone create
  // a default (environment-configured) domain. Its topics, readers and writers use `naming`.
  DdsStatus open(const Domain& domain, Naming naming = Naming::native);
  void close();

  bool is_open() const { return handle_.held(); }
  std::int32_t handle() const { return handle_.get(); }  // dds_entity_t
  Naming naming() const { return naming_; }

 private:
  detail::UniqueEntity handle_;
  Naming naming_ = Naming::native;
};

}  // namespace derail::dds
