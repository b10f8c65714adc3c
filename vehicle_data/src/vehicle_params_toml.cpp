#include "derail/vehicle_data/vehicle_params_toml.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <array>
#include <cmath>
#include <set>

#include "derail/model/vehicle_params_fields.hpp"
#include "derail/toml_reader/toml_reader.hpp"
#include "derail/vehicle_data/contact_table_file.hpp"

namespace derail::vehicle_data {
namespace {

using model::VehicleParams;
using toml_reader::parse_toml;
using toml_reader::parse_toml_file;
using toml_reader::toml_number;
using toml_reader::TomlParse;

using model::kParamFields;
using Field = model::ParamField;
constexpr const auto& kFields = kParamFields;

constexpr const char* kCreepLawKey = "creep_law";
constexpr const char* kBumpStopKey = "lateral_bump_stop";
constexpr const char* kContactModelKey = "contact_model";
constexpr const char* kWheelProfileKey = "wheel_profile";
constexpr const char* kRailProfileKey = "rail_profile";
constexpr const char* kContactTableKey = "contact_table";
constexpr const char* kContactTableHashKey = "contact_table_hash";

std::string directory_of(std::string_view path) {
  const auto slash = path.rfind('/');
  return slash == std::string_view::npos ? std::string{} : std::string(path.substr(0, slash));
}

// "KEY = VALUE: outside the plausible range [MIN, MAX] UNIT (SOURCE)": the table's bounds, with the value.
std::string implausible(const Field& f, double v) {
  return fmt::format("{} = {}: outside the plausible range [{}, {}]{}{} ({})", f.key, v, f.min, f.max,
                     f.unit[0] ? " " : "", f.unit, f.source);
}

struct Loader {
  std::string_view source;
  std::string error;
  const model::ContactGeometry* contact_table = nullptr;  // the resolved table (read_contact)

  bool fail(std::string_view key, std::string_view reason) {
    error = fmt::format("{}: key '{}': {}", source, key, reason);
    return false;
  }

  bool read_bump_stop(const toml::node* node, model::BumpStop& out) {
    const std::string_view key = kBumpStopKey;
    if (node == nullptr) return fail(key, "missing");
    const toml::table* t = node->as_table();
    if (t == nullptr) return fail(key, "must be a table with free_gap_m, deflection_m, force_N");
    for (const auto& [k, v] : *t) {
      (void)v;
      if (k != "free_gap_m" && k != "deflection_m" && k != "force_N")
        return fail(fmt::format("{}.{}", key, k.str()), "unknown key");
    }
    const toml::node* gap = t->get("free_gap_m");
    if (gap == nullptr) return fail("lateral_bump_stop.free_gap_m", "missing");
    const auto g = toml_number(*gap);
    if (!g) return fail("lateral_bump_stop.free_gap_m", "must be a number");
    if (!(*g >= 0.0) || !std::isfinite(*g)) return fail("lateral_bump_stop.free_gap_m", "must be >= 0");
    out.free_gap_m = *g;
    const toml::array* d = t->get_as<toml::array>("deflection_m");
    const toml::array* f = t->get_as<toml::array>("force_N");
    if (d == nullptr) return fail("lateral_bump_stop.deflection_m", "missing or not an array");
    if (f == nullptr) return fail("lateral_bump_stop.force_N", "missing or not an array");
    if (d->size() != f->size()) return fail("lateral_bump_stop.force_N", "must have as many entries as deflection_m");
    if (d->size() > static_cast<std::size_t>(model::BumpStop::kMaxPoints))
      return fail("lateral_bump_stop.deflection_m", fmt::format("at most {} points", model::BumpStop::kMaxPoints));
    double last = out.free_gap_m;
    for (std::size_t i = 0; i < d->size(); ++i) {
      const auto di = toml_number(*d->get(i));
      const auto fi = toml_number(*f->get(i));
      if (!di) return fail("lateral_bump_stop.deflection_m", fmt::format("entry {} must be a number", i));
      if (!fi) return fail("lateral_bump_stop.force_N", fmt::format("entry {} must be a number", i));
      if (!(*di > last)) return fail("lateral_bump_stop.deflection_m", "must increase and start above free_gap_m");
      if (!(*fi >= 0.0) || !std::isfinite(*fi)) return fail("lateral_bump_stop.force_N", "must be >= 0");
      out.deflection_m[i] = *di;
      out.force_N[i] = *fi;
      last = *di;
    }
    out.points = static_cast<int>(d->size());
    model::VehicleParams probe{};
    for (const Field& field : kFields) probe.*field.member = field.min;  // plausible: only the stop is checked here
    probe.lateral_bump_stop = out;
    if (const model::ImplausibleParam bad = model::find_implausible_param(probe)) {
      error = fmt::format("{}: {} (a value {})", source, bad.refusal, bad.value);
      return false;
    }
    return true;
  }

  bool read_string(const toml::table& t, const char* key, std::string& out) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return fail(key, "missing");
    const auto v = n->value<std::string>();
    if (!v) return fail(key, "must be a string");
    out = *v;
    return true;
  }

  bool read_profile_name(const toml::table& t, const char* key, model::ProfileName& out) {
    std::string v;
    if (!read_string(t, key, v)) return false;
    if (v.empty() || v.size() >= out.size())
      return fail(key, fmt::format("must be 1 to {} characters", out.size() - 1));
    for (const char c : v)
      if (c < 33 || c > 126) return fail(key, "must be printable ASCII without spaces");
    out.fill('\0');
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i];
    return true;
  }

  // The contact model, the profiles, the table and its hash; the table is resolved (the built-in
  // one, or the file read, checked and kept) so that the set is ready for profile contact.
  bool read_contact(const toml::table& t, VehicleParams& p) {
    std::string model_name, table, hash;
    if (!read_string(t, kContactModelKey, model_name)) return false;
    if (model_name == "profile")
      p.contact_model = model::ContactModel::profile;
    else if (model_name == "conical")
      p.contact_model = model::ContactModel::conical;
    else
      return fail(kContactModelKey, fmt::format("'{}' is not \"profile\" or \"conical\"", model_name));
    if (!read_profile_name(t, kWheelProfileKey, p.wheel_profile) ||
        !read_profile_name(t, kRailProfileKey, p.rail_profile) || !read_string(t, kContactTableKey, table) ||
        !read_string(t, kContactTableHashKey, hash))
      return false;
    if (table.empty()) return fail(kContactTableKey, "must be \"builtin\" or a table file");
    if (hash.size() != 16 || hash.find_first_not_of("0123456789abcdef") != std::string::npos)
      return fail(kContactTableHashKey, "must be 16 lower-case hexadecimal digits");
    p.contact_table_hash = std::stoull(hash, nullptr, 16);
    const ContactTableResolve r = resolve_contact_table(table, directory_of(source), p);
    if (!r.ok) return fail(r.key, r.error);
    contact_table = r.table;
    return true;
  }

  bool read(const toml::table& t, VehicleParams& p) {
    std::set<std::string_view> known{kCreepLawKey,    kBumpStopKey,     kContactModelKey,    kWheelProfileKey,
                                     kRailProfileKey, kContactTableKey, kContactTableHashKey};
    for (const Field& f : kFields) known.insert(f.key);
    for (const auto& [k, v] : t) {
      (void)v;
      if (!known.contains(k.str())) return fail(k.str(), "unknown key");
    }
    for (const Field& f : kFields) {
      const toml::node* n = t.get(f.key);
      if (n == nullptr) return fail(f.key, "missing");
      const auto v = toml_number(*n);
      if (!v)
        return fail(f.key, fmt::format("must be a number, not a {}",
                                       toml::impl::node_type_friendly_names[static_cast<int>(n->type())]));
      if (!std::isfinite(*v)) return fail(f.key, "must be a finite number");
      if (!f.contains(*v)) {
        error = fmt::format("{}: {}", source, implausible(f, *v));
        return false;
      }
      p.*f.member = *v;
    }
    const toml::node* law = t.get(kCreepLawKey);
    if (law == nullptr) return fail(kCreepLawKey, "missing");
    const auto s = law->value<std::string>();
    if (!s) return fail(kCreepLawKey, "must be a string: \"linear\" or \"heuristic\"");
    if (*s == "linear")
      p.creep_law = model::CreepLaw::linear;
    else if (*s == "heuristic")
      p.creep_law = model::CreepLaw::heuristic;
    else
      return fail(kCreepLawKey, fmt::format("'{}' is not \"linear\" or \"heuristic\"", *s));
    return read_bump_stop(t.get(kBumpStopKey), p.lateral_bump_stop) && read_contact(t, p);
  }
};

}  // namespace

namespace {

ParamsLoadResult from_parse(const TomlParse& parsed, std::string_view source) {
  ParamsLoadResult r;
  if (!parsed.table) {
    r.error = parsed.error;
    return r;
  }
  Loader loader{source, {}};
  VehicleParams p{};
  if (!loader.read(*parsed.table, p)) {
    r.error = loader.error;
    return r;
  }
  r.ok = true;
  r.params = p;
  r.contact_table = loader.contact_table;
  return r;
}

}  // namespace

std::string implausible_param_message(const model::VehicleParams& params) {
  const model::ImplausibleParam bad = model::find_implausible_param(params);
  if (!bad) return {};
  if (bad.field != nullptr) return implausible(*bad.field, bad.value);
  return fmt::format("{} (a value {})", bad.refusal, bad.value);
}

ParamsLoadResult parse_vehicle_params(std::string_view toml_text, std::string_view source_name) {
  return from_parse(parse_toml(toml_text, source_name), source_name);
}

ParamsLoadResult load_vehicle_params_file(const std::string& path) { return from_parse(parse_toml_file(path), path); }

std::string vehicle_params_to_toml(const VehicleParams& p, std::string_view title, std::string_view contact_table) {
  std::string out = fmt::format(
      "# derail vehicle parameter set: {}\n# SI units, as the key names say. Every key is required.\n", title);
  for (const Field& f : kFields) {
    if (f.comment[0] != '\0') out += fmt::format("\n# {}\n", f.comment);
    out += fmt::format("{} = {}\n", f.key, p.*f.member);  // shortest round-trip representation
  }
  out += fmt::format("\n{} = \"{}\"\n", kCreepLawKey, p.creep_law == model::CreepLaw::linear ? "linear" : "heuristic");
  out += fmt::format(
      "\n# wheel-rail contact: \"profile\" (the table of these profiles on the track above) or \"conical\"\n"
      "{} = \"{}\"\n{} = \"{}\"\n{} = \"{}\"\n"
      "# \"builtin\" or a table file (derail profile table --out FILE.table), and the table's hash\n"
      "{} = \"{}\"\n{} = \"{:016x}\"\n",
      kContactModelKey, p.contact_model == model::ContactModel::conical ? "conical" : "profile", kWheelProfileKey,
      p.wheel_profile.data(), kRailProfileKey, p.rail_profile.data(), kContactTableKey, contact_table,
      kContactTableHashKey, p.contact_table_hash);
  const auto& b = p.lateral_bump_stop;
  out +=
      fmt::format("\n[{}]  # carbody-bogie lateral stop: free gap, then force at total deflection\nfree_gap_m = {}\n",
                  kBumpStopKey, b.free_gap_m);
  std::string d, f;
  for (int i = 0; i < b.points; ++i) {
    const char* sep = i == 0 ? "" : ", ";
    d += fmt::format("{}{}", sep, b.deflection_m[static_cast<unsigned>(i)]);
    f += fmt::format("{}{}", sep, b.force_N[static_cast<unsigned>(i)]);
  }
  out += fmt::format("deflection_m = [{}]\nforce_N = [{}]\n", d, f);
  return out;
}

}  // namespace derail::vehicle_data
