// derail-dds-config: writes the secured loopback domain configuration of one identity, the file
// `derail monitor --dds --dds-config FILE` (or `derail-hil run --dds-config FILE`) takes.
//
//   derail-dds-config --pki DIR --identity NAME [--domain 0] [--tag TAG] [--out FILE]
//   derail-dds-config --identity-ca F --cert F --key F --permissions-ca F --governance F
//                     --permissions F [--domain 0] [--tag TAG] [--out FILE]
//
// --pki DIR --identity NAME takes the files as scripts/make-dds-security.sh names them; each file
// option overrides one of them. Every file is checked (io/files) before anything is written.
// Without --out the XML goes to stdout; with it, the file is written whole or not at all
// (io/files: a temporary beside it, synced and renamed; never onto a link or a directory). Exit 0,
// or 2 with the reason on stderr.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "derail/dds/domain_security.hpp"
#include "derail/files/atomic_file.hpp"

namespace {

int fail(const std::string& why) {
  std::fprintf(stderr, "derail-dds-config: %s\n", why.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace derail::dds;
  std::string pki, identity, tag, out;
  SecurityFiles given;
  unsigned long domain = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::printf(
          "usage: derail-dds-config (--pki DIR --identity NAME | --identity-ca F --cert F --key F\n"
          "                          --permissions-ca F --governance F --permissions F)\n"
          "                         [--domain 0] [--tag TAG] [--out FILE]\n");
      return 0;
    }
    if (i + 1 >= argc) return fail("missing value after " + a);
    const std::string v = argv[++i];
    if (a == "--pki")
      pki = v;
    else if (a == "--identity")
      identity = v;
    else if (a == "--tag")
      tag = v;
    else if (a == "--out")
      out = v;
    else if (a == "--identity-ca")
      given.identity_ca = v;
    else if (a == "--cert")
      given.identity_certificate = v;
    else if (a == "--key")
      given.private_key = v;
    else if (a == "--permissions-ca")
      given.permissions_ca = v;
    else if (a == "--governance")
      given.governance = v;
    else if (a == "--permissions")
      given.permissions = v;
    else if (a == "--domain") {
      char* end = nullptr;
      domain = std::strtoul(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || domain > 230) return fail("--domain '" + v + "': a domain id 0..230");
    } else {
      return fail("unknown option " + a + " (--help)");
    }
  }
  if (pki.empty() != identity.empty()) return fail("--pki and --identity go together");
  SecurityFiles files = pki.empty() ? SecurityFiles{} : security_files(pki, identity);
  auto take = [](std::string& target, const std::string& value) {
    if (!value.empty()) target = std::filesystem::absolute(value).lexically_normal().string();
  };
  take(files.identity_ca, given.identity_ca);
  take(files.identity_certificate, given.identity_certificate);
  take(files.private_key, given.private_key);
  take(files.permissions_ca, given.permissions_ca);
  take(files.governance, given.governance);
  take(files.permissions, given.permissions);
  const SecuredConfig config = secured_loopback_domain_config_xml(static_cast<std::uint32_t>(domain), files, tag);
  if (config.status != DdsStatus::ok) return fail(config.error);
  const std::string text = config.xml + "\n";
  if (out.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return std::fflush(stdout) == 0 ? 0 : fail("stdout: write failed");
  }
  if (const std::string e = derail::files::write_file_atomically(out, text); !e.empty()) return fail(e);
  return 0;
}
