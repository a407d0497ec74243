// A full disk for the tests of file writing, without root: `body` runs in a child process whose
// files may not grow past `max_bytes` (RLIMIT_FSIZE, with SIGXFSZ ignored), so a write past it
// fails with EFBIG as it would with ENOSPC.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <exception>
#include <functional>
#include <string>

namespace glc::test {

// What the exception `body` threw says, "" when it threw nothing, or a line saying how the child
// ended when it did not end normally.
inline std::string error_with_file_limit(rlim_t max_bytes, const std::function<void()>& body) {
  int out[2];
  if (::pipe(out) != 0) return "pipe failed";
  const pid_t pid = ::fork();
  if (pid < 0) return "fork failed";
  if (pid == 0) {
    ::close(out[0]);
    const rlimit limit{max_bytes, max_bytes};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    ::signal(SIGXFSZ, SIG_IGN);
    std::string message;
    try {
      body();
    } catch (const std::exception& e) {
      message = e.what();
    }
    const ssize_t written = ::write(out[1], message.data(), message.size());
    ::_exit(written == static_cast<ssize_t>(message.size()) ? 0 : 1);
  }
  ::close(out[1]);
  std::string message;
  char buffer[4096];
  for (ssize_t n; (n = ::read(out[0], buffer, sizeof buffer)) != 0;)
    if (n > 0) message.append(buffer, static_cast<std::size_t>(n));
  ::close(out[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return "the child did not finish (status " + std::to_string(status) + ")";
  return message;
}

}  // namespace glc::test
