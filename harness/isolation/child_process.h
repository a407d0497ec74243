// Running a program as a child with a deadline: what isolated renders (isolated_render.h) and
// the timing children of `glconform bench` share. POSIX only (posix_spawn, waitpid, RLIMIT_AS).
#pragma once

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

// "killed by signal 11 (Segmentation fault)" for a wait status that ended in a signal.
std::string signal_text(int wait_status);

// The whole file as text; "" when it cannot be read.
std::string read_text_file(const std::string& path);

// Limits this process's address space (RLIMIT_AS), as a child does before loading Mesa.
void limit_own_address_space(long mib);

// Asks the kernel to kill this process when its parent dies, so a child left on an endless
// shader does not outlive a parent that crashed or was killed. Returns false when the parent
// is already gone.
bool die_with_parent();

}  // namespace glc
