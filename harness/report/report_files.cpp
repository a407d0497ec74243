#include "harness/report/report_files.h"

#include <filesystem>

#include "harness/report/atomic_file.h"
#include "harness/report/html_report.h"
#include "harness/report/json_report.h"
#include "harness/report/junit_report.h"

namespace glc {

void write_reports(const RunReport& report, const std::string& junit_path) {
  const std::filesystem::path dir(report.out_dir);
  write_file_atomically((dir / "results.json").string(), results_json(report));
  write_file_atomically((dir / "report.html").string(), report_html(report));
  if (!junit_path.empty()) write_file_atomically(junit_path, junit_xml(report));
}

}  // namespace glc
