#pragma once
// The wall-clock dates of Vector's logs: an ASC file's `date` and `Begin Triggerblock` lines
// (`Tue Nov 14 10:13:20.000 pm 2023`, or 24-hour without am/pm, English or German month names)
// and a BLF file's SYSTEMTIME start. Both are local time, as CANalyzer and python-can write
// them, so the reader turns them into epoch time with the machine's time zone (mktime).
#include <cstdint>
#include <string>
#include <string_view>

namespace derail::vector_log {

// `text` is what follows `date` or `Begin Triggerblock`: a weekday word, the month, the day,
// H:M:S with an optional fraction of up to 9 digits, an optional am/pm, the year. False when it
// is not such a date.
bool parse_vector_date(std::string_view text, std::int64_t& epoch_ns);

// A local calendar time (as SYSTEMTIME holds it) in epoch nanoseconds; false when out of range.
bool local_time_to_epoch_ns(int year, int month, int day, int hour, int minute, int second, std::int64_t fraction_ns,
                            std::int64_t& epoch_ns);

// The date of the whole second at epoch_ns in local time, as the ASC header writes it:
// `Tue Nov 14 10:13:20.000 pm 2023` (C locale names, 12-hour clock, milliseconds).
std::string format_vector_date(std::int64_t epoch_ns);

}  // namespace derail::vector_log
