// The file checks before reading (io/files): each rule refuses with the file's name and the
// reason, and a plain private file in a private directory passes.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "derail/files/file_checks.hpp"

namespace derail::files {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A fresh directory of mode 0755 under the test's temporary directory (the build machine's
// /tmp is sticky, so it passes the directory rule).
class FileChecks : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("derail_file_checks_" + std::to_string(getpid()) + "_" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ::chmod(dir_.c_str(), 0755);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  std::string write(const std::string& name, const std::string& contents, mode_t mode = 0644) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << contents;
    ::chmod(path.c_str(), mode);
    return path.string();
  }

  fs::path dir_;
};

TEST_F(FileChecks, PrivateRegularFilePasses) {
  const std::string path = write("monitor.toml", "[vehicle]\nset = \"default\"\n");
  const FileCheck r = check_file(path, FileKind::configuration);
  EXPECT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.size_bytes, 26U);
  EXPECT_TRUE(r.error.empty());
}

TEST_F(FileChecks, MissingFileNamesTheFileAndTheReason) {
  const std::string path = (dir_ / "absent.toml").string();
  const FileCheck r = check_file(path, FileKind::configuration);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, path)) << r.error;
  EXPECT_TRUE(contains(r.error, "No such file or directory")) << r.error;
}

TEST_F(FileChecks, DirectoryIsNotARegularFile) {
  const FileCheck r = check_file(dir_.string(), FileKind::configuration);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, dir_.string())) << r.error;
  EXPECT_TRUE(contains(r.error, "is a directory, not a regular configuration file")) << r.error;
}

TEST_F(FileChecks, FifoIsRefusedWithoutBlocking) {
  const std::string path = (dir_ / "input.log").string();
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  const FileCheck r = check_file(path, FileKind::candump_log);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, "is a FIFO, not a regular candump log file")) << r.error;
}

TEST_F(FileChecks, SocketAndDeviceAreRefused) {
  const std::string path = (dir_ / "s").string();
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(s, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  ASSERT_LT(path.size(), sizeof addr.sun_path);
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  ASSERT_EQ(::bind(s, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
  EXPECT_TRUE(contains(check_file(path, FileKind::map).error, "is a socket")) << check_file(path, FileKind::map).error;
  ::close(s);
  EXPECT_TRUE(contains(check_file("/dev/null", FileKind::configuration).error, "/dev/null: is a character device"));
}

TEST_F(FileChecks, SymbolicLinkIsFollowedToItsTarget) {
  const std::string target = write("real.toml", "x = 1\n");
  const fs::path link = dir_ / "link.toml";
  fs::create_symlink(target, link);
  EXPECT_TRUE(check_file(link.string(), FileKind::configuration).ok);
  ::chmod(target.c_str(), 0666);
  const FileCheck r = check_file(link.string(), FileKind::configuration);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, "writable by group or others (mode 0666)")) << r.error;
}

TEST_F(FileChecks, GroupOrOtherWritableIsRefused) {
  for (const mode_t mode : {0664, 0646, 0666, 0620}) {
    const std::string path = write("w.toml", "x = 1\n", mode);
    const FileCheck r = check_file(path, FileKind::configuration);
    EXPECT_FALSE(r.ok) << std::oct << mode;
    EXPECT_TRUE(contains(r.error, path + ": writable by group or others")) << r.error;
    EXPECT_TRUE(contains(r.error, "chmod go-w")) << r.error;
  }
  // Readable by everyone is fine for a configuration.
  EXPECT_TRUE(check_file(write("r.toml", "x = 1\n", 0444), FileKind::configuration).ok);
}

TEST_F(FileChecks, WritableDirectoryIsRefusedUnlessSticky) {
  const std::string path = write("monitor.toml", "x = 1\n");
  ASSERT_EQ(::chmod(dir_.c_str(), 0777), 0);
  FileCheck r = check_file(path, FileKind::configuration);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, "directory '" + dir_.string() + "' is writable by group or others (mode 0777)"))
      << r.error;
  EXPECT_TRUE(contains(r.error, "without the sticky bit")) << r.error;
  ASSERT_EQ(::chmod(dir_.c_str(), 0775), 0);
  EXPECT_FALSE(check_file(path, FileKind::configuration).ok);
  // Sticky (as /tmp): others cannot rename or remove a file they do not own.
  ASSERT_EQ(::chmod(dir_.c_str(), 01777), 0);
  r = check_file(path, FileKind::configuration);
  EXPECT_TRUE(r.ok) << r.error;
}

TEST_F(FileChecks, WritableAncestorDirectoryIsRefused) {
  const fs::path sub = dir_ / "etc" / "derail";
  fs::create_directories(sub);
  ::chmod((dir_ / "etc").c_str(), 0755);
  ::chmod(sub.c_str(), 0755);
  const std::string path = (sub / "monitor.toml").string();
  std::ofstream(path) << "x = 1\n";
  ::chmod(path.c_str(), 0644);
  EXPECT_TRUE(check_file(path, FileKind::configuration).ok);
  // Whoever may write dir_/etc may rename dir_/etc/derail and put another in its place.
  ASSERT_EQ(::chmod((dir_ / "etc").c_str(), 0757), 0);
  const FileCheck r = check_file(path, FileKind::configuration);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, "directory '" + (dir_ / "etc").string() + "'")) << r.error;
  ::chmod((dir_ / "etc").c_str(), 0755);
}

TEST_F(FileChecks, SizeLimitPerKind) {
  EXPECT_EQ(max_bytes(FileKind::configuration), 1024U * 1024U);
  EXPECT_EQ(max_bytes(FileKind::map), 256U * 1024U * 1024U);
  EXPECT_EQ(max_bytes(FileKind::candump_log), 32ULL * 1024U * 1024U * 1024U);
  EXPECT_EQ(max_bytes(FileKind::security), 256U * 1024U);
  EXPECT_EQ(max_bytes(FileKind::private_key), 64U * 1024U);

  const std::string path = write("big.toml", "");
  // One byte over the configuration limit, sparse (no disk used).
  ASSERT_EQ(::truncate(path.c_str(), static_cast<off_t>(max_bytes(FileKind::configuration) + 1)), 0);
  FileCheck r = check_file(path, FileKind::configuration);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, path + ": 1048577 bytes, larger than the 1 MiB allowed for a configuration file"))
      << r.error;
  // The same file is a small map.
  EXPECT_TRUE(check_file(path, FileKind::map).ok);
  ASSERT_EQ(::truncate(path.c_str(), static_cast<off_t>(max_bytes(FileKind::configuration))), 0);
  EXPECT_TRUE(check_file(path, FileKind::configuration).ok);
  // A candump log over 32 GiB (a sparse file: nothing is written).
  ASSERT_EQ(::truncate(path.c_str(), static_cast<off_t>(max_bytes(FileKind::candump_log) + 1)), 0);
  r = check_file(path, FileKind::candump_log);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, "larger than the 32 GiB allowed for a candump log file")) << r.error;
}

TEST_F(FileChecks, PrivateKeyMustBeOwnerOnly) {
  const std::string key = write("monitor_key.pem", "-----BEGIN PRIVATE KEY-----\n", 0640);
  FileCheck r = check_file(key, FileKind::private_key);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, key + ": private key readable by group or others (mode 0640)")) << r.error;
  ::chmod(key.c_str(), 0600);
  EXPECT_TRUE(check_file(key, FileKind::private_key).ok);
  ::chmod(key.c_str(), 0400);
  EXPECT_TRUE(check_file(key, FileKind::private_key).ok);
  // The same mode 0644 is fine for a certificate.
  EXPECT_TRUE(check_file(write("monitor_cert.pem", "-----BEGIN CERTIFICATE-----\n"), FileKind::security).ok);
}

TEST_F(FileChecks, OpenFileIsCheckedThroughItsDescriptor) {
  const std::string path = write("in.log", "(1.000000) can0 123#11\n");
  const int fd = ::open(path.c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  EXPECT_TRUE(check_open_file(fd, path, FileKind::candump_log).ok);
  ::fchmod(fd, 0666);
  const FileCheck r = check_open_file(fd, path, FileKind::candump_log);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.error, path + ": writable by group or others")) << r.error;
  ::close(fd);
  EXPECT_FALSE(check_open_file(-1, path, FileKind::candump_log).ok);
}

TEST(FileKindNames, Named) {
  EXPECT_EQ(to_string(FileKind::configuration), "configuration");
  EXPECT_EQ(to_string(FileKind::map), "map");
  EXPECT_EQ(to_string(FileKind::candump_log), "candump log");
  EXPECT_EQ(to_string(FileKind::security), "security");
  EXPECT_EQ(to_string(FileKind::private_key), "private key");
}

}  // namespace
}  // namespace derail::files
