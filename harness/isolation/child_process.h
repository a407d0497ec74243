// Running a program as a child with a deadline: what isolated renders (isolated_render.h) and
// the timing children of `glconform bench` share. POSIX only (posix_spawn, waitpid, RLIMIT_AS).
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace glc {

// A private directory for a child's files, removed with everything in it.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "glconform");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }  // "" when it could not be made

 private:
  std::string path_;
};

struct ChildOutcome {
  std::string start_error;         // set: the program could not be started
  std::optional<int> wait_status;  // waitpid's status; nullopt: killed at the deadline
  std::string stderr_text;         // what the child wrote on stderr
};

// Starts `args[0]` with `args` and `env`, stdin from /dev/null, stdout and stderr into files in
// `dir`, and waits at most `timeout_seconds` before killing it (SIGKILL).
ChildOutcome run_child(std::vector<std::string> args, std::vector<std::string> env,
                       const std::string& dir, double timeout_seconds);

// Waits for `pid` at most `timeout_seconds`, then kills it (SIGKILL) and reaps it; the wait
// status either way. `killed` says whether the deadline passed.
int wait_or_kill(pid_t pid, double timeout_seconds, bool& killed);

// "killed by signal 11 (Segmentation fault)" for a wait status that ended in a signal.
std::string signal_text(int wait_status);

// The whole file as text; "" when it cannot be read.
std::string read_text_file(const std::string& path);

// Limits this process's address space (RLIMIT_AS) to `mib` MiB, as a worker does before loading
// Mesa. In a build with AddressSanitizer (the compile definition GLC_ADDRESS_SANITIZER, from
// the GLC_SANITIZE option) it does nothing: ASan's shadow memory alone reserves about 20 TiB of
// address space, so under any RLIMIT_AS (or RLIMIT_DATA, which counts the same private
// mappings) its next mmap fails. There the bound is add_worker_sanitizer_options's.
void limit_own_address_space(long mib);

// Adds to a worker's environment what a build with AddressSanitizer needs instead; nothing in
// an ordinary build. Under ASan the worker's ASAN_OPTIONS become detect_leaks=0, then whatever
// the environment held (so ASAN_OPTIONS=detect_leaks=1 turns leak checks back on), then
// hard_rss_limit_mb=mib (a later flag wins, so the bound always holds): ASan ends the worker
// ("hard rss limit exhausted") once its resident memory passes `mib` MiB. Leaks are not
// checked because every Mesa backend leaks at exit, inside libOSMesa or, for EGL, inside
// swrast_dri.so, which Mesa has unloaded by the time LeakSanitizer looks, so no suppression can
// name it (docs/fuzzing-and-sanitizers.md).
void add_worker_sanitizer_options(std::vector<std::string>& env, long mib);

// Asks the kernel to kill this process when its parent dies, so a child left on an endless
// shader does not outlive a parent that crashed or was killed. Returns false when the parent
// is already gone.
bool die_with_parent();

}  // namespace glc
