#pragma once
// The loopback-only domain XML with an optional extra section (the <Security> block). Internal
// to derail_dds: loopback_domain_config_xml and secured_loopback_domain_config_xml both use it.
#include <cstdint>
#include <string>
#include <string_view>

namespace derail::dds::detail {

std::string loopback_xml(std::uint32_t domain_id, std::string_view discovery_tag, std::string_view extra_section);

}  // namespace derail::dds::detail
