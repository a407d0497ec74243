#include "harness/case/case_files.h"

#include <filesystem>
#include <set>
#include <stdexcept>

namespace glc {

namespace fs = std::filesystem;

std::vector<std::string> discover_case_files(const std::vector<std::string>& paths) {
  std::set<std::string> files;
  for (const std::string& p : paths) {
    if (fs::is_regular_file(p)) {
      files.insert(fs::path(p).lexically_normal().string());
      continue;
    }
    if (!fs::is_directory(p)) throw std::invalid_argument(p + ": no such case file or folder");
    for (const auto& entry : fs::recursive_directory_iterator(p))
      if (entry.is_regular_file() && entry.path().extension() == ".yaml")
        files.insert(entry.path().lexically_normal().string());
  }
  return {files.begin(), files.end()};
}

}  // namespace glc
