#include "derail/monitor/can_input_edge.hpp"

#include "derail/model/physical_constants.hpp"

namespace derail::monitor {

CanInput CanInputEdge::decode(const can::CanFrame& frame, InputSample& s) {
  s = InputSample{};
  const can::InputDecodeResult r = decoder_.decode(frame, decoded_);
  if (r.not_an_input) return CanInput::not_an_input;
  if (!r.result.accepted()) return CanInput::rejected;
  switch (*r.message) {  // an accepted frame is an input
    case can::MessageId::vehicle_motion: {
      const can::VehicleMotion& m = decoded_.motion;
      s.motion = MotionInput{model::kmh_to_mps(m.speed_kmh), m.accel_mps2, m.valid};
      break;
    }
    case can::MessageId::track_geometry: {
      const can::TrackGeometry& g = decoded_.geometry;
      s.geometry = GeometryInput{g.curvature_per_m, g.cant_mm * 1e-3, g.valid};
      break;
    }
    case can::MessageId::track_preview: {
      const can::TrackPreview& p = decoded_.preview;
      s.preview = PreviewInputSample{p.distance_m, p.curvature_per_m, p.cant_mm * 1e-3};
      break;
    }
    case can::MessageId::track_quality: s.quality = decoded_.quality.quality_class; break;
    default: break;
  }
  return CanInput::sample;
}

}  // namespace derail::monitor
