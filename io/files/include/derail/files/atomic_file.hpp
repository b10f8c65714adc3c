#pragma once
// Files are written whole or not at all: the bytes go to a temporary beside the file (same
// directory, so the rename is atomic; the process id keeps concurrent writers apart), are synced,
// and the temporary is renamed into place. On any failure, or when the writer is dropped before
// commit(), the temporary is removed and the old file, if any, is left as it was. The project's
// one way to write a result file, whole (write_file_atomically) or as it is produced (AtomicFile).
//
// What a result may be written onto (output_target.hpp decides it once for every writer):
//  - a new file, or an existing regular file that is not an input of the same run: replaced whole;
//  - a character device or a FIFO (`/dev/null`, a named pipe into another program), and
//    `/dev/stdout`, `/dev/stderr`, `/dev/fd/N`: written through as a stream, never replaced;
//  - anything else is refused with the reason: a directory, a socket, a block device, a symbolic
//    link to anything but a device or a FIFO (the link would be replaced by a file), a file that
//    is an input of the same run (it would be overwritten while it is read).
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace derail::files {

class AtomicFile {
 public:
  struct OpenResult;
  // Opens a writer for `path`; `inputs` are the files the same run reads (never written onto).
  static OpenResult create(const std::string& path, const std::vector<std::string>& inputs = {});

  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // without commit(): the temporary is removed, the target left as it was

  // Appends bytes; false once any write failed (commit() then says why).
  bool write(std::string_view bytes);
  // Syncs and renames the temporary into place (a stream target: closes it). "" on success, else
  // a message naming the file and the reason; the temporary is gone either way.
  std::string commit();
  const std::string& path() const { return path_; }

 private:
  AtomicFile(std::string path, std::string tmp, int fd);
  void discard();

  std::string path_;
  std::string tmp_;  // empty for a stream target
  int fd_ = -1;
  std::string error_;
};

struct AtomicFile::OpenResult {
  std::unique_ptr<AtomicFile> file;  // null on failure
  std::string error;                 // "cannot create <tmp>: ..." or the target's refusal
  bool ok() const { return file != nullptr; }
};

// Returns "" on success, else a message naming the file and the reason.
std::string write_file_atomically(const std::string& path, std::string_view bytes,
                                  const std::vector<std::string>& inputs = {});

}  // namespace derail::files
