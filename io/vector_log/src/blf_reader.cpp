#include "derail/vector_log/blf_reader.hpp"

#if defined(DERAIL_HAVE_ZLIB)
#include <zlib.h>
#endif

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "derail/vector_log/vector_time.hpp"

namespace derail::vector_log {
namespace {

constexpr std::size_t kFileHeaderMin = 72;      // up to the two SYSTEMTIMEs
constexpr std::size_t kFileHeaderMax = 4096;    // python-can and CANalyzer write 144
constexpr std::size_t kObjectHeader = 16;       // "LOBJ", header size, version, object size, type
constexpr std::size_t kContainerHeader = 16;    // method, 6 reserved, uncompressed size, 4 reserved
constexpr std::uint32_t kMaxBlock = 64U << 20;  // a container or object, stored or inflated
constexpr std::uint32_t kLogContainer = 10;
constexpr std::uint32_t kCanMessage = 1;
constexpr std::uint32_t kCanMessage2 = 86;
constexpr std::uint32_t kCanErrorExt = 73;
constexpr std::uint32_t kCanExtendedBit = 0x80000000U;

std::uint32_t le16(const unsigned char* p) { return p[0] | (static_cast<std::uint32_t>(p[1]) << 8); }
std::uint32_t le32(const unsigned char* p) { return le16(p) | (le16(p + 2) << 16); }
std::uint64_t le64(const unsigned char* p) { return le32(p) | (static_cast<std::uint64_t>(le32(p + 4)) << 32); }

bool is_lobj(const unsigned char* p) { return std::memcmp(p, "LOBJ", 4) == 0; }

std::string byte_at(std::uint64_t offset) { return "byte " + std::to_string(offset) + ": "; }

}  // namespace

BlfReader::BlfReader(std::unique_ptr<candump::LogFile> file, const BlfOptions& options)
    : file_(std::move(file)), options_(options) {}

BlfReader::OpenResult BlfReader::open(const std::string& path, const BlfOptions& options) {
  OpenResult r;
  candump::LogFile::OpenResult opened = candump::LogFile::open(path);
  if (!opened.ok()) {
    r.error = std::move(opened.error);
    return r;
  }
  std::unique_ptr<BlfReader> reader(new BlfReader(std::move(opened.file), options));
  if (std::string e = reader->read_file_header(); !e.empty()) {
    r.error = std::move(e);
    return r;
  }
  r.reader = std::move(reader);
  return r;
}

std::size_t BlfReader::read_bytes(unsigned char* out, std::size_t n) {
  std::size_t got = 0;
  while (got < n) {
    const std::ptrdiff_t k = file_->read(reinterpret_cast<char*>(out) + got, n - got);
    if (k <= 0) {
      if (k < 0) error_ = byte_at(offset_ + got) + "read error: " + std::strerror(errno);
      break;
    }
    got += static_cast<std::size_t>(k);
  }
  offset_ += got;
  return got;
}

std::string BlfReader::read_file_header() {
  unsigned char h[kFileHeaderMin];
  if (read_bytes(h, sizeof h) != sizeof h)
    return error_.empty() ? byte_at(0) + "shorter than a BLF file header" : error_;
  if (std::memcmp(h, "LOGG", 4) != 0) return byte_at(0) + "not a BLF file (no \"LOGG\" signature)";
  const std::uint32_t size = le32(h + 4);
  if (size < kFileHeaderMin || size > kFileHeaderMax) return byte_at(4) + "file header size out of range";
  const unsigned char* st = h + 40;  // SYSTEMTIME: year, month, weekday, day, hour, minute, second, ms
  start_ns_ = 0;
  if (le16(st) != 0 && !local_time_to_epoch_ns(static_cast<int>(le16(st)), static_cast<int>(le16(st + 2)),
                                               static_cast<int>(le16(st + 6)), static_cast<int>(le16(st + 8)),
                                               static_cast<int>(le16(st + 10)), static_cast<int>(le16(st + 12)),
                                               static_cast<std::int64_t>(le16(st + 14)) * 1'000'000, start_ns_)) {
    return byte_at(40) + "measurement start is not a date";
  }
  std::vector<unsigned char> rest(size - kFileHeaderMin);
  if (read_bytes(rest.data(), rest.size()) != rest.size())
    return error_.empty() ? byte_at(offset_) + "file header truncated" : error_;
  return "";
}

std::string BlfReader::load_container(std::uint64_t at, std::uint32_t size) {
  unsigned char ch[kContainerHeader];
  if (size < kObjectHeader + kContainerHeader) return byte_at(at) + "container smaller than its header";
  if (read_bytes(ch, sizeof ch) != sizeof ch) return byte_at(at) + "container truncated in its header";
  const std::uint32_t method = le16(ch);
  const std::uint32_t inflated = le32(ch + 8);
  const std::uint32_t stored = size - static_cast<std::uint32_t>(kObjectHeader + kContainerHeader);
  if (inflated > kMaxBlock || stored > kMaxBlock) return byte_at(at) + "container larger than 64 MiB";
  compressed_.resize(stored);
  if (const std::size_t got = read_bytes(compressed_.data(), stored); got != stored) {
    return byte_at(at) + "container truncated: " + std::to_string(got) + " of its " + std::to_string(stored) +
           " data bytes";
  }
  [[maybe_unused]] const std::size_t old = data_.size();  // only inflating needs it
  if (method == 0) {
    data_.insert(data_.end(), compressed_.begin(), compressed_.end());
  } else if (method == 2) {
#if defined(DERAIL_HAVE_ZLIB)
    data_.resize(old + inflated);
    uLongf out = inflated;
    const int z = ::uncompress(data_.data() + old, &out, compressed_.data(), stored);
    if (z != Z_OK || out != inflated) {
      return byte_at(at) + "container's zlib data is corrupt (" +
             (z == Z_OK ? std::string("shorter than its stated size") : std::string("zlib: ") + zError(z)) + ")";
    }
#else
    return byte_at(at) + "zlib-compressed container: this build has no zlib";
#endif
  } else {
    return byte_at(at) + "unknown container compression method " + std::to_string(method);
  }
  return "";
}

bool BlfReader::load_more() {
  // What is left of data_ moves to the front: at most one object's start.
  data_.erase(data_.begin(), data_.begin() + static_cast<std::ptrdiff_t>(pos_));
  container_base_ = data_.size();
  pos_ = 0;
  const std::uint64_t at = offset_;
  unsigned char h[kObjectHeader];
  const std::size_t got = read_bytes(h, sizeof h);
  if (got == 0 && error_.empty()) return false;
  if (got != sizeof h) {
    if (error_.empty()) error_ = byte_at(at) + "object header truncated";
    return false;
  }
  const std::uint32_t size = le32(h + 8);
  const std::uint32_t type = le32(h + 12);
  if (!is_lobj(h)) {
    error_ = byte_at(at) + "no object signature \"LOBJ\"";
    return false;
  }
  if (size < kObjectHeader || size > kMaxBlock) {
    error_ = byte_at(at) + "object size " + std::to_string(size) + " out of range";
    return false;
  }
  container_at_ = at;
  if (type == kLogContainer) {
    error_ = load_container(at, size);
  } else {  // an object outside any container: taken as it is
    data_.insert(data_.end(), h, h + sizeof h);
    const std::size_t old = data_.size();
    data_.resize(old + size - kObjectHeader);
    if (read_bytes(data_.data() + old, size - kObjectHeader) != size - kObjectHeader && error_.empty()) {
      error_ = byte_at(at) + "object truncated";
    }
  }
  if (!error_.empty()) return false;
  unsigned char pad[4];
  (void)read_bytes(pad, size % 4);  // the padding; a file may end without it
  return error_.empty();
}

std::string BlfReader::where(std::size_t pos) const {
  return byte_at(container_at_) + "object at byte " +
         std::to_string(pos - std::min<std::size_t>(pos, container_base_)) + " of the container's data: ";
}

int BlfReader::take_object(FrameStep& step) {
  // Padding between objects: the next "LOBJ" within 8 bytes, as python-can's reader finds it.
  std::size_t p = pos_;
  while (p + 4 <= data_.size() && p < pos_ + 8 && !is_lobj(&data_[p])) ++p;
  if (p + kObjectHeader > data_.size()) return -1;
  if (!is_lobj(&data_[p])) {
    error_ = where(pos_) + "no object signature \"LOBJ\"";
    return -2;
  }
  const unsigned char* o = &data_[p];
  const std::uint32_t header_size = le16(o + 4);
  const std::uint32_t size = le32(o + 8);
  const std::uint32_t type = le32(o + 12);
  if (size < kObjectHeader || size > kMaxBlock || header_size < kObjectHeader || header_size > size) {
    error_ = where(p) + "object or header size out of range";
    return -2;
  }
  if (p + size > data_.size()) return -1;  // it goes on in the next container
  pos_ = p + size;
  if (type != kCanMessage && type != kCanMessage2 && type != kCanErrorExt) {
    ++passed_over_;
    return 0;
  }
  const std::size_t body_min = type == kCanErrorExt ? 32 : 16;
  if (header_size < 32 || size - header_size < body_min) {
    error_ = where(p) + "CAN object too short";
    return -2;
  }
  const std::uint32_t flags = le32(o + 16);
  if (flags != 1 && flags != 2) {
    error_ = where(p) + "timestamp unit flags " + std::to_string(flags) + " (1: 10 us, 2: 1 ns)";
    return -2;
  }
  const std::uint64_t stamp = le64(o + 24);
  if (stamp > (1ULL << 53)) {  // over 2.8 years in 10 us units, over 104 days in ns: not a measurement
    error_ = where(p) + "timestamp out of range";
    return -2;
  }
  std::int64_t t = static_cast<std::int64_t>(stamp) * (flags == 1 ? 10'000 : 1);
  if (options_.round_to_microseconds) t = (t + 500) / 1000 * 1000;
  const unsigned char* b = o + header_size;
  candump::LoggedFrame& f = step.frame;
  f = candump::LoggedFrame{};
  f.time_ns = start_ns_ + t;
  const std::uint32_t channel = le16(b);
  char name[16];
  const int n = std::snprintf(name, sizeof name, "can%u", channel - 1);
  if (channel == 0 || !f.iface.assign(std::string_view(name, static_cast<std::size_t>(n)))) {
    error_ = where(p) + "channel 0 (channels count from 1)";
    return -2;
  }
  const std::uint32_t id = le32(b + (type == kCanErrorExt ? 16 : 4));
  const std::uint32_t dlc = b[type == kCanErrorExt ? 10 : 3];
  const unsigned char* data = b + (type == kCanErrorExt ? 24 : 8);
  f.len = static_cast<std::uint8_t>(std::min<std::uint32_t>(dlc, 8));
  if (type == kCanErrorExt) {
    f.kind = candump::FrameKind::error;
    f.id = id & candump::kMaxExtendedId;
  } else {
    f.kind = (b[2] & 0x80) != 0 ? candump::FrameKind::remote : candump::FrameKind::data;
    f.direction = (b[2] & 0x01) != 0 ? candump::Direction::tx : candump::Direction::rx;
    f.extended = (id & kCanExtendedBit) != 0;
    f.id = id & candump::kMaxExtendedId;
    f.raw_dlc = static_cast<std::uint8_t>(dlc > 8 && f.kind == candump::FrameKind::data ? dlc : 0);
    if (dlc > 15 || (!f.extended && f.id > candump::kMaxStandardId)) {
      error_ = where(p) + (dlc > 15 ? "DLC over 15" : "standard identifier over 0x7FF");
      return -2;
    }
  }
  if (f.kind != candump::FrameKind::remote) std::copy(data, data + f.len, f.data.begin());
  return 1;
}

FrameStep BlfReader::next() {
  FrameStep step;
  while (!ended_) {
    const int r = take_object(step);
    if (r == 1) {
      step.status = FrameStep::Status::frame;
      return step;
    }
    if (r == 0) continue;
    if (r == -1 && load_more()) continue;
    ended_ = true;
    // At the end: what is left must be padding, not the start of an object.
    static constexpr std::string_view kSignature = "LOBJ";
    if (error_.empty() && std::search(data_.begin() + static_cast<std::ptrdiff_t>(pos_), data_.end(),
                                      kSignature.begin(), kSignature.end()) != data_.end()) {
      error_ = byte_at(offset_) + "file ends inside an object";
    }
  }
  if (!error_.empty()) {
    step.status = FrameStep::Status::error;
    step.error = error_;
  }
  return step;
}

bool BlfReader::rewind() {
  offset_ = container_at_ = container_base_ = 0;
  data_.clear();
  pos_ = 0;
  passed_over_ = 0;
  ended_ = false;
  error_.clear();
  return file_->rewind() && read_file_header().empty();
}

}  // namespace derail::vector_log
