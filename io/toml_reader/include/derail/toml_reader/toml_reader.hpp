// Reading TOML configuration (toml++) with errors that name the source, the key and the reason:
//   "monitor.toml: key 'alerts.warning_dq': must be in [0.1, 5]".
// Shared by every configuration file of the project (vehicle parameters, monitor, HIL scenarios).
#pragma once

#include <toml++/toml.h>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace derail::toml_reader {

struct TomlParse {
  std::optional<toml::table> table;  // empty on a syntax or read error
  std::string error;                 // "file:line:col: TOML syntax error: ..." or "file: cannot read: ..."
};
TomlParse parse_toml(std::string_view text, std::string_view source_name);
TomlParse parse_toml_file(const std::string& path);

// A TOML integer or float as a double; nullopt for anything else.
std::optional<double> toml_number(const toml::node& n);

// Typed optional-key readers: a missing key leaves `out` as it is and succeeds; a present key of
// the wrong type or out of range fails. The first failure is kept in error().
class TomlReader {
 public:
  explicit TomlReader(std::string_view source) : source_(source) {}

  bool fail(std::string_view key, std::string_view why);
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  std::string_view source() const { return source_; }

  // The key must be present ("missing (required)" otherwise); the typed readers then read it.
  bool require(const toml::table& t, std::string_view section, std::string_view key);
  // Every key of t must be in known (section: the dotted prefix for messages, "" at the root).
  bool only(const toml::table& t, std::string_view section, std::initializer_list<std::string_view> known);
  bool number(const toml::table& t, std::string_view section, std::string_view key, double& out, double lo, double hi);
  bool integer(const toml::table& t, std::string_view section, std::string_view key, int& out, int lo, int hi);
  bool integer(const toml::table& t, std::string_view section, std::string_view key, std::int64_t& out, std::int64_t lo,
               std::int64_t hi);
  bool boolean(const toml::table& t, std::string_view section, std::string_view key, bool& out);
  bool string(const toml::table& t, std::string_view section, std::string_view key, std::string& out);
  // The sub-table `name` of root, nullptr if absent (or, with a failure, if not a table).
  const toml::table* section(const toml::table& root, std::string_view name);

  static std::string key_name(std::string_view section, std::string_view key);

 private:
  std::string_view source_;
  std::string error_;
};

}  // namespace derail::toml_reader
