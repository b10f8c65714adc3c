// Helper for vector_log_oracle.py: `dump LOG` prints every frame of a candump, ASC or BLF log
// (each read by its own reader), one per line as candump_oracle_tool prints them, or the error
// naming the file (exit 2); `to-asc IN.log OUT.asc` writes a candump log as ASC whole;
// `stream-asc IN.log OUT.asc` through CandumpToAsc in 7-byte pieces.
#include <cstdio>
#include <string>

#include "derail/candump/log_reader.hpp"
#include "derail/files/atomic_file.hpp"
#include "derail/vector_log/asc_reader.hpp"
#include "derail/vector_log/asc_writer.hpp"
#include "derail/vector_log/blf_reader.hpp"
#include "derail/vector_log/log_input.hpp"

using namespace derail;

namespace {

const char* kind_name(candump::FrameKind k) {
  switch (k) {
    case candump::FrameKind::data: return "data";
    case candump::FrameKind::remote: return "remote";
    case candump::FrameKind::error: return "error";
  }
  return "?";
}

void print(const candump::LoggedFrame& f) {
  std::printf("%lld %s %s %X %d %d %d %d %s ", static_cast<long long>(f.time_ns), std::string(f.iface.view()).c_str(),
              kind_name(f.kind), f.id, f.extended ? 1 : 0, f.fd ? 1 : 0, f.fd_flags, f.len,
              f.direction == candump::Direction::tx   ? "T"
              : f.direction == candump::Direction::rx ? "R"
                                                      : "-");
  for (std::size_t i = 0; i < f.len && f.kind != candump::FrameKind::remote; ++i) std::printf("%02X", f.data[i]);
  std::printf("-\n");
}

template <class Reader>
int dump_with(const std::string& path, typename Reader::OpenResult opened) {
  if (!opened.ok()) {
    std::fprintf(stderr, "%s: %s\n", path.c_str(), opened.error.c_str());
    return 2;
  }
  for (;;) {
    const vector_log::FrameStep s = opened.reader->next();
    if (s.status == vector_log::FrameStep::Status::end) return 0;
    if (s.status == vector_log::FrameStep::Status::error) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), s.error.c_str());
      return 2;
    }
    print(s.frame);
  }
}

int dump(const std::string& path) {
  switch (vector_log::log_format_of(path)) {
    case vector_log::LogFormat::asc: return dump_with<vector_log::AscReader>(path, vector_log::AscReader::open(path));
    case vector_log::LogFormat::blf: return dump_with<vector_log::BlfReader>(path, vector_log::BlfReader::open(path));
    case vector_log::LogFormat::candump: break;
  }
  const candump::LoadedLog log = candump::load_log(path);
  if (!log.ok()) {
    std::fprintf(stderr, "%s: %s\n", path.c_str(), log.first_error().c_str());
    return 2;
  }
  for (const candump::LoggedFrame& f : log.frames) print(f);
  return 0;
}

bool put_file(void* context, std::string_view text) { return static_cast<files::AtomicFile*>(context)->write(text); }

int stream_asc(const std::string& in, const std::string& out) {
  std::FILE* f = std::fopen(in.c_str(), "rb");
  files::AtomicFile::OpenResult created = files::AtomicFile::create(out, {in});
  if (f == nullptr || !created.ok()) return 2;
  vector_log::CandumpToAsc asc(put_file, created.file.get());
  char piece[7];
  bool ok = true;
  for (std::size_t n = 0; ok && (n = std::fread(piece, 1, sizeof piece, f)) > 0;) ok = asc.write({piece, n});
  (void)std::fclose(f);
  if (!ok || !asc.finish()) {
    std::fprintf(stderr, "%s: %s\n", out.c_str(), asc.error().c_str());
    return 2;
  }
  const std::string e = created.file->commit();
  return e.empty() ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "dump" && argc == 3) return dump(argv[2]);
  if ((mode == "to-asc" || mode == "stream-asc") && argc == 4) {
    if (mode == "stream-asc") return stream_asc(argv[2], argv[3]);
    const candump::LoadedLog log = candump::load_log(argv[2]);
    if (!log.ok()) return 2;
    const std::string e = vector_log::write_asc_atomically(argv[3], log.frames, {argv[2]});
    if (!e.empty()) std::fprintf(stderr, "%s\n", e.c_str());
    return e.empty() ? 0 : 2;
  }
  std::fprintf(stderr, "usage: %s dump LOG | to-asc IN.log OUT.asc | stream-asc IN.log OUT.asc\n", argv[0]);
  return 2;
}
