#pragma once
// Helpers shared by the file harnesses of tests/fuzz: a private temporary directory per process,
// writing the fuzzed bytes to a file in it, and a failure that prints what broke and aborts (so
// that libFuzzer keeps the input and ctest's replay fails).
#include <sys/stat.h>
#include <unistd.h>

#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace derail::fuzz {

// A directory of this process (mode 0700), created on first use under $TMPDIR or /tmp. Left
// behind on purpose: libFuzzer exits without running destructors.
inline const std::string& temp_dir() {
  static const std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/derail-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("derail fuzz: mkdtemp");
      std::abort();
    }
    return pattern;
  }();
  return dir;
}

// DERAIL_FUZZ_SKIP_KNOWN=1: the checks of the findings listed in README.md (in code owned by
// others, reproducers in tests/fuzz/findings/) compare modulo that finding, so that a long run
// looks for other defects instead of finding the same one again. Off by default: the committed
// reproducers then fail as they should.
inline bool skip_known_findings() {
  static const bool skip = [] {
    const char* v = std::getenv("DERAIL_FUZZ_SKIP_KNOWN");
    return v != nullptr && *v == '1';
  }();
  return skip;
}

inline std::string temp_path(std::string_view name) { return temp_dir() + "/" + std::string(name); }

// Writes bytes to path (0600), replacing it; aborts if it cannot (the harness would test nothing).
inline void write_file(const std::string& path, std::string_view bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr || std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size() || std::fclose(f) != 0) {
    std::perror(("derail fuzz: cannot write " + path).c_str());
    std::abort();
  }
  chmod(path.c_str(), 0600);
}

[[noreturn]] inline void fail(const char* file, int line, const char* what, const char* fmt = nullptr, ...) {
  std::fprintf(stderr, "INVARIANT VIOLATED at %s:%d: %s\n", file, line, what);
  if (fmt != nullptr) {
    va_list args;
    va_start(args, fmt);
    std::vfprintf(stderr, fmt, args);
    va_end(args);
    std::fputc('\n', stderr);
  }
  std::abort();
}

// Printable form of some text for a failure message (at most `max` bytes).
inline std::string printable(std::string_view s, std::size_t max = 400) {
  std::string out;
  for (std::size_t i = 0; i < s.size() && i < max; ++i) {
    const auto u = static_cast<unsigned char>(s[i]);
    if (u >= 0x20 && u < 0x7F) {
      out += s[i];
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned>(u));
      out += buf;
    }
  }
  if (s.size() > max) out += "...";
  return out;
}

}  // namespace derail::fuzz

#define FUZZ_CHECK(cond)                                          \
  do {                                                            \
    if (!(cond)) ::derail::fuzz::fail(__FILE__, __LINE__, #cond); \
  } while (0)
// With a printf-style explanation.
#define FUZZ_CHECK_MSG(cond, ...)                                              \
  do {                                                                         \
    if (!(cond)) ::derail::fuzz::fail(__FILE__, __LINE__, #cond, __VA_ARGS__); \
  } while (0)

namespace derail::fuzz {

// A CSV reader's refusal of `text` read from `name`: it names the file, then a line of the text
// ("FILE:LINE: ...") or the file alone ("FILE: ...").
inline void check_csv_error(const std::string& e, const std::string& name, std::string_view text) {
  FUZZ_CHECK_MSG(!e.empty(), "refused without an error");
  FUZZ_CHECK_MSG(e.rfind(name + ":", 0) == 0, "the error does not start with the file: %s", e.c_str());
  const std::string_view rest = std::string_view(e).substr(name.size() + 1);
  if (!rest.empty() && rest[0] >= '0' && rest[0] <= '9') {
    const long line = std::strtol(std::string(rest).c_str(), nullptr, 10);
    std::size_t lines = 1;
    for (const char c : text) lines += c == '\n' ? 1 : 0;
    FUZZ_CHECK_MSG(line >= 1 && static_cast<std::size_t>(line) <= lines, "line %ld of %zu: %s", line, lines, e.c_str());
  } else {
    FUZZ_CHECK_MSG(rest.size() > 1 && rest[0] == ' ', "neither FILE:LINE: nor FILE: : %s", e.c_str());
  }
}

}  // namespace derail::fuzz
