// load_whole_log: see whole_log.hpp.
#include "derail/hil/whole_log.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <memory>

#include "derail/candump/frame_stream.hpp"
#include "derail/vector_log/log_input.hpp"

namespace derail::hil {
namespace {

constexpr std::size_t kReadBufferSize = std::size_t{64} * 1024;

}  // namespace

WholeLog load_whole_log(const std::string& path, std::size_t max_frames, const char* what) {
  WholeLog log;
  // A candump, ASC or BLF log by its extension, through the readers' one stream and clock rule.
  vector_log::OpenedLog opened = vector_log::open_log(path);
  if (!opened.ok()) {
    log.error = fmt::format("{}: {}", path, opened.error);
    return log;
  }
  const std::unique_ptr<char[]> buffer(new char[kReadBufferSize]);
  candump::FrameStream stream(*opened.log, buffer.get(), kReadBufferSize);
  for (;;) {
    const candump::StreamStep step = stream.next();
    if (step.status == candump::StreamStatus::frame) {
      if (log.frames.size() >= max_frames) {
        log.frames = {};
        log.error = fmt::format("{}: more than {} frames: a {} is held whole for the evaluation, at most {} frames",
                                path, max_frames, what, max_frames);
        return log;
      }
      log.frames.push_back(step.frame);
    } else if (step.status == candump::StreamStatus::line_error) {
      log.frames = {};
      log.error = fmt::format("{}: line {}: {}", path, step.line, candump::to_string(step.error));
      return log;
    } else {
      if (step.status == candump::StreamStatus::io_error) {
        log.frames = {};
        log.error = opened.log->error().empty()
                        ? fmt::format("{}: read error after line {}: {}", path, step.line, std::strerror(errno))
                        : fmt::format("{}: {}", path, opened.log->error());
      }
      return log;
    }
  }
}

}  // namespace derail::hil
