#pragma once
// Input logs for the replay tests, written as candump -l writes them: VehicleMotion at 100 Hz,
// TrackGeometry at 20 Hz and TrackPreview at 10 Hz, E2E-correct, straight track at 200 km/h.
#include <cstdint>
#include <cstdio>
#include <string>

#include "derail/can/message_codec.hpp"
#include "derail/can/messages.hpp"
#include "derail/candump/can_frame_conversion.hpp"
#include "derail/candump/line_format.hpp"

namespace derail::test {

// `seconds` of inputs from t = 1000 s; the text of the log.
inline std::string recorded_inputs(double seconds, double speed_kmh = 200.0) {
  can::E2eCounter vm, tg, tp;
  candump::InterfaceName can0;
  can0.assign("can0");
  std::string text;
  char line[candump::kMaxFormattedLineLength];
  const auto add = [&](const can::CanFrame& f, std::int64_t t_ns) {
    const candump::FormattedLine l =
        candump::format_line(candump::from_can_frame(f, t_ns, can0), candump::TimestampPrecision::microseconds, line);
    text.append(line, l.size);
  };
  const long ticks = static_cast<long>(seconds * 100.0);
  for (long k = 0; k < ticks; ++k) {
    const std::int64_t t_ns = 1'000'000'000'000LL + k * 10'000'000LL;
    add(can::encode(can::VehicleMotion{speed_kmh, 0.0, true, vm.next()}).frame, t_ns);
    if (k % 5 == 0) add(can::encode(can::TrackGeometry{0.0, 0.0, true, tg.next()}).frame, t_ns + 1'000'000);
    if (k % 10 == 0) add(can::encode(can::TrackPreview{30000.0, 0.0, 0.0, tp.next()}).frame, t_ns + 2'000'000);
  }
  return text;
}

inline void write_text(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return;
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
}

}  // namespace derail::test
