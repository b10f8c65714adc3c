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
// or 2 with the reason on stderr (a command-line error too: CLI11 names the option).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

#include "derail/cli/cli_checks.hpp"
#include "derail/dds/domain_security.hpp"
#include "derail/files/atomic_file.hpp"

namespace {

using namespace derail::dds;

int fail(const std::string& why) {
  (void)std::fprintf(stderr, "derail-dds-config: %s\n", why.c_str());  // the exit status says it too
  return 2;
}

struct Options {
  std::string pki, identity, tag, out;
  SecurityFiles given;
  std::uint32_t domain = 0;
};

int write_config(const Options& o) {
  if (o.pki.empty() != o.identity.empty()) return fail("--pki and --identity go together");
  SecurityFiles files = o.pki.empty() ? SecurityFiles{} : security_files(o.pki, o.identity);
  auto take = [](std::string& target, const std::string& value) {
    if (!value.empty()) target = std::filesystem::absolute(value).lexically_normal().string();
  };
  take(files.identity_ca, o.given.identity_ca);
  take(files.identity_certificate, o.given.identity_certificate);
  take(files.private_key, o.given.private_key);
  take(files.permissions_ca, o.given.permissions_ca);
  take(files.governance, o.given.governance);
  take(files.permissions, o.given.permissions);
  const SecuredConfig config = secured_loopback_domain_config_xml(o.domain, files, o.tag);
  if (config.status != DdsStatus::ok) return fail(config.error);
  const std::string text = config.xml + "\n";
  if (o.out.empty()) {
    const bool written = std::fwrite(text.data(), 1, text.size(), stdout) == text.size();
    return written && std::fflush(stdout) == 0 ? 0 : fail("stdout: write failed");
  }
  if (const std::string e = derail::files::write_file_atomically(o.out, text); !e.empty()) return fail(e);
  return 0;
}

}  // namespace

// NOLINTNEXTLINE(bugprone-exception-escape): a command-line tool; std::terminate names what escapes
int main(int argc, char** argv) {
  Options o;
  CLI::App app("derail-dds-config: the secured loopback domain configuration of one identity");
  app.add_option("--pki", o.pki, "the directory scripts/make-dds-security.sh wrote");
  app.add_option("--identity", o.identity, "the identity's name in it (monitor, publisher, ...)");
  app.add_option("--identity-ca", o.given.identity_ca, "the identity CA's certificate");
  app.add_option("--cert", o.given.identity_certificate, "the identity's certificate");
  app.add_option("--key", o.given.private_key, "the identity's private key");
  app.add_option("--permissions-ca", o.given.permissions_ca, "the permissions CA's certificate");
  app.add_option("--governance", o.given.governance, "the signed governance document");
  app.add_option("--permissions", o.given.permissions, "the identity's signed permissions document");
  app.add_option("--domain", o.domain, "the DDS domain id")->check(CLI::Range(0, 230));
  app.add_option("--tag", o.tag, "the discovery tag (Cyclone's Discovery/Tag)");
  app.add_option("--out", o.out, "the file to write (whole or not at all); without it, standard output");
  int status = 0;
  app.callback([&] { status = write_config(o); });
  return derail::cli::run_command_line(app, argc, argv, status, "derail-dds-config");
}
