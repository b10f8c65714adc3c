#pragma once
// One channel of a two-channel pair on a CAN bus (docs/safety.md): the pair's roles (channel_pair.hpp)
// with the monitor's CAN edges, run by the same loop body as a monitor alone (LoopCore).
//   Frames in: the other channel's check frames are assembled into its records; an input frame is
//   decoded and waits for its tick (a refused one waits as a refusal); anything else (the master's
//   outputs, this channel's own records) is not an input of a paired channel, as a bus filter
//   drops it, so that both channels consume the same whatever their transports let through.
//   Records whole (DDS) are taken as the assembled ones are.
//   Frames out: the master sends the monitor's output frames and its record of each tick; the
//   checker sends only its records (two nodes never send one id). The records a tick sends are
//   also kept as values (records_sent()) for a transport that carries them whole: one decision,
//   whatever carries them, so a record CAN could not carry is not sent on DDS either. A channel that found the pair
//   failed sends its record of that tick and none after: the other sees the difference in it, or
//   finds the records missing within its limit, even if its own comparison saw nothing.
// The checker runs a master record's tick once the inputs it names have arrived, or a period
// after the record came (a transport that does not keep the order of inputs and records).
// Freestanding: no heap, no exceptions.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <tuple>

#include "derail/monitor/can_input_edge.hpp"
#include "derail/monitor/can_output_schedule.hpp"
#include "derail/monitor/channel_pair.hpp"
#include "derail/monitor/check_frames.hpp"
#include "derail/monitor/loop_core.hpp"
#include "derail/monitor/pair_role.hpp"

namespace derail::monitor {

struct PairedCanCounters {
  std::uint64_t records_received = 0;  // the other channel's complete records (CAN) or records (DDS)
  std::uint64_t records_sent = 0;
  std::uint64_t records_not_sent = 0;  // more inputs in a tick than a record counts, or no room
  std::uint64_t not_inputs = 0;        // frames neither an input nor the other's record, dropped
};

class PairedCanMonitor : public LoopCore {
 public:
  void receive(const can::CanFrame& frame, std::int64_t rx_ns) override;
  void receive(const InputSample& sample, std::int64_t rx_ns) override;
  void receive(const ChannelCheck& record, std::int64_t rx_ns) override;
  void set_runtime_status(const RuntimeStatus& s) override { monitor_.set_runtime_status(s); }
  const TickReport& report() const override { return report_; }
  const MonitorCounters& counters() const override { return monitor_.counters(); }
  std::span<const ChannelCheck> records_sent() const override { return {sent_.data(), sent_count_}; }

  // The records a period sends at most: as many as a tick's CAN frames hold (a checker catching
  // up may run more ticks in a period; the records beyond are not sent, and counted).
  static constexpr std::size_t kRecordsPerPeriod =
      std::tuple_size_v<decltype(TickFrames::frame)> / std::tuple_size_v<decltype(CheckFrames::frames)>;

  PairRole role() const { return role_; }
  const PairVerdict& verdict() const { return channel().verdict(); }
  const PairedCanCounters& pair_counters() const { return pair_counters_; }
  const CheckFrameAssembler& assembler() const { return assembler_; }
  const Monitor& monitor() const { return monitor_; }

 protected:
  PairedCanMonitor(const MonitorSettings& settings, const CurvingMap* map, PairRole role);
  PairedCanMonitor(const PairedCanMonitor&) = delete;
  PairedCanMonitor& operator=(const PairedCanMonitor&) = delete;
  ~PairedCanMonitor() = default;

  virtual PairedChannel& channel() = 0;
  virtual const PairedChannel& channel() const = 0;
  // A complete record of the other channel.
  virtual void on_record(const ChannelCheck& record) = 0;
  // This channel's record of its last tick into `out` and records_sent(), unless the pair has failed.
  void send_record(TickFrames& out);
  // A tick's start: no records sent yet.
  void begin_sending() { sent_count_ = 0; }

  Monitor monitor_;
  CanInputEdge input_;
  CanOutputSchedule output_;
  CheckFrameAssembler assembler_;
  PairRole role_;
  InputSample sample_;
  TickReport report_;
  PairedCanCounters pair_counters_;
  std::array<ChannelCheck, kRecordsPerPeriod> sent_{};
  std::size_t sent_count_ = 0;
};

class CanMasterMonitor final : public PairedCanMonitor {
 public:
  // `map` may be null (no prediction ahead); it must outlive the monitor.
  CanMasterMonitor(const MonitorSettings& settings, const CurvingMap* map, const CrossCheckConfig& config = {})
      : PairedCanMonitor(settings, map, PairRole::master), channel_(monitor_, config), config_(config) {}
  static constexpr std::size_t kHeardRecords = 64;  // > kMaxMissingPeriods; more is refused

  // One tick of the master at its tick number's time (whatever now_ns reads), then the checker's
  // records heard since the last (a record of this very tick, heard at its time in a replayed log,
  // is compared too): its outputs and its record.
  const TickReport& tick(std::int64_t now_ns, TickFrames& out) override;

 private:
  PairedChannel& channel() override { return channel_; }
  const PairedChannel& channel() const override { return channel_; }
  void on_record(const ChannelCheck& record) override;

  MasterChannel channel_;
  CrossCheckConfig config_;
  std::array<ChannelCheck, kHeardRecords> heard_{};
  std::size_t heard_count_ = 0;
};

class CanCheckerMonitor final : public PairedCanMonitor {
 public:
  static constexpr std::size_t kWaitingRecords = 64;  // > kMaxMissingPeriods; more is refused

  CanCheckerMonitor(const MonitorSettings& settings, const CurvingMap* map, const CrossCheckConfig& config = {})
      : PairedCanMonitor(settings, map, PairRole::checker), channel_(monitor_, config), config_(config) {}
  // One period of the checker: the master's ticks whose records came, each with its record out;
  // the report of the last with the pair's verdict on it.
  const TickReport& tick(std::int64_t now_ns, TickFrames& out) override;

 private:
  struct Waiting {
    ChannelCheck record;
    std::uint32_t periods = 0;  // periods it has waited for its inputs
  };
  PairedChannel& channel() override { return channel_; }
  const PairedChannel& channel() const override { return channel_; }
  void on_record(const ChannelCheck& record) override;

  CheckerChannel channel_;
  CrossCheckConfig config_;
  std::array<Waiting, kWaitingRecords> waiting_{};
  std::size_t waiting_count_ = 0;
};

}  // namespace derail::monitor
