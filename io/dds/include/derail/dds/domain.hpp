#pragma once
// One Cyclone DDS domain created from explicit XML. Owns the domain entity: closing it deletes
// every participant, reader and writer created in it. Create it once per domain id per process.
//
// Opening also creates a probe participant: Cyclone loads DDS Security and
// checks the identity, governance and permissions only when a domain's first participant is
// created, so an expired certificate or a permissions file signed by the wrong CA fails open()
// here, with Cyclone's reason in error(), not the first reader later. The probe reads its own
// DCPSParticipant builtin-topic sample back: security_enabled() is whether Cyclone merged the
// three security plugins' properties into it, i.e. what Cyclone applied, whatever the XML said
// (a <Domain Id> that does not match is ignored by Cyclone; a config may be a list of URIs).
// The probe is not deleted: the first Participant opened on the domain adopts it.
#include <cstdint>
#include <string>
#include <string_view>

#include "derail/dds/dds_status.hpp"
#include "derail/dds/detail/unique_entity.hpp"

namespace derail::dds {

// Move-only; the domain is deleted with it.
class Domain {
 public:
  // dds_create_domain(domain_id, config_xml). An empty config is refused (Cyclone would use its
  // defaults, i.e. the environment and the external interface). On failure error() says why.
  DdsStatus open(std::uint32_t domain_id, std::string_view config_xml);
  // The same with the contents of a configuration file; `error` explains a failure.
  DdsStatus open_from_file(std::uint32_t domain_id, const std::string& path, std::string& error);
  void close();

  bool is_open() const { return handle_.held(); }
  std::uint32_t domain_id() const { return domain_id_; }
  // The XML the domain was created with (for logs and for tests that check it is loopback).
  const std::string& config_xml() const { return config_xml_; }
  // True when Cyclone runs this domain with DDS Security (authentication, access control and
  // cryptography plugins loaded, as read back from the probe participant). False when closed.
  bool security_enabled() const { return is_open() && security_enabled_; }
  // Why the last open failed: the status and Cyclone's own error messages when it logged any.
  const std::string& error() const { return error_; }

  // For Participant::open: the probe participant, once (0 afterwards); the caller owns it.
  std::int32_t adopt_first_participant() const;

 private:
  DdsStatus fail(DdsStatus status, const std::string& why);

  detail::UniqueEntity handle_;
  mutable detail::HandleToTake spare_participant_;  // the probe, until adopted
  std::uint32_t domain_id_ = 0;
  bool security_enabled_ = false;
  std::string config_xml_;
  std::string error_;
};

}  // namespace derail::dds
