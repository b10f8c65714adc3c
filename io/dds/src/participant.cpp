#include "derail/dds/participant.hpp"

#include <dds/dds.h>

namespace derail::dds {

DdsStatus Participant::open(const Domain& domain, Naming naming) {
  close();
  naming_ = naming;
  if (!domain.is_open()) return DdsStatus::not_open;
  // The domain's probe participant (created the same way) if nobody has taken it yet.
  if (const std::int32_t adopted = domain.adopt_first_participant(); adopted > 0) {
    handle_.reset(adopted);
    return DdsStatus::ok;
  }
  const dds_entity_t handle = dds_create_participant(domain.domain_id(), nullptr, nullptr);
  if (handle <= 0) return DdsStatus::participant_create_failed;
  handle_.reset(handle);
  return DdsStatus::ok;
}

// Deleting an already deleted entity (its Domain closed first) only returns an error code.
void Participant::close() { handle_.reset(); }

}  // namespace derail::dds
