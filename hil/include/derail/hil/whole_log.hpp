#pragma once
// The logs the harness needs whole, in memory, bounded: a scenario's input and the monitor's
// output, which the evaluation (expectations.hpp) and the report's plot take as frame vectors.
// A log over its limit is refused, naming the file and the limit, instead of filling the memory.
// Logs only replayed or recorded (`derail-hil replay`, run_live's recording) are streamed
// instead (bus_replayer.hpp, bus_recorder.hpp), in memory independent of their length.
#include <cstddef>
#include <string>
#include <vector>

#include "derail/candump/logged_frame.hpp"
#include "derail/hil/input_generator.hpp"

namespace derail::hil {

// A scenario's input: as many frames as the generator makes at most (an hour at the default
// rates; ~104 MB as LoggedFrames).
inline constexpr std::size_t kMaxWholeInputFrames = kMaxGeneratedFrames;
// The monitor's output over a scenario: ~1 200 frames a second (200 Hz ticks, ~6 frames each),
// so an hour of the longest scenario (duration_s 3600) and its tail; ~470 MB as LoggedFrames.
inline constexpr std::size_t kMaxWholeOutputFrames = 4'500'000;

struct WholeLog {
  std::vector<candump::LoggedFrame> frames;
  std::string error;  // "<path>: line N: <reason>", "<path>: more than N frames ...", ...
  bool ok() const { return error.empty(); }
};

// Reads `path` (the readers' clock rule: a backward timestamp is an error, gaps over an hour
// shortened) up to its first error; `what` names the log in the refusal ("scenario input").
WholeLog load_whole_log(const std::string& path, std::size_t max_frames, const char* what);

}  // namespace derail::hil
