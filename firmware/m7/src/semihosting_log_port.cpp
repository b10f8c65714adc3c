#include "derail/m7/semihosting_log_port.hpp"

#include "derail/m7/semihosting.hpp"

namespace derail::m7 {

bool HostFile::open(const char* path, Mode mode) {
  close();
  handle_ =
      semihosting::open(path, mode == Mode::read ? semihosting::Mode::read_binary : semihosting::Mode::write_binary);
  return handle_ >= 0;
}

bool HostFile::close() {
  if (handle_ < 0) return true;
  const bool ok = semihosting::close(handle_);
  handle_ = -1;
  return ok;
}

std::ptrdiff_t HostFile::read(char* out, std::size_t capacity) {
  if (handle_ < 0) return -1;
  return semihosting::read(handle_, out, capacity);
}

bool HostFile::write(const char* text, std::size_t size) {
  return handle_ >= 0 && semihosting::write(handle_, text, size);
}

long HostFile::read_all(std::uint8_t* out, std::size_t capacity) {
  if (handle_ < 0) return -1;
  const long length = semihosting::file_length(handle_);
  if (length < 0 || static_cast<std::size_t>(length) > capacity) return -1;
  std::size_t got = 0;
  while (got < static_cast<std::size_t>(length)) {
    const long n = semihosting::read(handle_, out + got, static_cast<std::size_t>(length) - got);
    if (n <= 0) return -1;
    got += static_cast<std::size_t>(n);
  }
  return length;
}

}  // namespace derail::m7
