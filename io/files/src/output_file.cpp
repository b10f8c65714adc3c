#include "derail/files/output_file.hpp"

#include <cerrno>
#include <cstring>

#include "derail/files/atomic_file.hpp"

namespace derail::files {

std::string write_output(const std::string& path, std::string_view bytes, std::FILE* standard_output) {
  if (path == "-") {
    if (std::fwrite(bytes.data(), 1, bytes.size(), standard_output) != bytes.size() ||
        std::fflush(standard_output) != 0) {
      return std::string("cannot write to standard output: ") + std::strerror(errno);
    }
    return "";
  }
  return write_file_atomically(path, bytes);
}

}  // namespace derail::files
