#pragma once
// The independent watchdog of the MPS2 board (AN500): the CMSDK APB watchdog at 0x40008000,
// clocked by the board's 25 MHz SYSCLK, its interrupt wired to NMI. The image kicks it once per
// completed tick; the core knows nothing of it. Two stages (README.md, "The watchdog"): the first
// timeout raises NMI, whose handler counts a missed tick deadline and leaves the interrupt set;
// the tick's late kick clears it and the image goes on. A second timeout without a kick (the
// interrupt still set, RESEN) resets the board.
#include <atomic>
#include <cstdint>

namespace derail::m7::mps2_watchdog {

// --- The board: the CMSDK APB watchdog (Arm DDI 0479C, 4.4) -----------------------------------
inline constexpr std::uint32_t kBase = 0x40008000u;
inline constexpr std::uint32_t kLoad = 0x000, kControl = 0x008, kIntClr = 0x00C, kRis = 0x010, kLock = 0xC00;
inline constexpr std::uint32_t kControlInten = 1u << 0;   // the counter and its interrupt
inline constexpr std::uint32_t kControlResen = 1u << 1;   // the reset on the second timeout
inline constexpr std::uint32_t kUnlockKey = 0x1ACCE551u;  // any other value locks the registers
inline constexpr std::uint32_t kClockHz = 25'000'000;     // WDOGCLK: the board's SYSCLK

// One 200 Hz tick period in watchdog counts, and the load: the period and half a period more. Two
// kicks are a period apart plus the difference of the two ticks' run times; a tick within its 50 %
// budget ends at most half a period into its period, so a sound loop never lets the count expire,
// and a tick that ends after its deadline (its period's end) following one within budget always
// does.
inline constexpr std::uint32_t kTickPeriodCounts = kClockHz / 200;
inline constexpr std::uint32_t kLoadCounts = kTickPeriodCounts + kTickPeriodCounts / 2;

// Starts the counter from `load_counts` with its interrupt and reset enabled; locks the registers.
void start(std::uint32_t load_counts = kLoadCounts);
// Once per completed tick: clears a raised interrupt and reloads the counter.
void kick();
// Stops the counter (the replay image, after its last tick: the run is over, not the loop stuck).
void stop();
// The NMI handler's body: true (and the miss counted) if the watchdog raised it.
bool on_timeout();
// Tick deadlines missed since start-up (written by the NMI handler only).
const std::atomic<std::uint32_t>& missed_deadlines();

}  // namespace derail::m7::mps2_watchdog
