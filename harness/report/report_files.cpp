#include "harness/report/report_files.h"

#include <filesystem>
#include <stdexcept>

#include "harness/image/atomic_file.h"
#include "harness/report/html_report.h"
#include "harness/report/json_report.h"
#include "harness/report/junit_report.h"

namespace glc {

std::vector<UnwrittenFile> try_write_reports(const RunReport& report,
                                             const std::string& junit_path) {
  const std::filesystem::path dir(report.out_dir);
  std::vector<UnwrittenFile> unwritten;
  const auto write = [&](const std::string& path, const std::string& content) {
    try {
      write_file_atomically(path, content);
    } catch (const std::exception& e) {
      unwritten.push_back({path, e.what()});
    }
  };
  write((dir / "results.json").string(), results_json(report));
  write((dir / "report.html").string(), report_html(report));
  if (!junit_path.empty()) write(junit_path, junit_xml(report));
  return unwritten;
}

void write_reports(const RunReport& report, const std::string& junit_path) {
  const std::vector<UnwrittenFile> unwritten = try_write_reports(report, junit_path);
  if (!unwritten.empty()) throw std::runtime_error(unwritten.front().error);
}

}  // namespace glc
