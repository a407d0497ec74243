// Mesa's libraries are opened at run time, not linked, so that a machine without them still runs
// the reference and the golden checks, and a Mesa backend there reports `not supported` with the
// reason instead of the program failing to start.
#pragma once

#include <string>
#include <vector>

namespace glc {

class DynamicLibrary {
 public:
  // Tries each file name in turn; the library stays loaded for the life of the process (Mesa
  // does not support being unloaded and loaded again).
  explicit DynamicLibrary(const std::vector<std::string>& file_names);

  bool loaded() const { return handle_ != nullptr; }
  const std::string& error() const { return error_; }  // why loading failed
  void* symbol(const char* name) const;                // nullptr when absent

  template <typename Fn>
  bool bind(const char* name, Fn& fn) const {
    fn = reinterpret_cast<Fn>(symbol(name));
    return fn != nullptr;
  }

 private:
  void* handle_ = nullptr;
  std::string error_;
};

}  // namespace glc
