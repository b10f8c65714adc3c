#pragma once
// A command started by a test with its stdout and stderr in one file, waited for with a bound by the
// caller; and reading that file back.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace derail::test {

struct Process {
  pid_t pid = 0;    // 0: it could not be started
  std::string out;  // its stdout and stderr
};

inline Process spawn(const std::vector<std::string>& args, const std::string& out) {
  Process p;
  p.out = out;
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  if (posix_spawn(&p.pid, args[0].c_str(), &files, nullptr, argv.data(), environ) != 0) p.pid = 0;
  posix_spawn_file_actions_destroy(&files);
  return p;
}

// Its exit status; -1 when it did not exit normally.
inline int wait_exit(const Process& p) {
  int status = 0;
  if (waitpid(p.pid, &status, 0) != p.pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline bool has_line(const std::string& path, const std::string& part) {
  return read_text(path).find(part) != std::string::npos;
}

}  // namespace derail::test
