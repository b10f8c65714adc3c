#pragma once
// Result of every DDS operation in derail::dds: returned, counted, never thrown.
#include <cstdint>
#include <string_view>

namespace derail::dds {

enum class DdsStatus : std::uint8_t {
  ok,
  config_file_unreadable,  // --dds-config FILE cannot be opened or read
  config_file_empty,       // empty file: Cyclone would silently fall back to its defaults
  domain_create_failed,    // dds_create_domain refused the XML, or its first participant was
                           // refused (with DDS Security: identity, governance or permissions)
  domain_already_exists,   // this process already created a domain with that id
  participant_create_failed,
  topic_create_failed,
  reader_create_failed,
  writer_create_failed,
  not_open,  // the entity was never opened, or its open failed
  write_failed,
  take_failed,
  security_file_refused,  // a DDS Security file failed its checks (path, type, size, mode)
};

std::string_view to_string(DdsStatus status);

}  // namespace derail::dds
