#pragma once
// The register model the CAN driver is written against: the Bosch M_CAN core as the STM32H7's
// FDCAN implements it (RM0433, "FDCAN"; also the SAMV71 MCAN and the TCAN4550 share it): a block
// of 32-bit registers and a message RAM of 32-bit words that holds the filters, the receive FIFO
// and the transmit FIFO as elements the driver reads and writes itself. Only what the driver uses
// is named; the offsets are checked below. Pure layout and bit twiddling: no device access here,
// so a host test can run the driver against a register block in ordinary memory.
#include <cstddef>
#include <cstdint>

#include "derail/can/can_frame.hpp"

namespace derail::m7::fdcan {

// The register block (STM32H7: FDCAN1 at 0x4000A000, FDCAN2 at 0x4000A400).
struct Registers {
  volatile std::uint32_t CREL;  // 0x000 core release
  volatile std::uint32_t ENDN;  // 0x004 endian (reads 0x87654321)
  volatile std::uint32_t reserved0;
  volatile std::uint32_t DBTP;  // 0x00C data bit timing (FD only)
  volatile std::uint32_t TEST;  // 0x010
  volatile std::uint32_t RWD;   // 0x014 RAM watchdog
  volatile std::uint32_t CCCR;  // 0x018 CC control
  volatile std::uint32_t NBTP;  // 0x01C nominal bit timing (the board sets it: it knows its clock)
  volatile std::uint32_t TSCC;  // 0x020 timestamp counter configuration
  volatile std::uint32_t TSCV;  // 0x024 timestamp counter value
  volatile std::uint32_t TOCC;  // 0x028 timeout counter configuration
  volatile std::uint32_t TOCV;  // 0x02C
  volatile std::uint32_t reserved1[4];
  volatile std::uint32_t ECR;   // 0x040 error counters
  volatile std::uint32_t PSR;   // 0x044 protocol status
  volatile std::uint32_t TDCR;  // 0x048
  volatile std::uint32_t reserved2;
  volatile std::uint32_t IR;   // 0x050 interrupt flags (write 1 to clear)
  volatile std::uint32_t IE;   // 0x054 interrupt enable
  volatile std::uint32_t ILS;  // 0x058 interrupt line select (0: line 0)
  volatile std::uint32_t ILE;  // 0x05C interrupt line enable
  volatile std::uint32_t reserved3[8];
  volatile std::uint32_t GFC;    // 0x080 global filter configuration
  volatile std::uint32_t SIDFC;  // 0x084 standard id filter configuration
  volatile std::uint32_t XIDFC;  // 0x088 extended id filter configuration
  volatile std::uint32_t reserved4;
  volatile std::uint32_t XIDAM;   // 0x090
  volatile std::uint32_t HPMS;    // 0x094
  volatile std::uint32_t NDAT1;   // 0x098
  volatile std::uint32_t NDAT2;   // 0x09C
  volatile std::uint32_t RXF0C;   // 0x0A0 Rx FIFO 0 configuration
  volatile std::uint32_t RXF0S;   // 0x0A4 Rx FIFO 0 status
  volatile std::uint32_t RXF0A;   // 0x0A8 Rx FIFO 0 acknowledge
  volatile std::uint32_t RXBC;    // 0x0AC
  volatile std::uint32_t RXF1C;   // 0x0B0
  volatile std::uint32_t RXF1S;   // 0x0B4
  volatile std::uint32_t RXF1A;   // 0x0B8
  volatile std::uint32_t RXESC;   // 0x0BC Rx element size configuration
  volatile std::uint32_t TXBC;    // 0x0C0 Tx buffer configuration
  volatile std::uint32_t TXFQS;   // 0x0C4 Tx FIFO/queue status
  volatile std::uint32_t TXESC;   // 0x0C8 Tx element size configuration
  volatile std::uint32_t TXBRP;   // 0x0CC Tx buffer request pending
  volatile std::uint32_t TXBAR;   // 0x0D0 Tx buffer add request
  volatile std::uint32_t TXBCR;   // 0x0D4 Tx buffer cancellation request
  volatile std::uint32_t TXBTO;   // 0x0D8 Tx buffer transmission occurred
  volatile std::uint32_t TXBCF;   // 0x0DC
  volatile std::uint32_t TXBTIE;  // 0x0E0
  volatile std::uint32_t TXBCIE;  // 0x0E4
  volatile std::uint32_t reserved5[2];
  volatile std::uint32_t TXEFC;  // 0x0F0 Tx event FIFO configuration
  volatile std::uint32_t TXEFS;  // 0x0F4
  volatile std::uint32_t TXEFA;  // 0x0F8
};
static_assert(offsetof(Registers, CCCR) == 0x018 && offsetof(Registers, NBTP) == 0x01C);
static_assert(offsetof(Registers, ECR) == 0x040 && offsetof(Registers, PSR) == 0x044);
static_assert(offsetof(Registers, IR) == 0x050 && offsetof(Registers, ILE) == 0x05C);
static_assert(offsetof(Registers, GFC) == 0x080 && offsetof(Registers, SIDFC) == 0x084);
static_assert(offsetof(Registers, RXF0C) == 0x0A0 && offsetof(Registers, RXF0S) == 0x0A4 &&
              offsetof(Registers, RXF0A) == 0x0A8 && offsetof(Registers, RXESC) == 0x0BC);
static_assert(offsetof(Registers, TXBC) == 0x0C0 && offsetof(Registers, TXFQS) == 0x0C4 &&
              offsetof(Registers, TXESC) == 0x0C8 && offsetof(Registers, TXBAR) == 0x0D0 &&
              offsetof(Registers, TXEFA) == 0x0F8);

// CCCR
inline constexpr std::uint32_t kCccrInit = 1u << 0;  // initialisation (set by the core on bus-off)
inline constexpr std::uint32_t kCccrCce = 1u << 1;   // configuration change enable (with INIT)
inline constexpr std::uint32_t kCccrFdoe = 1u << 8;  // FD operation (kept off: classic CAN)

// PSR: last error code 2:0, activity 4:3, then the states.
inline constexpr std::uint32_t kPsrEp = 1u << 5;  // error passive
inline constexpr std::uint32_t kPsrEw = 1u << 6;  // error warning (a counter >= 96)
inline constexpr std::uint32_t kPsrBo = 1u << 7;  // bus-off
// ECR: transmit error counter 7:0, receive error counter 14:8, receive error passive 15.
inline constexpr std::uint32_t kEcrRp = 1u << 15;
constexpr std::uint8_t ecr_tec(std::uint32_t ecr) { return static_cast<std::uint8_t>(ecr & 0xFFu); }
constexpr std::uint8_t ecr_rec(std::uint32_t ecr) { return static_cast<std::uint8_t>((ecr >> 8) & 0x7Fu); }

// IR / IE (M_CAN v3.2 numbering, as on the STM32H7).
inline constexpr std::uint32_t kIrRf0n = 1u << 0;    // Rx FIFO 0 new message
inline constexpr std::uint32_t kIrRf0f = 1u << 2;    // Rx FIFO 0 full
inline constexpr std::uint32_t kIrRf0l = 1u << 3;    // Rx FIFO 0 message lost
inline constexpr std::uint32_t kIrEp = 1u << 23;     // error passive changed
inline constexpr std::uint32_t kIrEw = 1u << 24;     // error warning changed
inline constexpr std::uint32_t kIrBo = 1u << 25;     // bus-off changed
inline constexpr std::uint32_t kIleEint0 = 1u << 0;  // interrupt line 0 enabled

// GFC: non-matching standard frames 5:4 and extended 3:2 (2 = reject), reject remote 1 and 0.
inline constexpr std::uint32_t kGfcRejectAll = (2u << 4) | (2u << 2) | (1u << 1) | (1u << 0);

// RXF0C: start address 15:2 (a byte offset in the message RAM), size 22:16 (elements).
constexpr std::uint32_t rxf0c(std::uint32_t start_byte, std::uint32_t elements) {
  return (start_byte & 0xFFFCu) | ((elements & 0x7Fu) << 16);
}
// RXF0S: fill level 6:0, get index 13:8, put index 21:16, full 24, message lost 25.
constexpr std::uint32_t rxf0s_fill_level(std::uint32_t s) { return s & 0x7Fu; }
constexpr std::uint32_t rxf0s_get_index(std::uint32_t s) { return (s >> 8) & 0x3Fu; }
inline constexpr std::uint32_t kRxf0sLost = 1u << 25;
// SIDFC: list start address 15:2, list size 23:16 (elements).
constexpr std::uint32_t sidfc(std::uint32_t start_byte, std::uint32_t elements) {
  return (start_byte & 0xFFFCu) | ((elements & 0xFFu) << 16);
}
// TXBC: start address 15:2, dedicated buffers 21:16 (none), FIFO/queue size 29:24, queue mode 30 (0: FIFO).
constexpr std::uint32_t txbc(std::uint32_t start_byte, std::uint32_t fifo_elements) {
  return (start_byte & 0xFFFCu) | ((fifo_elements & 0x3Fu) << 24);
}
// TXFQS: free level 5:0, get index 12:8, put index 20:16, FIFO full 21.
constexpr std::uint32_t txfqs_put_index(std::uint32_t s) { return (s >> 16) & 0x1Fu; }
inline constexpr std::uint32_t kTxfqsFull = 1u << 21;
// RXESC / TXESC: 0 selects 8-byte data fields.
inline constexpr std::uint32_t kEsc8Bytes = 0;

// --- Message RAM elements, 8-byte data fields: 4 words each -------------------------------------
inline constexpr std::size_t kElementWords = 4;
// Word 0 (Rx and Tx): ESI 31, XTD 30, RTR 29, identifier 28:0 (a standard id in 28:18).
inline constexpr std::uint32_t kElementEsi = 1u << 31;
inline constexpr std::uint32_t kElementXtd = 1u << 30;
inline constexpr std::uint32_t kElementRtr = 1u << 29;
inline constexpr unsigned kStandardIdShift = 18;
// Word 1: Rx: ANMF 31, filter index 30:24, FDF 21, BRS 20, DLC 19:16, timestamp 15:0;
//         Tx: message marker 31:24, EFC 23, FDF 21, BRS 20, DLC 19:16.
inline constexpr std::uint32_t kElementFdf = 1u << 21;
inline constexpr unsigned kDlcShift = 16;
// Words 2, 3: data bytes 0..7, little-endian (byte 0 in bits 7:0 of word 2).

// A standard id filter element: type 31:30 (1 = dual id), configuration 29:27 (1 = store in Rx
// FIFO 0), id 1 26:16, id 2 10:0.
constexpr std::uint32_t standard_filter_dual(std::uint32_t id1, std::uint32_t id2) {
  return (1u << 30) | (1u << 27) | ((id1 & 0x7FFu) << 16) | (id2 & 0x7FFu);
}

// A received element as the monitor can take it, or why not.
enum class RxKind : std::uint8_t { classic, extended, remote, fd };
struct RxElement {
  RxKind kind = RxKind::classic;
  can::CanFrame frame;  // set when kind == classic
};

// Reads one Rx FIFO element.
inline RxElement read_rx_element(const volatile std::uint32_t* e) {
  RxElement r;
  const std::uint32_t w0 = e[0];
  const std::uint32_t w1 = e[1];
  if ((w1 & kElementFdf) != 0)
    r.kind = RxKind::fd;
  else if ((w0 & kElementXtd) != 0)
    r.kind = RxKind::extended;
  else if ((w0 & kElementRtr) != 0)
    r.kind = RxKind::remote;
  if (r.kind != RxKind::classic) return r;
  r.frame.id = (w0 >> kStandardIdShift) & 0x7FFu;
  const auto dlc = static_cast<std::uint8_t>((w1 >> kDlcShift) & 0xFu);
  r.frame.dlc = dlc > 8 ? std::uint8_t{8} : dlc;  // classic DLC 9..15 still means 8 bytes
  const std::uint32_t lo = e[2];
  const std::uint32_t hi = e[3];
  for (unsigned i = 0; i < 4; ++i) {
    r.frame.data[i] = static_cast<std::uint8_t>(lo >> (8 * i));
    r.frame.data[4 + i] = static_cast<std::uint8_t>(hi >> (8 * i));
  }
  for (unsigned i = r.frame.dlc; i < 8; ++i) r.frame.data[i] = 0;
  return r;
}

// Writes one Tx FIFO element: a classic standard data frame, no event, marker 0.
inline void write_tx_element(const can::CanFrame& f, volatile std::uint32_t* e) {
  const std::uint8_t dlc = f.dlc > 8 ? std::uint8_t{8} : f.dlc;
  std::uint32_t lo = 0, hi = 0;
  for (unsigned i = 0; i < 4; ++i) {
    if (i < dlc) lo |= static_cast<std::uint32_t>(f.data[i]) << (8 * i);
    if (4 + i < dlc) hi |= static_cast<std::uint32_t>(f.data[4 + i]) << (8 * i);
  }
  e[0] = (f.id & 0x7FFu) << kStandardIdShift;
  e[1] = static_cast<std::uint32_t>(dlc) << kDlcShift;
  e[2] = lo;
  e[3] = hi;
}

}  // namespace derail::m7::fdcan
