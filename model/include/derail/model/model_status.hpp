#pragma once
// Model status of one tick: a small set of flags, counted by the caller, never thrown.
#include <cstdint>

namespace derail::model {

enum StatusFlag : std::uint16_t {
  kStatusOk = 0,
  kStatusFlangeContact = 1u << 0,       // at least one wheel has its flange on the rail
  kStatusWheelLift = 1u << 1,           // at least one wheel has Q <= 0: its Y/Q is not defined
  kStatusModelReset = 1u << 2,          // the state went non-finite or out of bounds and was reset
  kStatusInvalidInput = 1u << 3,        // the track input was non-finite or negative speed: not stepped
  kStatusOutsideEnvelope = 1u << 4,     // speed above the proven envelope: results not trusted
  kStatusBeyondContactTable = 1u << 5,  // profile contact: a wheel's shift is past the table (it has
                                        // climbed past the flange's range): its end row is used
  kStatusNoContactTable = 1u << 6,      // profile contact without a known table: not stepped
};

using StatusFlags = std::uint16_t;

// "ok", or the set flags joined by '+', e.g. "flange+lift", into buf (NUL-terminated, truncated to
// size). Allocation-free.
void status_to_chars(StatusFlags flags, char* buf, int size);

}  // namespace derail::model
