#include "derail/monitor/settings_block.hpp"

#include <cmath>
#include <cstring>

#include "byte_frame.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/model/vehicle_params_fields.hpp"
#include "le_bytes.hpp"

namespace derail::monitor {
namespace {

constexpr frame::Format kFormat{{'D', 'R', 'L', 'S', 'E', 'T', 0, 0}, kSettingsBlockVersion, false};
static_assert(kFormat.header_bytes() == kSettingsHeaderBytes);
constexpr std::uint32_t kFlagPrediction = 1;

// Counts the payload's bytes.
struct Sizer {
  std::size_t n = 0;
  void f64(double) { n += 8; }
  void u32(std::uint32_t) { n += 4; }
  void u8(std::uint8_t) { n += 1; }
};

// The payload's fields once, in their order, for the writer and the reader: `io` is a Sizer, a
// le::Writer or a reading adapter; Block is const for writing.
template <class Block, class Io>
void visit_payload(Block& b, Io& io) {
  auto& s = b.settings;
  auto& v = s.vehicle;
  io.flags(b.prediction);
  for (const model::ParamField& f : model::kParamFields) io.f64(v.*f.member);
  io.f64(v.lateral_bump_stop.free_gap_m);
  io.i32(v.lateral_bump_stop.points);
  for (auto& d : v.lateral_bump_stop.deflection_m) io.f64(d);
  for (auto& f : v.lateral_bump_stop.force_N) io.f64(f);
  io.code(v.creep_law);
  io.code(v.contact_model);
  io.name(v.wheel_profile);
  io.name(v.rail_profile);
  io.u64(v.contact_table_hash);
  io.f64(s.prediction.caution_dq);
  io.f64(s.prediction.caution_unloading);
  io.f64(s.inputs.speed_stale_s);
  io.f64(s.inputs.geometry_stale_s);
  io.f64(s.inputs.untrusted_after_s);
  io.f64(s.track.transition_m);
  io.quality(s.track_quality);
  io.code(s.processing.mode);
  io.f64(s.processing.window_m);
  io.f64(s.processing.min_duration_s);
  io.f64(s.alerts.caution_dq);
  io.f64(s.alerts.warning_dq);
  io.f64(s.alerts.critical_dq);
  io.optional(s.alerts.flange_angle_deg);
  io.optional(s.alerts.friction);
  io.f64(s.alerts.clear_margin);
  io.f64(s.alerts.hold_s);
  io.f64(s.alerts.unloading_caution);
  io.f64(s.alerts.unloading_warning);
}

template <class Out>
struct Put {
  Out& out;
  void flags(bool prediction) { out.u32(prediction ? kFlagPrediction : 0); }
  void f64(double x) { out.f64(x); }
  void i32(int x) { out.u32(static_cast<std::uint32_t>(x)); }
  void u64(std::uint64_t x) { out.u64(x); }
  void name(const model::ProfileName& n) {
    for (char c : n) out.u8(static_cast<std::uint8_t>(c));
  }
  void quality(const QualityName& n) {
    for (char c : n) out.u8(static_cast<std::uint8_t>(c));
  }
  template <class Enum>
  void code(Enum e) {
    out.u8(static_cast<std::uint8_t>(e));
  }
  void optional(const std::optional<double>& x) {
    out.u8(x ? 1 : 0);
    out.f64(x ? *x : 0.0);
  }
};

struct Get {
  le::Reader& in;
  bool finite = true;      // every double read is finite
  bool codes_ok = true;    // every code and count is one the settings can hold
  bool quality_ok = true;  // the track quality class is a name a map can hold
  void flags(bool& prediction) {
    const std::uint32_t f = in.u32();
    if ((f & ~kFlagPrediction) != 0) codes_ok = false;
    prediction = (f & kFlagPrediction) != 0;
  }
  void f64(double& x) {
    x = in.f64();
    if (!std::isfinite(x)) finite = false;
  }
  void i32(int& x) {
    const std::uint32_t u = in.u32();
    if (u > static_cast<std::uint32_t>(model::BumpStop::kMaxPoints)) codes_ok = false;
    x = static_cast<int>(u <= static_cast<std::uint32_t>(model::BumpStop::kMaxPoints) ? u : 0);
  }
  void code(model::CreepLaw& c) {
    const std::uint8_t u = in.u8();
    if (u != static_cast<std::uint8_t>(model::CreepLaw::linear) &&
        u != static_cast<std::uint8_t>(model::CreepLaw::heuristic))
      codes_ok = false;
    c = static_cast<model::CreepLaw>(u);
  }
  void code(model::ContactModel& c) {
    const std::uint8_t u = in.u8();
    if (u != static_cast<std::uint8_t>(model::ContactModel::conical) &&
        u != static_cast<std::uint8_t>(model::ContactModel::profile))
      codes_ok = false;
    c = static_cast<model::ContactModel>(u);
  }
  void u64(std::uint64_t& x) { x = in.u64(); }
  void name(model::ProfileName& n) {
    for (char& c : n) c = static_cast<char>(in.u8());
    if (n.back() != '\0') codes_ok = false;  // NUL-padded, as a contact table records it
  }
  void quality(QualityName& n) {
    for (char& c : n) c = static_cast<char>(in.u8());
    if (!valid_quality_name(n)) quality_ok = false;  // as the writer takes it from a configuration
  }
  void code(DqProcessing& m) {
    const std::uint8_t u = in.u8();
    if (u > static_cast<std::uint8_t>(DqProcessing::min_duration)) codes_ok = false;
    m = static_cast<DqProcessing>(u);
  }
  void optional(std::optional<double>& x) {
    const std::uint8_t set = in.u8();
    double v = 0.0;
    f64(v);
    // An unset value is written as +0.0: anything else is not a block the writer made.
    if (set > 1 || (set == 0 && (v != 0.0 || std::signbit(v)))) codes_ok = false;
    if (set == 1)
      x = v;
    else
      x.reset();
  }
};

struct SizeIo {
  Sizer s;
  void flags(bool) { s.u32(0); }
  void f64(double) { s.f64(0); }
  void i32(int) { s.u32(0); }
  void u64(std::uint64_t) { s.f64(0); }
  void name(const model::ProfileName&) { s.n += model::kProfileNameBytes; }
  void quality(const QualityName&) { s.n += kQualityNameBytes; }
  template <class Enum>
  void code(Enum) {
    s.u8(0);
  }
  void optional(const std::optional<double>&) {
    s.u8(0);
    s.f64(0);
  }
};

std::size_t payload_size() {
  const SettingsBlock b{};
  SizeIo io;
  visit_payload(b, io);
  return io.s.n;
}

// Why a block read whole is not one a configuration gives, or nullptr.
const char* refusal(const SettingsBlock& read, const Get& get) {
  if (!get.finite) return "a setting is not a finite number";
  if (!get.codes_ok)
    return "a code (flags, creep law, processing mode, bump-stop points, an unset option's value) is unknown";
  // The vehicle's values: each in its plausible range (model::kParamFields, the one table of bounds
  // that the parameter-file reader checks too), not only finite.
  if (const model::ImplausibleParam bad = model::find_implausible_param(read.settings.vehicle)) return bad.refusal;
  if (const std::string_view e = validate(read.settings.alerts); !e.empty()) return e.data();
  if (const std::string_view e = DqProcessor::validate(read.settings.processing); !e.empty()) return e.data();
  const InputLimits& in_limits = read.settings.inputs;
  if (!(in_limits.speed_stale_s > 0.0) || !(in_limits.geometry_stale_s > 0.0) || !(in_limits.untrusted_after_s > 0.0))
    return "inputs: staleness limits must be > 0";
  if (!(read.settings.track.transition_m >= 0.0)) return "track.transition_m: must be >= 0";
  if (!get.quality_ok) return "track.quality: a class name is 1 ... 15 printable characters without spaces, NUL-padded";
  return nullptr;
}

}  // namespace

SettingsBlock default_settings_block() {
  SettingsBlock b;
  b.settings.vehicle = model::default_high_speed_vehicle();
  b.settings.vehicle.creep_law = model::CreepLaw::heuristic;
  b.settings.prediction.caution_dq = b.settings.alerts.caution_dq;
  b.settings.prediction.caution_unloading = b.settings.alerts.unloading_caution;
  b.prediction = true;
  return b;
}

std::size_t settings_block_size() { return kSettingsHeaderBytes + payload_size(); }

std::size_t serialise_settings_block(const SettingsBlock& block, std::uint8_t* out, std::size_t capacity) {
  const std::size_t total = settings_block_size();
  if (capacity < total) return 0;
  le::Writer w{out + kSettingsHeaderBytes};
  Put<le::Writer> put{w};
  visit_payload(block, put);
  frame::write_header(kFormat, out, total - kSettingsHeaderBytes);
  return total;
}

SettingsParse parse_settings_block(const std::uint8_t* bytes, std::size_t size, SettingsBlock& block) {
  SettingsParse r;
  block = default_settings_block();
  frame::Header h;
  const frame::Status framing = frame::read_header(kFormat, bytes, size, h);
  r.content_hash = h.content_hash;
  r.payload_hash = h.payload_hash;
  r.status = framing;
  if (framing != frame::Status::ok) return r;
  r.status = FormatStatus::truncated;
  const std::uint8_t* payload = bytes + kSettingsHeaderBytes;
  const auto n = static_cast<std::size_t>(h.payload_length);
  if (n != payload_size()) return r;  // truncated (or another layout under the same version)
  SettingsBlock read = default_settings_block();
  le::Reader in{payload, payload + n};
  Get get{in};
  visit_payload(read, get);
  if (in.short_) return r;
  if (const char* why = refusal(read, get)) {
    r.status = FormatStatus::invalid_value;
    r.invalid = why;
    return r;
  }
  block = read;
  r.status = FormatStatus::ok;
  return r;
}

}  // namespace derail::monitor
