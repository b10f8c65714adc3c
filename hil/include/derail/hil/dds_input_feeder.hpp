#pragma once
// Feeds a log's CAN input frames to the monitor over DDS instead (run_live's dds_inputs).
//
// Each input frame (VehicleMotion 0x110, TrackGeometry 0x120, TrackPreview 0x121) is decoded
// with the monitor's own E2E checks (can::InputDecoder) and becomes one TrackInput sample,
// published at the frame's time, carrying the latest accepted value of all three messages
// (io/dds can_conversion: to_dds). Fields not received yet go with valid = false. An input
// frame the monitor would reject (bad CRC, counter, range) has no DDS form: it is dropped and
// counted. Every other frame (error frames, ids outside the input set) stays on CAN.
// The samples are built in prepare(); publish() only writes (from the replay loop).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "derail/candump/logged_frame.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/topic_types.hpp"
#include "derail/dds/writer.hpp"
#include "derail/hil/bus_replayer.hpp"

namespace derail::hil {

struct DdsFeedPlan {
  std::vector<FrameRoute> routes;           // per frame
  std::vector<dds::TrackInput> samples;     // per frame (meaningful where routes[k] == dds)
  std::uint64_t input_frames = 0;           // frames with an input id
  std::uint64_t rejected_input_frames = 0;  // of those, rejected by the decoder: dropped
};

// Pure: the routes and samples of a log (no DDS needed; unit-tested).
DdsFeedPlan plan_dds_feed(std::span<const candump::LoggedFrame> frames);

class DdsInputFeeder final : public DdsSampleSink {
 public:
  void prepare(std::span<const candump::LoggedFrame> frames) { plan_ = plan_dds_feed(frames); }
  // A writer of derail_track_input in the participant's domain.
  dds::DdsStatus open(const dds::Participant& participant) { return writer_.open(participant); }
  std::uint32_t readers_matched() const { return writer_.counters().readers_matched; }

  FrameRoute route(std::size_t frame_index) const noexcept override;
  bool publish(std::size_t frame_index, std::int64_t now_monotonic_ns) noexcept override;

  const DdsFeedPlan& plan() const { return plan_; }
  dds::WriterCounters writer_counters() const { return writer_.counters(); }

 private:
  DdsFeedPlan plan_;
  dds::Writer<dds::TrackInput> writer_;
};

}  // namespace derail::hil
