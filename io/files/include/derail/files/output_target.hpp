#pragma once
// What a path named as an output is, and so how it may be written (atomic_file.hpp has the
// rules): replaced by a new file, written through as a stream, or refused with the reason.
#include <string>
#include <vector>

namespace derail::files {

struct OutputTarget {
  enum class Kind { replace, stream, refused } kind = Kind::refused;
  std::string error;  // "<path>: <reason>" when refused
};

// `inputs`: the files the same run reads; an output that is one of them is refused.
OutputTarget classify_output_target(const std::string& path, const std::vector<std::string>& inputs = {});

}  // namespace derail::files
