#include "harness/explore/scene_file.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "harness/backends/catalog.h"

namespace glc {

LoadedCase write_and_load(const CaseNode& doc, const std::string& path, const std::string& header) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << write_case_yaml(doc, header);
    if (!out.flush()) throw std::runtime_error(path + ": not written");
  }
  return load_case(path, p.parent_path().string(), backend_vocabulary());
}

}  // namespace glc
