#pragma once
// What a Vector log reader yields: the next frame, the end, or the error that ends the read,
// worded with where it is in the file ("line 12: ...", "byte 4096: ...").
#include <cstdint>
#include <string>

#include "derail/candump/logged_frame.hpp"

namespace derail::vector_log {

struct FrameStep {
  enum class Status : std::uint8_t { frame, end, error } status = Status::end;
  candump::LoggedFrame frame;  // status == frame
  std::string error;           // status == error: the place and the reason, without the file name
};

}  // namespace derail::vector_log
