// The secured loopback domain configuration: see domain_security.hpp.
#include "derail/dds/domain_security.hpp"

#include <array>
#include <filesystem>
#include <utility>

#include "derail/files/file_checks.hpp"
#include "loopback_xml.hpp"

namespace derail::dds {
namespace {

struct NamedFile {
  const char* role;     // for the error, e.g. "identity certificate"
  const char* element;  // Cyclone's XML element
  const std::string* path;
  files::FileKind kind;
};

// Empty when the path may be pasted into the XML as a file: URI, else why not.
std::string path_problem(const std::string& path) {
  if (path.empty()) return "no file given";
  if (path.front() != '/') return "not an absolute path";
  for (const char c : path) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F) return "contains a control character";
    if (c == '<' || c == '>' || c == '&' || c == '"' || c == '\'') {
      return std::string("contains '") + c + "', which XML would interpret";
    }
    if (c == '$') return "contains '$', which Cyclone's ${VAR} expansion would interpret";
  }
  return {};
}

// One builtin plugin's section: its library, its init_/finalize_ functions, then its files.
std::string plugin(const char* section, const char* library, const char* functions, const std::string& files) {
  return std::string("<") + section + "><Library path=\"" + library + "\" initFunction=\"init_" + functions +
         "\" finalizeFunction=\"finalize_" + functions + "\"/>" + files + "</" + section + ">";
}

}  // namespace

SecurityFiles security_files(const std::string& pki_dir, std::string_view identity) {
  std::error_code ignored;
  std::filesystem::path dir = std::filesystem::absolute(pki_dir, ignored);
  if (dir.empty()) dir = pki_dir;
  dir = dir.lexically_normal();
  const std::string id(identity);
  auto in_dir = [&dir](const std::string& name) { return (dir / name).string(); };
  SecurityFiles f;
  f.identity_ca = in_dir("identity_ca.pem");
  f.identity_certificate = in_dir(id + "_cert.pem");
  f.private_key = in_dir(id + "_key.pem");
  f.permissions_ca = in_dir("permissions_ca.pem");
  f.governance = in_dir("governance.p7s");
  f.permissions = in_dir(id + "_permissions.p7s");
  return f;
}

SecuredConfig secured_loopback_domain_config_xml(std::uint32_t domain_id, const SecurityFiles& files,
                                                 std::string_view discovery_tag) {
  using files::FileKind;
  const std::array<NamedFile, 6> named{{
      {"identity CA", "IdentityCA", &files.identity_ca, FileKind::security},
      {"identity certificate", "IdentityCertificate", &files.identity_certificate, FileKind::security},
      {"private key", "PrivateKey", &files.private_key, FileKind::private_key},
      {"permissions CA", "PermissionsCA", &files.permissions_ca, FileKind::security},
      {"governance", "Governance", &files.governance, FileKind::security},
      {"permissions", "Permissions", &files.permissions, FileKind::security},
  }};
  SecuredConfig result;
  for (const NamedFile& f : named) {
    if (const std::string why = path_problem(*f.path); !why.empty()) {
      result.error = std::string("DDS Security ") + f.role + " '" + *f.path + "': " + why;
      return result;
    }
    if (const files::FileCheck check = files::check_file(*f.path, f.kind); !check.ok) {
      result.error = std::string("DDS Security ") + f.role + ": " + check.error;
      return result;
    }
  }
  auto element = [&named](std::size_t i) {
    const NamedFile& f = named[i];
    return std::string("<") + f.element + ">file:" + *f.path + "</" + f.element + ">";
  };
  // The builtin plugins by their library names (the Debian package finds them in its own
  // plugin directory); nothing optional is left to a default.
  const std::string security =
      "<Security>" +
      plugin("Authentication", "dds_security_auth", "authentication", element(0) + element(1) + element(2)) +
      plugin("AccessControl", "dds_security_ac", "access_control", element(3) + element(4) + element(5)) +
      plugin("Cryptographic", "dds_security_crypto", "crypto", "") + "</Security>";
  result.xml = detail::loopback_xml(domain_id, discovery_tag, security);
  result.status = DdsStatus::ok;
  return result;
}

}  // namespace derail::dds
