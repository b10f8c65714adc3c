#include "derail/toml_reader/toml_reader.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace derail::toml_reader {
namespace {

std::string syntax_error(const toml::parse_error& e, std::string_view source) {
  const auto& where = e.source().begin;
  if (where.line == 0) return fmt::format("{}: cannot read: {}", source, e.description());
  return fmt::format("{}:{}:{}: TOML syntax error: {}", source, where.line, where.column, e.description());
}

// What every typed reader does: an absent key succeeds and leaves the output alone; `as(node)` is
// the value (pointer or optional), empty for another type, which fails naming section.key; `store`
// checks the value and keeps it.
template <class As, class Store>
bool read_value(TomlReader& r, const toml::table& t, std::string_view section, std::string_view key,
                std::string_view wrong_type, As as, Store store) {
  const toml::node* n = t.get(key);
  if (n == nullptr) return true;
  const auto v = as(*n);
  if (!v) return r.fail(TomlReader::key_name(section, key), wrong_type);
  return store(*v);
}

}  // namespace

TomlParse parse_toml(std::string_view text, std::string_view source_name) {
  TomlParse r;
  try {
    r.table = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    r.error = syntax_error(e, source_name);
  }
  return r;
}

TomlParse parse_toml_file(const std::string& path) {
  // Opened here rather than by toml::parse_file, so that the error says why (errno).
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    TomlParse r;
    r.error = fmt::format("{}: cannot read: {}", path, std::strerror(errno));
    return r;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_toml(text.str(), path);
}

std::optional<double> toml_number(const toml::node& n) {
  if (const auto* d = n.as_floating_point()) return d->get();
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

std::string TomlReader::key_name(std::string_view section, std::string_view key) {
  return section.empty() ? std::string(key) : fmt::format("{}.{}", section, key);
}

bool TomlReader::fail(std::string_view key, std::string_view why) {
  if (error_.empty()) error_ = fmt::format("{}: key '{}': {}", source_, key, why);
  return false;
}

bool TomlReader::only(const toml::table& t, std::string_view section, std::initializer_list<std::string_view> known) {
  for (const auto& [k, v] : t) {
    (void)v;
    bool found = false;
    for (auto n : known) found = found || n == k.str();
    if (!found) return fail(key_name(section, k.str()), "unknown key");
  }
  return true;
}

bool TomlReader::number(const toml::table& t, std::string_view section, std::string_view key, double& out, double lo,
                        double hi) {
  return read_value(*this, t, section, key, "must be a number", toml_number, [&](double v) {
    if (!std::isfinite(v) || v < lo || v > hi) {
      return fail(key_name(section, key), fmt::format("must be in [{:g}, {:g}], not {:g}", lo, hi, v));
    }
    out = v;
    return true;
  });
}

bool TomlReader::integer(const toml::table& t, std::string_view section, std::string_view key, std::int64_t& out,
                         std::int64_t lo, std::int64_t hi) {
  const auto as = [](const toml::node& n) { return n.as_integer(); };
  return read_value(*this, t, section, key, "must be an integer", as, [&](const toml::value<std::int64_t>& i) {
    if (i.get() < lo || i.get() > hi) {
      return fail(key_name(section, key), fmt::format("must be in [{}, {}], not {}", lo, hi, i.get()));
    }
    out = i.get();
    return true;
  });
}

bool TomlReader::integer(const toml::table& t, std::string_view section, std::string_view key, int& out, int lo,
                         int hi) {
  std::int64_t v = out;
  if (!integer(t, section, key, v, lo, hi)) return false;
  out = static_cast<int>(v);
  return true;
}

bool TomlReader::require(const toml::table& t, std::string_view section, std::string_view key) {
  return t.contains(key) || fail(key_name(section, key), "missing (required)");
}

bool TomlReader::boolean(const toml::table& t, std::string_view section, std::string_view key, bool& out) {
  const auto as = [](const toml::node& n) { return n.as_boolean(); };
  return read_value(*this, t, section, key, "must be true or false", as, [&](const toml::value<bool>& b) {
    out = b.get();
    return true;
  });
}

bool TomlReader::string(const toml::table& t, std::string_view section, std::string_view key, std::string& out) {
  const auto as = [](const toml::node& n) { return n.as_string(); };
  return read_value(*this, t, section, key, "must be a string", as, [&](const toml::value<std::string>& s) {
    out = s.get();
    return true;
  });
}

const toml::table* TomlReader::section(const toml::table& root, std::string_view name) {
  const toml::node* n = root.get(name);
  if (n == nullptr) return nullptr;
  if (!n->is_table()) {
    fail(name, "must be a table");
    return nullptr;
  }
  return n->as_table();
}

}  // namespace derail::toml_reader
