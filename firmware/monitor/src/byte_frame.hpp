#pragma once
// The framing the core's byte formats share (the curving map, the settings block): a header of
//   magic (8) | format version u32 | reserved u32 = 0 | payload length u64 |
//   [inputs hash u64, in formats that carry one] | content hash u64 (FNV-1a of the payload)
// before the payload, little-endian. Freestanding: no heap, no exceptions.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "derail/model/fnv1a.hpp"
#include "derail/monitor/format_status.hpp"
#include "le_bytes.hpp"

namespace derail::monitor::frame {

struct Format {
  std::uint8_t magic[8];
  std::uint32_t version;
  bool inputs_hash;  // the header carries an inputs hash before the content hash
  constexpr std::size_t header_bytes() const { return inputs_hash ? 40 : 32; }
};

struct Header {
  std::uint32_t version = 0;
  std::uint64_t payload_length = 0;
  std::uint64_t inputs_hash = 0;
  std::uint64_t content_hash = 0;  // as the header says
  std::uint64_t payload_hash = 0;  // of the payload as read: differs from content_hash when damaged
};

// The framing's part of FormatStatus (format_status.hpp), in the order the readers check it.
using Status = FormatStatus;

inline std::uint64_t payload_hash(const std::uint8_t* data, std::size_t n) {
  model::Fnv1a h;
  h.add(data, n);
  return h.h;
}

// Writes the header before the payload already at out[header_bytes, header_bytes + payload).
inline void write_header(const Format& f, std::uint8_t* out, std::size_t payload, std::uint64_t inputs_hash = 0) {
  le::Writer h{out};
  for (std::uint8_t b : f.magic) h.u8(b);
  h.u32(f.version);
  h.u32(0);
  h.u64(payload);
  if (f.inputs_hash) h.u64(inputs_hash);
  h.u64(payload_hash(out + f.header_bytes(), payload));
}

// Reads and checks the header; on ok the payload is bytes[header_bytes, size) and its hash matches.
// `header` holds what was read before the first check that failed (zeros before the magic).
inline Status read_header(const Format& f, const std::uint8_t* bytes, std::size_t size, Header& header) {
  header = Header{};
  const std::size_t header_bytes = f.header_bytes();
  if (bytes == nullptr || size < header_bytes) return Status::truncated;
  if (std::memcmp(bytes, f.magic, sizeof f.magic) != 0) return Status::bad_magic;
  le::Reader h{bytes + sizeof f.magic, bytes + header_bytes};
  header.version = h.u32();
  const std::uint32_t reserved = h.u32();
  header.payload_length = h.u64();
  if (f.inputs_hash) header.inputs_hash = h.u64();
  header.content_hash = h.u64();
  if (header.version != f.version) return Status::unsupported_version;
  if (reserved != 0) return Status::bad_header;
  if (header.payload_length > size - header_bytes) return Status::truncated;
  if (header.payload_length < size - header_bytes) return Status::trailing_bytes;
  header.payload_hash = payload_hash(bytes + header_bytes, static_cast<std::size_t>(header.payload_length));
  if (header.payload_hash != header.content_hash) return Status::content_hash_mismatch;
  return Status::ok;
}

}  // namespace derail::monitor::frame
