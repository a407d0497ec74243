#include "harness/grade/submission_files.h"

#include <vector>

namespace glc {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> components(const fs::path& p) {
  std::vector<fs::path> parts;
  for (const fs::path& part : p)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

bool is_not_found(const std::error_code& ec) {
  return ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory;
}

SubmissionFile refused(const std::string& message) {
  return {SubmissionFile::Problem::refused, message};
}

}  // namespace

std::string path_error_text(const std::error_code& ec) {
  return ec == std::errc::too_many_symbolic_link_levels ? "symbolic link loop" : ec.message();
}

bool path_is_inside(const fs::path& folder, const fs::path& path) {
  const std::vector<fs::path> outer = components(folder), inner = components(path);
  if (inner.size() <= outer.size()) return false;
  for (std::size_t i = 0; i < outer.size(); ++i)
    if (outer[i] != inner[i]) return false;
  return true;
}

SubmissionFile check_submission_file(const fs::path& folder, const std::string& name) {
  std::error_code ec;
  const fs::path root = fs::canonical(folder, ec);
  if (ec) return refused(folder.string() + ": " + path_error_text(ec) + ", expected a folder");
  // canonical resolves every link on the way, as the kernel will when the file is opened.
  const fs::path target = fs::canonical(folder / name, ec);
  if (ec && is_not_found(ec)) return {SubmissionFile::Problem::missing, ""};
  if (ec) return refused(name + ": " + path_error_text(ec) + ", expected a file");
  if (!path_is_inside(root, target))
    return refused(name +
                   ": symbolic link out of the submission folder, expected a file inside it");
  if (!fs::is_regular_file(fs::status(target, ec)) || ec)
    return {SubmissionFile::Problem::missing, ""};
  return {};
}

}  // namespace glc
