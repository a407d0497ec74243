#include "harness/image/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace glc {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& what, int error) {
  throw std::runtime_error(path + ": not written: " + what + ": " + std::strerror(error));
}

// The temporary file for `target`: hidden, in the same directory (so the rename is atomic), and
// named by pid and a counter, so concurrent writers (processes or threads) never share one.
fs::path temporary_beside(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  return target.parent_path() /
         ("." + target.filename().string() + "." + std::to_string(::getpid()) + "." +
          std::to_string(counter++) + ".tmp");
}

// Writes every byte, then fsync and close, each checked; returns 0 or the errno of the first
// failure, with `what` saying which step failed.
int write_all(int fd, std::string_view content, std::string& what) {
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      what = "write failed after " + std::to_string(written) + " of " +
             std::to_string(content.size()) + " bytes";
      ::close(fd);
      return error;
    }
    written += static_cast<std::size_t>(n);
  }
  // Without fsync a full disk can surface only at writeback, after the rename has happened.
  if (::fsync(fd) != 0) {
    const int error = errno;
    what = "fsync failed";
    ::close(fd);
    return error;
  }
  if (::close(fd) != 0) {
    what = "close failed";
    return errno;
  }
  return 0;
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view content) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) fail(path, "cannot create directory " + target.parent_path().string(), ec.value());
  }
  const fs::path tmp = temporary_beside(target);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) fail(path, "cannot create " + tmp.string(), errno);
  std::string what;
  if (const int error = write_all(fd, content, what)) {
    ::unlink(tmp.c_str());
    fail(path, what, error);
  }
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail(path, "cannot rename " + tmp.string() + " into place", error);
  }
}

}  // namespace glc
