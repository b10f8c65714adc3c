// The loopback-only Cyclone DDS configuration and reading a deployment configuration file.
#include "derail/dds/domain_config.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "derail/files/file_checks.hpp"
#include "loopback_xml.hpp"

namespace derail::dds {

namespace detail {

std::string loopback_xml(std::uint32_t domain_id, std::string_view discovery_tag, std::string_view extra_section) {
  std::string tag;
  for (const char c : discovery_tag) {
    const bool safe =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
    if (safe) tag += c;
  }
  std::string xml;
  xml += "<CycloneDDS xmlns=\"https://cdds.io/config\">";
  xml += "<Domain Id=\"" + std::to_string(domain_id) + "\">";
  xml += "<General>";
  // Named, never chosen automatically (that would prefer the external interface).
  xml += "<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>";
  // Loopback has no multicast flag here: unicast discovery instead.
  xml += "<AllowMulticast>false</AllowMulticast>";
  xml += "</General>";
  xml += "<Discovery>";
  xml += "<ParticipantIndex>auto</ParticipantIndex>";
  xml += "<MaxAutoParticipantIndex>" + std::to_string(kMaxAutoParticipantIndex) + "</MaxAutoParticipantIndex>";
  xml += "<Peers><Peer Address=\"127.0.0.1\"/></Peers>";
  if (!tag.empty()) xml += "<Tag>" + tag + "</Tag>";
  xml += "</Discovery>";
  xml += "<SharedMemory><Enable>false</Enable></SharedMemory>";
  xml += extra_section;
  // Configuration errors and warnings on stderr, nothing else.
  xml += "<Tracing><Verbosity>warning</Verbosity><OutputFile>stderr</OutputFile></Tracing>";
  xml += "</Domain>";
  xml += "</CycloneDDS>";
  return xml;
}

}  // namespace detail

std::string loopback_domain_config_xml(std::uint32_t domain_id, std::string_view discovery_tag) {
  return detail::loopback_xml(domain_id, discovery_tag, {});
}

DomainConfigFile read_domain_config_file(const std::string& path) {
  DomainConfigFile result;
  // A configuration like any other (io/files): regular, at most 1 MiB, nobody else may change it
  // (a file that does not exist is reported below, with the reason).
  std::error_code ignored;
  if (std::filesystem::exists(path, ignored)) {
    if (const files::FileCheck check = files::check_file(path, files::FileKind::configuration); !check.ok) {
      result.status = DdsStatus::config_file_unreadable;
      result.error = "DDS config file refused: " + check.error;
      return result;
    }
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    result.status = DdsStatus::config_file_unreadable;
    result.error =
        "DDS config file '" + path + "' cannot be opened: " + (err != 0 ? std::strerror(err) : "unknown error");
    return result;
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) {
    result.status = DdsStatus::config_file_unreadable;
    result.error = "DDS config file '" + path + "' cannot be read";
    return result;
  }
  result.xml = contents.str();
  if (result.xml.find_first_not_of(" \t\r\n") == std::string::npos) {
    result.status = DdsStatus::config_file_empty;
    result.error =
        "DDS config file '" + path + "' is empty (Cyclone would fall back to its defaults and the environment)";
    result.xml.clear();
    return result;
  }
  result.status = DdsStatus::ok;
  return result;
}

}  // namespace derail::dds
