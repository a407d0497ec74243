#include "harness/grade/submission_files.h"

#include <algorithm>
#include <cctype>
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

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// Whether a becomes b by one insertion, deletion or substitution (Levenshtein distance 1).
bool one_edit_apart(const std::string& a, const std::string& b) {
  const std::string& shorter = a.size() <= b.size() ? a : b;
  const std::string& longer = a.size() <= b.size() ? b : a;
  if (longer.size() - shorter.size() > 1) return false;
  std::size_t i = 0;
  while (i < shorter.size() && shorter[i] == longer[i]) ++i;
  if (i == longer.size()) return false;  // equal
  const std::size_t skip = shorter.size() == longer.size() ? 1 : 0;
  return shorter.compare(i + skip, std::string::npos, longer, i + 1, std::string::npos) == 0;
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

std::string near_miss(const fs::path& folder, const std::string& name) {
  const fs::path wanted(name);
  const std::string file = wanted.filename().string();
  std::error_code ec;
  std::vector<std::string> found;
  for (fs::directory_iterator it(folder / wanted.parent_path(), ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string candidate = it->path().filename().string();
    if (candidate != file && (lower(candidate) == lower(file) || one_edit_apart(candidate, file)))
      found.push_back(candidate);
  }
  if (found.empty()) return "";
  std::sort(found.begin(), found.end());
  return (wanted.parent_path() / found.front()).string();
}

}  // namespace glc
