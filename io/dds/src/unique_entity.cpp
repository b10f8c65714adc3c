#include "derail/dds/detail/unique_entity.hpp"

#include <dds/dds.h>

namespace derail::dds::detail {

void UniqueEntity::reset(std::int32_t handle) noexcept {
  if (handle_ > 0) dds_delete(handle_);
  handle_ = handle;
}

}  // namespace derail::dds::detail
