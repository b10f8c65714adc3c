#include "derail/vector_log/vector_time.hpp"

#include <array>
#include <cctype>
#include <cstdio>
#include <ctime>

namespace derail::vector_log {
namespace {

constexpr std::int64_t kNsPerSecond = 1'000'000'000;

// English three-letter names and the German ones CANalyzer writes in a German locale.
int month_number(std::string_view name) {
  static constexpr std::array<std::string_view, 12> kEnglish = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                                                "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  for (std::size_t i = 0; i < kEnglish.size(); ++i) {
    if (name == kEnglish[i]) return static_cast<int>(i) + 1;
  }
  if (name == "M\xC3\xA4r" || name == "Mrz") return 3;
  if (name == "Mai") return 5;
  if (name == "Okt") return 10;
  if (name == "Dez") return 12;
  return 0;
}

std::string_view next_word(std::string_view& text) {
  std::size_t i = 0;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
  std::size_t j = i;
  while (j < text.size() && text[j] != ' ' && text[j] != '\t') ++j;
  const std::string_view word = text.substr(i, j - i);
  text.remove_prefix(j);
  return word;
}

// Digits only, at most `max_digits`, into v; false otherwise.
bool parse_digits(std::string_view s, std::size_t max_digits, int& v) {
  if (s.empty() || s.size() > max_digits) return false;
  v = 0;
  for (const char c : s) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  return true;
}

// H:M:S[.fraction] into its parts.
bool parse_clock(std::string_view s, int& h, int& m, int& sec, std::int64_t& fraction_ns) {
  const std::size_t c1 = s.find(':');
  const std::size_t c2 = c1 == std::string_view::npos ? c1 : s.find(':', c1 + 1);
  if (c2 == std::string_view::npos) return false;
  std::string_view seconds = s.substr(c2 + 1);
  fraction_ns = 0;
  if (const std::size_t dot = seconds.find('.'); dot != std::string_view::npos) {
    const std::string_view frac = seconds.substr(dot + 1);
    if (frac.empty() || frac.size() > 9) return false;
    std::int64_t scale = kNsPerSecond;
    for (const char c : frac) {
      if (c < '0' || c > '9') return false;
      scale /= 10;
      fraction_ns += (c - '0') * scale;
    }
    seconds = seconds.substr(0, dot);
  }
  return parse_digits(s.substr(0, c1), 2, h) && parse_digits(s.substr(c1 + 1, c2 - c1 - 1), 2, m) &&
         parse_digits(seconds, 2, sec) && h <= 23 && m <= 59 && sec <= 60;
}

bool lower_equals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != b[i]) return false;
  }
  return true;
}

}  // namespace

bool local_time_to_epoch_ns(int year, int month, int day, int hour, int minute, int second, std::int64_t fraction_ns,
                            std::int64_t& epoch_ns) {
  if (year < 1970 || year > 2200 || month < 1 || month > 12 || day < 1 || day > 31) return false;
  std::tm tm{};
  tm.tm_year = year - 1900;
  tm.tm_mon = month - 1;
  tm.tm_mday = day;
  tm.tm_hour = hour;
  tm.tm_min = minute;
  tm.tm_sec = second;
  tm.tm_isdst = -1;  // the zone's rule for that date, as the writer's local time had it
  const std::time_t t = std::mktime(&tm);
  if (t == static_cast<std::time_t>(-1) || t < 0) return false;
  epoch_ns = static_cast<std::int64_t>(t) * kNsPerSecond + fraction_ns;
  return true;
}

bool parse_vector_date(std::string_view text, std::int64_t& epoch_ns) {
  (void)next_word(text);  // the weekday, in whatever language: the date says it again
  const int month = month_number(next_word(text));
  int day = 0;
  int h = 0, m = 0, s = 0;
  std::int64_t fraction = 0;
  if (month == 0 || !parse_digits(next_word(text), 2, day) || !parse_clock(next_word(text), h, m, s, fraction)) {
    return false;
  }
  std::string_view word = next_word(text);
  if (lower_equals(word, "am") || lower_equals(word, "pm")) {
    if (h < 1 || h > 12) return false;
    h = (h % 12) + (lower_equals(word, "pm") ? 12 : 0);
    word = next_word(text);
  }
  int year = 0;
  if (!parse_digits(word, 4, year) || !next_word(text).empty()) return false;
  return local_time_to_epoch_ns(year, month, day, h, m, s, fraction, epoch_ns);
}

std::string format_vector_date(std::int64_t epoch_ns) {
  static constexpr std::array<const char*, 7> kDays = {"Sun", "Mon", "Tue", "Wed", "Thu", "Fri", "Sat"};
  static constexpr std::array<const char*, 12> kMonths = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                                          "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  const std::time_t t = static_cast<std::time_t>(epoch_ns / kNsPerSecond);
  std::tm tm{};
  (void)localtime_r(&t, &tm);
  const int h12 = tm.tm_hour % 12 == 0 ? 12 : tm.tm_hour % 12;
  char text[64];
  (void)std::snprintf(text, sizeof text, "%s %s %02d %02d:%02d:%02d.000 %s %d",
                      kDays[static_cast<std::size_t>(tm.tm_wday)], kMonths[static_cast<std::size_t>(tm.tm_mon)],
                      tm.tm_mday, h12, tm.tm_min, tm.tm_sec, tm.tm_hour < 12 ? "am" : "pm", tm.tm_year + 1900);
  return text;
}

}  // namespace derail::vector_log
