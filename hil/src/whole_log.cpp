// load_whole_log: see whole_log.hpp.
#include "derail/hil/whole_log.hpp"

#include <fmt/format.h>

#include "derail/candump/log_reader.hpp"

namespace derail::hil {

WholeLog load_whole_log(const std::string& path, std::size_t max_frames, const char* what) {
  WholeLog log;
  candump::LogReader::OpenResult opened = candump::LogReader::open(path);
  if (!opened.ok()) {
    log.error = fmt::format("{}: {}", path, opened.error);
    return log;
  }
  for (;;) {
    candump::ReadStep step = opened.reader->next();
    if (step.status == candump::ReadStatus::frame) {
      if (log.frames.size() >= max_frames) {
        log.frames = {};
        log.error = fmt::format("{}: more than {} frames: a {} is held whole for the evaluation, at most {} frames",
                                path, max_frames, what, max_frames);
        return log;
      }
      log.frames.push_back(step.frame);
    } else if (step.status == candump::ReadStatus::line_error) {
      log.frames = {};
      log.error = fmt::format("{}: {}", path, step.line_error.message());
      return log;
    } else {
      if (step.status == candump::ReadStatus::io_error) {
        log.frames = {};
        log.error = fmt::format("{}: {}", path, step.io_message);
      }
      return log;
    }
  }
}

}  // namespace derail::hil
