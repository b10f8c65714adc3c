#include "derail/hil/input_generator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "derail/can/frame_codec.hpp"
#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/can/signal_codec.hpp"
#include "derail/candump/can_frame_conversion.hpp"
#include "derail/hil/route_geometry.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/track/track_irregularity.hpp"

namespace derail::hil {
namespace {

constexpr std::int64_t kGridStep_ns = 1'000'000;  // kinematics grid: 1 ms
constexpr double kGridStep_s = 1e-3;
constexpr std::array<std::int64_t, kInputMessageCount> kOffset_ns{0, 1'000'000, 2'000'000};
// The measured alignment curvature is a second difference over this chord on each side (as a
// recording car's versine): wavelengths well below ~30 m, which a curvature signal sent at
// 20 Hz could not carry anyway, are attenuated; above ~60 m it equals the true curvature.
constexpr double kAlignmentChord_m = 10.0;
constexpr double kMaxPreviewDistance_m = 32767.5;

// SocketCAN error classes (linux/can/error.h) and controller status bits.
constexpr std::uint32_t kCanErrCrtl = 0x004, kCanErrBusOff = 0x040, kCanErrRestarted = 0x100;
constexpr std::uint8_t kCanErrCrtlRxPassive = 0x10, kCanErrCrtlTxPassive = 0x20;

std::int64_t to_ns(double s) { return std::llround(s * 1e9); }

double interpolate(const std::vector<SpeedPoint>& p, double at) {
  if (at <= p.front().at) return p.front().speed_kmh;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (at < p[i].at) {
      const double u = (at - p[i - 1].at) / (p[i].at - p[i - 1].at);
      return p[i - 1].speed_kmh + u * (p[i].speed_kmh - p[i - 1].speed_kmh);
    }
  }
  return p.back().speed_kmh;
}

// Speed, distance and acceleration on the 1 ms grid, integrated as the grid is walked (forward
// only, one walk per message): O(1) memory whatever the duration. The same operations in the same
// order as a table of the whole grid would take, so the same bits.
class Kinematics {
 public:
  explicit Kinematics(const Scenario& sc)
      : sc_(sc), n_(static_cast<std::size_t>(std::ceil(sc.duration_s / kGridStep_s)) + 2) {
    v_ = speed_at(0, 0.0);
    s_next_ = distance_after();
    v_next_ = speed_at(1, s_next_);
  }

  // To grid point i (>= the current one).
  void seek(std::size_t i) {
    while (i_ < i) step();
  }
  double speed_mps() const { return v_; }
  double distance_m() const { return s_; }
  // Forward difference; the last grid point repeats the one before.
  double accel_mps2() const { return i_ + 1 < n_ ? (v_next_ - v_) / kGridStep_s : (v_ - v_prev_) / kGridStep_s; }

 private:
  double speed_at(std::size_t i, double s) const {
    const double t = static_cast<double>(i) * kGridStep_s;
    return model::kmh_to_mps(interpolate(sc_.speed.points, sc_.speed.by_distance ? s : t));
  }
  // The distance at grid point i_ + 1.
  double distance_after() const {
    if (!sc_.speed.by_distance) {
      const double t = static_cast<double>(i_) * kGridStep_s;
      const double v_next = model::kmh_to_mps(interpolate(sc_.speed.points, t + kGridStep_s));
      return s_ + 0.5 * (v_ + v_next) * kGridStep_s;  // trapezoid: exact for piecewise linear v(t)
    }
    return s_ + v_ * kGridStep_s;
  }
  void step() {
    v_prev_ = v_;
    s_ = s_next_;
    v_ = v_next_;
    ++i_;
    s_next_ = distance_after();
    v_next_ = speed_at(i_ + 1, s_next_);
  }

  const Scenario& sc_;
  std::size_t n_;  // grid points 0 ... n_ - 1
  std::size_t i_ = 0;
  double s_ = 0.0, v_ = 0.0, v_prev_ = 0.0, s_next_ = 0.0, v_next_ = 0.0;
};

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
  return a > std::numeric_limits<std::uint64_t>::max() - b ? std::numeric_limits<std::uint64_t>::max() : a + b;
}

// A count as a double (rate x time), saturated; not finite or negative counts as the most.
std::uint64_t count_of(double n) {
  if (!(n >= 0.0)) return std::numeric_limits<std::uint64_t>::max();
  return n >= 1.8e19 ? std::numeric_limits<std::uint64_t>::max() : static_cast<std::uint64_t>(n);
}

// A storm's period in ns: at least 1, and at most 4e18 (so that start + period never overflows).
std::int64_t storm_period_ns(double rate_hz) {
  return std::max<std::int64_t>(1, std::llround(std::fmin(1e9 / rate_hz, 4e18)));
}

bool covers(const Fault& f, double t_s) { return t_s >= f.start_s && t_s < f.end_s; }
bool has(const Fault& f, can::MessageId m) {
  return std::find(f.messages.begin(), f.messages.end(), m) != f.messages.end();
}

void corrupt_crc(can::CanFrame& f) { f.data[0] = static_cast<std::uint8_t>(f.data[0] ^ 0xA5U); }

void set_raw(can::CanFrame& frame, const can::MessageDescriptor& d, std::string_view signal, std::int64_t raw) {
  for (const auto& sig : d.signals) {
    if (sig.name == signal) {
      can::store_payload(can::pack_bits(can::load_payload(frame), sig.start_bit, sig.length, raw), frame);
    }
  }
  frame.data[0] = can::e2e_crc(frame, d.e2e_data_id);  // a valid frame carrying a bad value
}

// Per fault and message: where a fault's window began (counter freeze, jump, drop index).
struct FaultState {
  std::optional<std::uint8_t> frozen;
  bool jumped = false;
  std::int64_t index = 0;
};

candump::LoggedFrame error_frame(std::int64_t t_ns, const candump::InterfaceName& iface, std::uint32_t error_class,
                                 std::uint8_t data1) {
  candump::LoggedFrame f;
  f.time_ns = t_ns;
  f.iface = iface;
  f.kind = candump::FrameKind::error;
  f.id = error_class;
  f.len = 8;
  f.data[1] = data1;
  return f;
}

}  // namespace

std::vector<BusAction> bus_actions(const Scenario& sc, std::int64_t origin_ns) {
  std::vector<BusAction> actions;
  for (const Fault& f : sc.faults) {
    if (f.kind == FaultKind::iface_down) actions.push_back({origin_ns + to_ns(f.start_s), BusActionKind::iface_down});
    if (f.kind == FaultKind::iface_up) actions.push_back({origin_ns + to_ns(f.start_s), BusActionKind::iface_up});
  }
  std::stable_sort(actions.begin(), actions.end(),
                   [](const BusAction& a, const BusAction& b) { return a.time_ns < b.time_ns; });
  return actions;
}

std::vector<candump::LoggedFrame> without_interface_down(const std::vector<candump::LoggedFrame>& frames,
                                                         const std::vector<BusAction>& actions) {
  std::vector<candump::LoggedFrame> out;
  out.reserve(frames.size());
  std::size_t a = 0;
  bool down = false;
  for (const candump::LoggedFrame& f : frames) {
    for (; a < actions.size() && actions[a].time_ns <= f.time_ns; ++a)
      down = actions[a].kind == BusActionKind::iface_down;
    if (!down) out.push_back(f);
  }
  return out;
}

std::uint64_t periodic_frame_bound(const Scenario& sc) {
  if (!(sc.duration_s >= 0.0 && sc.duration_s <= 1e9)) return std::numeric_limits<std::uint64_t>::max();
  const std::int64_t duration_ns = to_ns(sc.duration_s);
  const std::array<double, kInputMessageCount> rates{sc.rates.vehicle_motion_hz, sc.rates.track_geometry_hz,
                                                     sc.rates.track_preview_hz};
  std::uint64_t n = 0;
  for (std::size_t mi = 0; mi < rates.size(); ++mi) {
    if (!(rates[mi] >= 1e-3 && rates[mi] <= 1e6)) return std::numeric_limits<std::uint64_t>::max();
    const std::int64_t period_ns = std::max<std::int64_t>(1, std::llround(1e9 / rates[mi]));
    if (duration_ns >= kOffset_ns[mi])
      n = saturating_add(n, static_cast<std::uint64_t>((duration_ns - kOffset_ns[mi]) / period_ns) + 1);
  }
  return n;
}

std::uint64_t storm_frame_bound(const Scenario& sc, const Fault& f) {
  if ((f.kind != FaultKind::crc && f.kind != FaultKind::unknown_ids) || !(f.rate_hz > 0.0)) return 0;
  if (!std::isfinite(f.rate_hz)) return std::numeric_limits<std::uint64_t>::max();
  const double window_s = std::fmin(f.end_s, sc.duration_s) - f.start_s;
  if (!(window_s > 0.0)) return 0;
  const auto period_s = static_cast<double>(storm_period_ns(f.rate_hz)) * 1e-9;
  return saturating_add(count_of(std::ceil(window_s / period_s)), 1);
}

std::uint64_t generated_frame_bound(const Scenario& sc) {
  std::uint64_t n = periodic_frame_bound(sc);
  for (const Fault& f : sc.faults)
    n = saturating_add(n, f.kind == FaultKind::crc || f.kind == FaultKind::unknown_ids ? storm_frame_bound(sc, f) : 1);
  return n;
}

GenerateResult generate_inputs(const Scenario& sc) {
  GenerateResult result;
  if (const std::uint64_t bound = generated_frame_bound(sc); bound > kMaxGeneratedFrames) {
    result.error = fmt::format(
        "{}: up to {} frames, more than the {} a scenario may generate (shorten duration_s, lower "
        "the rates or the storms' rate_hz)",
        sc.name, bound, kMaxGeneratedFrames);
    return result;
  }
  candump::InterfaceName iface;
  if (!iface.assign(sc.interface_name)) {
    result.error = fmt::format("{}: interface '{}' is not a valid interface name", sc.name, sc.interface_name);
    return result;
  }
  if (sc.speed.points.empty()) {
    result.error = fmt::format("{}: no speed profile", sc.name);
    return result;
  }
  const RouteGeometry route(sc.route);
  std::optional<track::TrackIrregularity> irregularity;
  if (sc.irregularity) {
    const auto spectrum = track::parse_spectrum(sc.irregularity->spectrum);
    if (!spectrum) {
      result.error = fmt::format("{}: unknown spectrum '{}'", sc.name, sc.irregularity->spectrum);
      return result;
    }
    track::IrregularityResult ir = track::TrackIrregularity::from_spectrum(*spectrum, sc.irregularity->seed);
    if (!ir.ok()) {
      result.error = fmt::format("{}: irregularity: {}", sc.name, track::status_name(ir.status));
      return result;
    }
    ir.track.set_lead_in(100.0);  // no step at the start, as simulate and sweep do
    irregularity = std::move(ir.track);
  }
  const auto alignment_m = [&](double s) {
    const track::TrackIrregularity::Sample x = irregularity->sample(s);
    return 0.5 *
           (x.value_m[track::TrackIrregularity::left_lateral] + x.value_m[track::TrackIrregularity::right_lateral]);
  };

  const std::int64_t duration_ns = to_ns(sc.duration_s);
  const std::array<double, kInputMessageCount> rates{sc.rates.vehicle_motion_hz, sc.rates.track_geometry_hz,
                                                     sc.rates.track_preview_hz};
  std::vector<candump::LoggedFrame>& frames = result.inputs.frames;
  frames.reserve(static_cast<std::size_t>(generated_frame_bound(sc)));
  // Per message, the range of `frames` that holds its frames (each message's are pushed together,
  // in order): for the storms, without a copy.
  std::array<std::pair<std::size_t, std::size_t>, kInputMessageCount> sent{};
  std::mt19937_64 jitter_rng(sc.seed);
  const auto jitter_ns = static_cast<double>(to_ns(sc.jitter_ms * 1e-3));
  std::vector<std::array<FaultState, kInputMessageCount>> fault_state(sc.faults.size());

  for (int mi = 0; mi < kInputMessageCount; ++mi) {
    const can::MessageId m = can::kCyclicInputMessages[static_cast<std::size_t>(mi)];
    const can::MessageDescriptor& desc = can::message(m);
    const auto period_ns = static_cast<std::int64_t>(std::llround(1e9 / rates[static_cast<std::size_t>(mi)]));
    std::uint8_t counter = 0;
    Kinematics kin(sc);
    sent[static_cast<std::size_t>(mi)].first = frames.size();
    for (std::int64_t k = 0;; ++k) {
      const std::int64_t rel_ns = kOffset_ns[static_cast<std::size_t>(mi)] + k * period_ns;
      if (rel_ns > duration_ns) break;
      const double t_s = static_cast<double>(rel_ns) * 1e-9;
      bool silent = false;
      for (const Fault& f : sc.faults) silent = silent || (f.kind == FaultKind::stale && has(f, m) && covers(f, t_s));
      if (silent) continue;  // the sender is silent: no frame, no counter step

      std::uint8_t c = counter;
      bool advance = true;
      for (std::size_t fi = 0; fi < sc.faults.size(); ++fi) {
        const Fault& f = sc.faults[fi];
        if (!has(f, m)) continue;
        FaultState& st = fault_state[fi][static_cast<std::size_t>(mi)];
        if (f.kind == FaultKind::jump_counter && !st.jumped && t_s >= f.start_s) {
          st.jumped = true;
          c = static_cast<std::uint8_t>((c + f.jump) % can::kCounterModulo);
        }
        if (f.kind == FaultKind::freeze_counter && covers(f, t_s)) {
          // The first frame of the window still counts on; the rest repeat its counter, and
          // after the window the sequence resumes right after it.
          if (st.frozen) {
            c = *st.frozen;
            advance = false;
          } else {
            st.frozen = c;
          }
        }
      }
      counter = advance ? static_cast<std::uint8_t>((c + 1U) % can::kCounterModulo) : counter;

      kin.seek(static_cast<std::size_t>(rel_ns / kGridStep_ns));
      const double s = kin.distance_m();
      can::CanFrame frame;
      switch (m) {
        case can::MessageId::vehicle_motion:
          frame = can::encode(can::VehicleMotion{model::mps_to_kmh(kin.speed_mps()), kin.accel_mps2(), true, c}).frame;
          break;
        case can::MessageId::track_geometry: {
          TrackAt g = route.at(s);
          if (irregularity) {
            // Measured geometry: the design curvature plus the alignment's curvature; the
            // cross level adds to the cant in curves (outer rail minus inner rail). On straight
            // track the unsigned TG_CantMm cannot carry it.
            const double h = kAlignmentChord_m;
            g.curvature_per_m +=
                (alignment_m(s + h) - 2.0 * alignment_m(s) + alignment_m(std::max(0.0, s - h))) / (h * h);
            const double curve = route.at(s).curvature_per_m;
            if (curve != 0.0) {
              const track::TrackIrregularity::Sample x = irregularity->sample(s);
              const double left_minus_right_m = x.value_m[track::TrackIrregularity::left_vertical] -
                                                x.value_m[track::TrackIrregularity::right_vertical];
              const double outer_minus_inner_m = curve > 0.0 ? -left_minus_right_m : left_minus_right_m;
              g.cant_mm = std::max(0.0, g.cant_mm + 1000.0 * outer_minus_inner_m);
            }
          }
          frame = can::encode(can::TrackGeometry{g.curvature_per_m, g.cant_mm, true, c}).frame;
          break;
        }
        case can::MessageId::track_preview: {
          const PreviewAt p = route.preview(s);
          frame = can::encode(can::TrackPreview{std::min(p.distance_m, kMaxPreviewDistance_m), p.curvature_per_m,
                                                std::min(p.cant_mm, 255.0), c})
                      .frame;
          break;
        }
        default: break;  // not an input
      }
      bool dropped = false;
      for (std::size_t fi = 0; fi < sc.faults.size(); ++fi) {
        const Fault& f = sc.faults[fi];
        if (!has(f, m) || !covers(f, t_s)) continue;
        if (f.kind == FaultKind::out_of_range) set_raw(frame, desc, f.signal, f.raw.value_or(0));
        if (f.kind == FaultKind::crc && f.rate_hz <= 0.0) corrupt_crc(frame);
        if (f.kind == FaultKind::drop) {
          FaultState& st = fault_state[fi][static_cast<std::size_t>(mi)];
          dropped = dropped || st.index % f.every_n == 0;
          ++st.index;
        }
      }
      if (dropped) continue;
      std::int64_t t_ns = kGeneratedStart_ns + rel_ns;
      if (jitter_ns > 0.0 && !(mi == 0 && k == 0)) {
        const double u = static_cast<double>(jitter_rng() >> 11) * 0x1.0p-53;  // [0, 1)
        t_ns += static_cast<std::int64_t>(u * jitter_ns);
      }
      frames.push_back(candump::from_can_frame(frame, t_ns, iface));
    }
    sent[static_cast<std::size_t>(mi)].second = frames.size();
  }

  for (const Fault& f : sc.faults) {
    const std::int64_t start_ns = kGeneratedStart_ns + to_ns(f.start_s);
    switch (f.kind) {
      case FaultKind::crc:
      case FaultKind::unknown_ids: {
        if (f.rate_hz <= 0.0) break;
        const std::int64_t period_ns = storm_period_ns(f.rate_hz);
        const std::int64_t end_ns = kGeneratedStart_ns + std::min(to_ns(f.end_s), duration_ns);
        std::size_t n = 0;
        // Half a period in, so storm frames do not share timestamps with the periodic ones.
        for (std::int64_t t = start_ns + period_ns / 2; t < end_ns; t += period_ns, ++n) {
          if (f.kind == FaultKind::unknown_ids) {
            can::CanFrame u{.id = f.ids[n % f.ids.size()], .dlc = 8, .data = {}};
            u.data[0] = static_cast<std::uint8_t>(n & 0xFFU);
            frames.push_back(candump::from_can_frame(u, t, iface));
            continue;
          }
          // A corrupted copy of the message's latest frame.
          const auto mi = static_cast<std::size_t>(
              can::cyclic_input_index(static_cast<std::uint32_t>(f.messages[n % f.messages.size()])));
          const auto [first, last] = sent[mi];
          if (first == last) continue;
          const auto begin = frames.begin() + static_cast<std::ptrdiff_t>(first);
          const auto end = frames.begin() + static_cast<std::ptrdiff_t>(last);
          const auto it = std::upper_bound(
              begin, end, t, [](std::int64_t tt, const candump::LoggedFrame& x) { return tt < x.time_ns; });
          candump::LoggedFrame bad = it == begin ? *begin : *(it - 1);
          bad.time_ns = t;
          bad.data[0] = static_cast<std::uint8_t>(bad.data[0] ^ 0xA5U);
          frames.push_back(bad);
        }
        break;
      }
      case FaultKind::bus_off: frames.push_back(error_frame(start_ns, iface, kCanErrBusOff, 0)); break;
      case FaultKind::error_passive:
        frames.push_back(error_frame(start_ns, iface, kCanErrCrtl, kCanErrCrtlRxPassive | kCanErrCrtlTxPassive));
        break;
      case FaultKind::restart: frames.push_back(error_frame(start_ns, iface, kCanErrRestarted, 0)); break;
      default: break;
    }
  }
  std::stable_sort(frames.begin(), frames.end(),
                   [](const candump::LoggedFrame& a, const candump::LoggedFrame& b) { return a.time_ns < b.time_ns; });
  result.inputs.actions = bus_actions(sc, kGeneratedStart_ns);
  result.ok = true;
  return result;
}

}  // namespace derail::hil
