#include "harness/isolation/worker_process.h"

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>

#include "harness/isolation/child_process.h"
#include "harness/isolation/worker_request.h"

namespace glc {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

std::string read_from(const std::string& path, long offset) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(offset);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

int milliseconds_until(Clock::time_point t) {
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(t - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(ms, 0, 1000 * 1000));
}

// waitpid until `patience` has passed, then SIGKILL and waitpid; the wait status.
int reap(pid_t pid, std::chrono::milliseconds patience) {
  bool killed = false;
  return wait_or_kill(pid, std::chrono::duration<double>(patience).count(), killed);
}

}  // namespace

std::unique_ptr<WorkerProcess> WorkerProcess::start(const std::string& program,
                                                    std::vector<std::string> env,
                                                    long address_space_mib, std::string& error) {
  std::unique_ptr<WorkerProcess> w(new WorkerProcess);
  w->dir_ = std::make_unique<TempDir>("glconform-worker");
  if (w->dir_->path().empty()) {
    error = "cannot make a temporary directory";
    return nullptr;
  }
  int sv[2] = {-1, -1};
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    error = std::string("cannot make the worker's socket: ") + std::strerror(errno);
    return nullptr;
  }
  // The child's end above 3, so that the dup2 onto 0 and 3 never meets the same descriptor.
  const int child_end = fcntl(sv[1], F_DUPFD_CLOEXEC, 10);
  close(sv[1]);
  w->socket_ = sv[0];
  const std::string out = w->dir_->path() + "/stdout";
  w->stderr_path_ = w->dir_->path() + "/stderr";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, child_end, 0);
  posix_spawn_file_actions_adddup2(&actions, child_end, kWorkerAnswerFd);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, 2, w->stderr_path_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<std::string> args = {program, "worker"};
  for (std::string& a : serve_arguments(address_space_mib)) args.push_back(std::move(a));
  std::vector<char*> argv = c_strings(args), envp = c_strings(env);
  pid_t pid = -1;
  const int rc = child_end < 0
                     ? errno
                     : posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (child_end >= 0) close(child_end);
  if (rc != 0) {
    error = "cannot start " + program + ": " + std::strerror(rc);
    return nullptr;  // the destructor closes the socket
  }
  w->pid_ = pid;
  return w;
}

WorkerProcess::~WorkerProcess() {
  end(false);
}

void WorkerProcess::end(bool kill_now) {
  if (socket_ >= 0) close(socket_);
  socket_ = -1;
  if (pid_ <= 0) return;
  if (kill_now) kill(pid_, SIGKILL);
  reap(pid_, std::chrono::milliseconds(kill_now ? 0 : 2000));
  pid_ = -1;
}

WorkerAnswer WorkerProcess::ask(const std::string& line, double timeout_seconds,
                                double grace_seconds, const std::function<void()>& after_grace) {
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(timeout_seconds));
  auto grace = start + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(grace_seconds));
  bool graced = !after_grace || grace_seconds <= 0 || grace >= deadline;
  last_thread = std::this_thread::get_id();
  ++renders_;
  WorkerAnswer answer;
  // What the worker wrote since the last answer, its start-up included, belongs to this one.
  const long offset = stderr_read_;
  const std::string message = line + "\n";
  bool sent = send(socket_, message.data(), message.size(), MSG_NOSIGNAL) ==
              static_cast<ssize_t>(message.size());
  for (bool reading = sent; reading;) {
    if (const std::size_t eol = pending_.find('\n'); eol != std::string::npos) {
      const std::optional<int> code = parse_answer_line(pending_.substr(0, eol));
      pending_.erase(0, eol + 1);
      if (code) {
        answer.code = *code;
        answer.stderr_text = read_from(stderr_path_, offset);
        stderr_read_ = offset + static_cast<long>(answer.stderr_text.size());
        return answer;
      }
      continue;  // not an answer: nothing else is ever written there, so ignore it
    }
    const auto now = Clock::now();
    if (now >= deadline) {
      end(true);
      answer.ended = WorkerAnswer::Ended::timed_out;
      answer.stderr_text = read_from(stderr_path_, offset);
      return answer;
    }
    if (!graced && now >= grace) {
      graced = true;
      after_grace();
      continue;
    }
    pollfd p{socket_, POLLIN, 0};
    const int ready =
        poll(&p, 1, milliseconds_until(graced ? deadline : std::min(grace, deadline)));
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    char buf[256];
    const ssize_t n = recv(socket_, buf, sizeof buf, 0);
    if (n > 0)
      pending_.append(buf, static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR)
      reading = false;  // the worker closed its end: it ended
  }
  // The worker ended without answering (a crash, an exit): its wait status.
  if (socket_ >= 0) close(socket_);
  socket_ = -1;
  answer.ended = WorkerAnswer::Ended::exited;
  answer.wait_status =
      reap(pid_, std::chrono::milliseconds(std::max(100, milliseconds_until(deadline))));
  pid_ = -1;
  answer.stderr_text = read_from(stderr_path_, offset);
  return answer;
}

void WorkerProcess::lower_priority() {
  if (pid_ <= 0) return;
  lowered_ = true;
  const std::string tasks = "/proc/" + std::to_string(pid_) + "/task";
  DIR* d = opendir(tasks.c_str());
  if (d == nullptr) {
    setpriority(PRIO_PROCESS, static_cast<id_t>(pid_), 19);
    return;
  }
  while (const dirent* e = readdir(d)) {
    const long tid = std::strtol(e->d_name, nullptr, 10);
    if (tid > 0) setpriority(PRIO_PROCESS, static_cast<id_t>(tid), 19);
  }
  closedir(d);
}

}  // namespace glc
