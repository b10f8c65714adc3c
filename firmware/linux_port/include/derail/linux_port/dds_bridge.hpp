#pragma once
// The DDS side of `derail monitor --dds`: an I/O thread between Cyclone DDS and the 200 Hz
// thread. dds_take/dds_write (which may allocate or block inside Cyclone) run only on that I/O
// thread; the 200 Hz thread only calls the noexcept ring operations below (lock-free SpscRing,
// inline storage: no lock, no heap, no blocking).
//
// Input: each derail_track_input sample becomes the core's InputSample (dds_samples.hpp), which
// the monitor judges as it judges a CAN frame's (ranges, validity, staleness).
// Input lost: the reader's input_state() (no writer, incompatible QoS, waiting for the first
// sample, deadline missed) is kept in an atomic that the 200 Hz thread reads for
// RuntimeStatus::dds_input_lost (DS_Flags bit 7).
// Output: the 200 Hz thread pushes each tick's samples, made from its report (DdsOutputTick);
// the I/O thread publishes derail_status every tick, derail_alert and derail_health when due
// (adding the DDS input-lost count to the health).
// A paired channel without CAN (open_pair): the 200 Hz thread pushes the records it sends, the
// I/O thread writes them on its own role's topic, and takes the other role's records into a ring
// the 200 Hz thread pops. A lost peer (no writer, deadline missed) is counted by the pair's
// reader and left to the pair's missing-record limit: it is not the input lost.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <thread>

#include "derail/dds/domain.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/reader.hpp"
#include "derail/dds/topic_types.hpp"
#include "derail/dds/writer.hpp"
#include "derail/monitor/channel_check.hpp"
#include "derail/monitor/input_sample.hpp"
#include "derail/monitor/pair_role.hpp"
#include "derail/ring/spsc_ring.hpp"

namespace derail::linux_port {

// One tick's outputs as the 200 Hz thread hands them to the I/O thread.
struct DdsOutputTick {
  dds::DerailmentStatus status{};
  bool alert_due = false;
  dds::DerailmentAlert alert{};
  bool health_due = false;
  dds::MonitorHealth health{};
};

struct DdsBridgeCounters {
  std::uint64_t inputs_taken = 0;          // TrackInput samples taken from DDS
  std::uint64_t inputs_dropped = 0;        // input ring full (the 200 Hz thread is behind)
  std::uint64_t output_ticks_dropped = 0;  // output ring full (the I/O thread is behind)
  std::uint64_t status_written = 0;
  std::uint64_t alerts_written = 0;
  std::uint64_t health_written = 0;
  std::uint64_t write_failures = 0;
  std::uint64_t records_written = 0;  // this channel's records written on its topic
  std::uint64_t records_read = 0;     // the other channel's records taken from its topic
  std::uint64_t records_dropped = 0;  // a record ring full, either way (a thread is behind)
  std::uint64_t record_write_failures = 0;
};

class DdsBridge {
 public:
  // 100 Hz input and a 5 ms consumer: a few samples are in flight at most.
  static constexpr std::size_t kInputRing = 16;
  // 200 Hz producer, 1 ms consumer poll: 32 ticks = 160 ms of slack.
  static constexpr std::size_t kOutputRing = 32;
  // A record a period (a checker catching up: a few), 1 ms I/O poll: 80 ms of records in, 32
  // periods' worth out.
  static constexpr std::size_t kRecordRingIn = 16;
  static constexpr std::size_t kRecordRingOut = 32;

  DdsBridge() = default;
  ~DdsBridge() { stop(); }
  DdsBridge(const DdsBridge&) = delete;
  DdsBridge& operator=(const DdsBridge&) = delete;

  // Creates the participant, the derail_track_input reader (when take_inputs) and the three
  // output writers (when publish_outputs: not for a pair's checker, which as on CAN tells the
  // train nothing) in `domain` (which must stay open while the bridge runs), under `naming`.
  dds::DdsStatus open(const dds::Domain& domain, dds::Naming naming = dds::Naming::native, bool take_inputs = true,
                      bool publish_outputs = true);
  // After open, before start: the records of the channel of `role` (its own topic written, the
  // other's read; dds_samples.hpp check_topic).
  dds::DdsStatus open_pair(monitor::PairRole role);
  // Starts / stops (joins) the I/O thread; stop() also deletes the DDS entities.
  void start();
  void stop();

  // ---- the 200 Hz thread (consumer of inputs, producer of outputs): lock-free, no heap ----
  bool pop_input(monitor::InputSample& sample) noexcept { return inputs_.try_pop(sample); }
  bool push_outputs(const DdsOutputTick& tick) noexcept {
    if (outputs_.try_push(tick)) return true;
    output_ticks_dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  // The reader's verdict at the I/O thread's last poll (true before the first poll).
  bool input_lost() const noexcept { return input_lost_.load(std::memory_order_acquire); }
  // A paired channel's records: the other's in, this channel's out (false: none / ring full, counted).
  bool pop_record(monitor::ChannelCheck& record) noexcept { return records_in_.try_pop(record); }
  bool push_record(const monitor::ChannelCheck& record) noexcept {
    if (records_out_.try_push(record)) return true;
    records_dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }

  // ---- any thread ----
  DdsBridgeCounters counters() const;
  dds::ReaderCounters reader_counters() const { return reader_.counters(); }
  bool takes_inputs() const { return take_inputs_; }
  bool publishes_outputs() const { return publish_outputs_; }
  bool paired() const { return paired_; }
  // The other channel's writer as this channel's reader of its records sees it.
  dds::ReaderCounters pair_reader_counters() const { return check_reader_.counters(); }
  // The other channel's reader of this channel's records has matched (a record written now reaches it).
  bool record_reader_matched() const { return paired_ && check_writer_.counters().readers_matched > 0; }

 private:
  void run();
  void poll_inputs();
  void publish_outputs();
  void publish_tick(const DdsOutputTick& tick);
  void poll_records();
  void publish_records();

  dds::Participant participant_;
  dds::Reader<dds::TrackInput> reader_;
  dds::Writer<dds::DerailmentStatus> status_writer_;
  dds::Writer<dds::DerailmentAlert> alert_writer_;
  dds::Writer<dds::MonitorHealth> health_writer_;
  dds::Reader<dds::ChannelCheck> check_reader_;
  dds::Writer<dds::ChannelCheck> check_writer_;
  bool take_inputs_ = true;
  bool publish_outputs_ = true;
  bool paired_ = false;

  ring::SpscRing<monitor::InputSample, kInputRing> inputs_;
  ring::SpscRing<DdsOutputTick, kOutputRing> outputs_;
  ring::SpscRing<monitor::ChannelCheck, kRecordRingIn> records_in_;
  ring::SpscRing<monitor::ChannelCheck, kRecordRingOut> records_out_;
  std::atomic<bool> input_lost_{true};
  std::atomic<bool> stop_{false};
  std::thread thread_;

  std::atomic<std::uint64_t> inputs_taken_{0}, inputs_dropped_{0}, output_ticks_dropped_{0}, status_written_{0},
      alerts_written_{0}, health_written_{0}, write_failures_{0}, records_written_{0}, records_read_{0},
      records_dropped_{0}, record_write_failures_{0};
};

}  // namespace derail::linux_port
