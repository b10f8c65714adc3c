#include "derail/vector_log/asc_writer.hpp"

#include <cstdio>

#include "derail/candump/frame_check.hpp"
#include "derail/candump/line_parser.hpp"
#include "derail/files/atomic_file.hpp"
#include "derail/vector_log/vector_time.hpp"

namespace derail::vector_log {
namespace {

constexpr std::int64_t kNsPerSecond = 1'000'000'000;

// canN -> N + 1 (python-can's channel2int + 1), a name without a trailing number -> 1.
unsigned channel_of(const candump::InterfaceName& iface) {
  const std::string_view name = iface.view();
  std::size_t i = name.size();
  while (i > 0 && name[i - 1] >= '0' && name[i - 1] <= '9') --i;
  if (i == name.size() || name.size() - i > 4) return 1;
  unsigned n = 0;
  for (std::size_t k = i; k < name.size(); ++k) n = n * 10 + static_cast<unsigned>(name[k] - '0');
  return n + 1;
}

// `   0.000137`: seconds right-aligned in 4 columns, microseconds truncated.
void append_time(std::int64_t rel_ns, std::string& out) {
  char text[40];
  const int n = std::snprintf(text, sizeof text, "%4lld.%06lld", static_cast<long long>(rel_ns / kNsPerSecond),
                              static_cast<long long>(rel_ns % kNsPerSecond / 1000));
  out.append(text, static_cast<std::size_t>(n));
}

}  // namespace

std::int64_t asc_start_ns(std::int64_t first_frame_ns) {
  return first_frame_ns - ((first_frame_ns % kNsPerSecond) + kNsPerSecond) % kNsPerSecond;
}

std::string asc_header(std::int64_t first_frame_ns) {
  const std::string date = format_vector_date(asc_start_ns(first_frame_ns));
  return "date " + date + "\nbase hex  timestamps absolute\ninternal events logged\nBegin Triggerblock " + date +
         "\n   0.000000 Start of measurement\n";
}

std::string append_asc_line(const candump::LoggedFrame& f, std::int64_t start_ns, std::string& out) {
  if (const candump::FrameError e = candump::check_frame(f); e != candump::FrameError::none) {
    return std::string(candump::to_string(e));
  }
  if (f.fd) return "CAN FD frames are not written to ASC logs";
  if (f.time_ns < start_ns) return "stamped before the measurement's start";
  append_time(f.time_ns - start_ns, out);
  char text[96];
  const unsigned ch = channel_of(f.iface);
  if (f.kind == candump::FrameKind::error) {
    const int n = std::snprintf(text, sizeof text, " %u  ErrorFrame\n", ch);
    out.append(text, static_cast<std::size_t>(n));
    return "";
  }
  char id[16];
  (void)std::snprintf(id, sizeof id, "%X%s", f.id, f.extended ? "x" : "");
  const bool remote = f.kind == candump::FrameKind::remote;
  const unsigned dlc = f.raw_dlc != 0 ? f.raw_dlc : f.len;
  const int n = std::snprintf(text, sizeof text, " %u  %-15s %-4s %c %X", ch, id,
                              f.direction == candump::Direction::tx ? "Tx" : "Rx", remote ? 'r' : 'd', dlc);
  out.append(text, static_cast<std::size_t>(n));
  for (std::size_t i = 0; !remote && i < f.len; ++i) {
    (void)std::snprintf(text, sizeof text, " %02X", f.data[i]);
    out.append(text, 3);
  }
  out.push_back('\n');
  return "";
}

std::string write_asc_atomically(const std::string& path, std::span<const candump::LoggedFrame> frames,
                                 const std::vector<std::string>& inputs) {
  const std::int64_t start = frames.empty() ? 0 : asc_start_ns(frames.front().time_ns);
  std::string text = asc_header(frames.empty() ? 0 : frames.front().time_ns);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (const std::string e = append_asc_line(frames[i], start, text); !e.empty()) {
      std::string error = path;
      error += ": frame " + std::to_string(i + 1);
      error += ": ";
      error += e;
      return error;
    }
  }
  text += kAscFooter;
  return files::write_file_atomically(path, text, inputs);
}

bool CandumpToAsc::emit(std::string_view line) {
  const candump::LineParse parsed = candump::parse_line(line);
  if (parsed.kind == candump::LineKind::ignored) return true;
  if (parsed.kind != candump::LineKind::frame) {
    error_ = "not a candump line: " + std::string(candump::to_string(parsed.error));
    return false;
  }
  if (!started_) {
    text_ += asc_header(parsed.frame.time_ns);
    start_ns_ = asc_start_ns(parsed.frame.time_ns);
    started_ = true;
  }
  if (std::string e = append_asc_line(parsed.frame, start_ns_, text_); !e.empty()) {
    error_ = std::move(e);
    return false;
  }
  return true;
}

bool CandumpToAsc::write(std::string_view text) {
  if (!error_.empty()) return false;
  text_.clear();
  for (;;) {
    const std::size_t nl = text.find('\n');
    if (nl == std::string_view::npos) break;
    bool ok = true;
    if (partial_.empty()) {
      ok = emit(text.substr(0, nl));
    } else {
      partial_.append(text.substr(0, nl));
      ok = emit(partial_);
      partial_.clear();
    }
    if (!ok) return false;
    text.remove_prefix(nl + 1);
  }
  partial_.append(text);
  if (!text_.empty() && !put_(context_, text_)) {
    error_ = "cannot write";
    return false;
  }
  return true;
}

bool CandumpToAsc::finish() {
  if (!error_.empty()) return false;
  text_.clear();
  if (!partial_.empty() && !emit(partial_)) return false;
  partial_.clear();
  if (!started_) text_ += asc_header(0);
  text_ += kAscFooter;
  if (!put_(context_, text_)) {
    error_ = "cannot write";
    return false;
  }
  return true;
}

}  // namespace derail::vector_log
