// One persistent worker (docs/workers.md): a child started as `PROGRAM worker --serve
// --address-space-mib N` with a fixed environment, asked for one render at a time over a socket
// on its stdin and fd 3 (worker_request.h). A render that crashes the worker or runs past its
// deadline ends the worker; the pool (worker_pool.h) then starts another for the next render.
#pragma once

#include <sys/types.h>

#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "harness/isolation/child_process.h"

namespace glc {

struct WorkerAnswer {
  enum class Ended { answered, exited, timed_out };
  Ended ended = Ended::answered;
  int code = 0;               // answered: the request's code (what a one-shot worker exits with)
  int wait_status = 0;        // exited: waitpid's status
  std::string stderr_text{};  // what the worker wrote on stderr during this request
};

class WorkerProcess {
 public:
  // Starts the worker; nullptr and `error` set when it cannot be started.
  static std::unique_ptr<WorkerProcess> start(const std::string& program,
                                              std::vector<std::string> env, long address_space_mib,
                                              std::string& error);
  ~WorkerProcess();  // closes the socket (the worker ends) and kills it if it has not
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  // Sends one request line and waits at most `timeout_seconds` for its answer; past the
  // deadline the worker is killed (SIGKILL). When `grace_seconds` pass first, `after_grace` is
  // called once (it may lower this worker's priority). After anything but an answer the worker
  // is gone.
  WorkerAnswer ask(const std::string& line, double timeout_seconds, double grace_seconds = 0,
                   const std::function<void()>& after_grace = {});

  // Gives every thread of the worker the lowest CPU priority (nice 19). An unprivileged
  // process cannot raise it again, so such a worker is not reused.
  void lower_priority();

  bool alive() const { return pid_ > 0; }
  bool lowered() const { return lowered_; }
  int renders() const { return renders_; }
  std::thread::id last_thread{};  // the thread that last asked it (the pool's affinity)

 private:
  WorkerProcess() = default;
  void end(bool kill_now);  // closes the socket, kills (now, or if it lingers), reaps

  pid_t pid_ = -1;
  int socket_ = -1;
  std::unique_ptr<TempDir> dir_{};  // stdout and stderr of the worker
  std::string stderr_path_{};
  std::string pending_{};  // bytes read past the last answer line
  long stderr_read_ = 0;   // how much of the stderr file earlier answers took
  int renders_ = 0;
  bool lowered_ = false;
};

}  // namespace glc
