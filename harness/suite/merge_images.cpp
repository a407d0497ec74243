#include "harness/suite/merge_images.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "harness/image/atomic_file.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& what, int error) {
  throw std::runtime_error(path + ": not written: " + what + ": " + std::strerror(error));
}

void copy_bytes(const std::string& from, const std::string& to) {
  std::ifstream in(from, std::ios::binary);
  if (!in) fail(to, "cannot read " + from, errno);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) fail(to, "cannot read " + from, errno ? errno : EIO);
  write_file_atomically(to, bytes.str());
}

}  // namespace

std::vector<std::string> report_images(const RunReport& report) {
  std::vector<std::string> images;
  std::set<std::string> seen;
  for (const ComparisonRecord& r : report.records)
    for (const std::string* image : {&r.expected.image, &r.actual.image, &r.heatmap, &r.error_mask})
      if (!image->empty() && seen.insert(*image).second) images.push_back(*image);
  return images;
}

bool inside_report(const std::string& relative_path) {
  const fs::path p(relative_path);
  if (p.empty() || p.is_absolute() || p.has_root_name()) return false;
  for (const fs::path& part : p)
    if (part == "..") return false;
  return true;
}

void place_file(const std::string& from, const std::string& to) {
  std::error_code ec;
  if (fs::equivalent(from, to, ec)) return;  // already this file (the same merge again)
  const fs::path target(to);
  fs::create_directories(target.parent_path(), ec);
  if (ec) fail(to, "cannot create " + target.parent_path().string(), ec.value());
  const fs::path temporary = target.parent_path() / ("." + target.filename().string() + "." +
                                                     std::to_string(::getpid()) + ".link.tmp");
  ::unlink(temporary.c_str());
  if (::link(from.c_str(), temporary.c_str()) != 0) {
    copy_bytes(from, to);  // another file system, or one without hard links
    return;
  }
  if (::rename(temporary.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail(to, "rename failed", error);
  }
}

}  // namespace glc
