#include "derail/tools/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <utility>

namespace derail::tools {

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) seconds = 0.0;
  const auto s = static_cast<long long>(std::llround(seconds));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

std::string progress_text(std::string_view label, long done, long total, double elapsed_s) {
  const long shown_total = total > 0 ? total : 0;
  const long d = done < 0 ? 0 : (done > shown_total ? shown_total : done);
  const int percent = shown_total > 0 ? static_cast<int>(100 * d / shown_total) : 100;
  std::string left;
  if (d >= shown_total)
    left = "done";
  else if (d == 0)
    left = "estimating the time left";
  else
    left = fmt::format("about {} left",
                       clock_text(elapsed_s / static_cast<double>(d) * static_cast<double>(shown_total - d)));
  return fmt::format("{}: {}/{} ({} %), {} elapsed, {}", label, d, shown_total, percent, clock_text(elapsed_s), left);
}

bool progress_wanted(std::FILE* err, bool quiet) { return !quiet && err != nullptr && isatty(fileno(err)) == 1; }

ProgressReporter::ProgressReporter(std::FILE* err, std::string label, long total, bool enabled, Style style)
    : err_(err),
      label_(std::move(label)),
      total_(total),
      enabled_(enabled && err != nullptr),
      style_(style),
      start_(std::chrono::steady_clock::now()) {
  if (enabled_ && style_ == Style::in_place) {
    std::lock_guard<std::mutex> lock(mutex_);
    show_locked(true);
  }
}

ProgressReporter::~ProgressReporter() { finish(); }

void ProgressReporter::step() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  show_locked(done_ >= total_);
}

void ProgressReporter::update(long done) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (done > done_) done_ = done;
  show_locked(done_ >= total_);
}

long ProgressReporter::done() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

void ProgressReporter::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  if (enabled_ && style_ == Style::in_place && shown_) {
    show_locked(true);
    std::fputc('\n', err_);
    std::fflush(err_);
  }
  finished_ = true;
}

void ProgressReporter::show_locked(bool force) {
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (style_ == Style::in_place && !force && shown_ &&
      std::chrono::duration<double>(now - last_shown_).count() < kMinInterval_s)
    return;
  const std::string text = progress_text(label_, done_, total_, std::chrono::duration<double>(now - start_).count());
  // In place: back to the line's start, the text, the rest of the line cleared (ANSI EL).
  if (style_ == Style::in_place)
    fmt::print(err_, "\r{}\x1b[K", text);
  else
    fmt::print(err_, "{}\n", text);
  std::fflush(err_);
  last_shown_ = now;
  shown_ = true;
}

}  // namespace derail::tools
