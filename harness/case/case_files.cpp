#include "harness/case/case_files.h"

#include <filesystem>
#include <set>
#include <stdexcept>
#include <system_error>

namespace glc {
namespace {

namespace fs = std::filesystem;

bool is_not_found(const std::error_code& ec) {
  return ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory;
}

std::invalid_argument unexaminable(const fs::path& path, const std::error_code& ec,
                                   const char* expected) {
  const std::string what =
      ec == std::errc::too_many_symbolic_link_levels ? "symbolic link loop" : ec.message();
  return std::invalid_argument(path.string() + ": " + what + ", expected " + expected);
}

// The .yaml files under `folder`, with the error_code overloads throughout: a loop or an
// unreadable folder becomes a message naming it instead of an uncaught filesystem_error.
void add_folder(const fs::path& folder, std::set<std::string>& files) {
  std::error_code ec;
  fs::recursive_directory_iterator it(folder, ec);
  if (ec) throw unexaminable(folder, ec, "a readable folder of cases");
  fs::path last = folder;  // the entry the iterator descends from when it fails
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    last = it->path();
    if (last.extension() != ".yaml") continue;
    std::error_code entry_ec;
    const fs::file_status status = it->status(entry_ec);
    if (entry_ec && !is_not_found(entry_ec))
      throw unexaminable(last, entry_ec, "a case file or folder");
    if (fs::is_regular_file(status)) files.insert(last.lexically_normal().string());
  }
  if (ec) throw unexaminable(last, ec, "a readable folder of cases");
}

}  // namespace

std::vector<std::string> discover_case_files(const std::vector<std::string>& paths) {
  std::set<std::string> files;
  for (const std::string& p : paths) {
    std::error_code ec;
    const fs::file_status status = fs::status(p, ec);
    if (ec && !is_not_found(ec)) throw unexaminable(p, ec, "a case file or folder");
    if (fs::is_regular_file(status)) {
      files.insert(fs::path(p).lexically_normal().string());
    } else if (fs::is_directory(status)) {
      add_folder(p, files);
    } else {
      throw std::invalid_argument(p + ": no such case file or folder");
    }
  }
  return {files.begin(), files.end()};
}

}  // namespace glc
