#include "harness/backends/dynamic_library.h"

#include <dlfcn.h>

namespace glc {

DynamicLibrary::DynamicLibrary(const std::vector<std::string>& file_names) {
  for (const std::string& file : file_names) {
    handle_ = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle_ != nullptr) return;
    if (!error_.empty()) error_ += "; ";
    error_ += dlerror();
  }
}

void* DynamicLibrary::symbol(const char* name) const {
  return handle_ == nullptr ? nullptr : dlsym(handle_, name);
}

}  // namespace glc
