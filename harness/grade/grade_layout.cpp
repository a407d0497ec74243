#include "harness/grade/grade_layout.h"

#include <stdexcept>

#include "harness/report/url_path.h"
#include "harness/text/escape.h"

namespace glc {

bool is_student_id(const std::string& id) {
  return !id.empty() && id != "." && id != ".." && id.find('/') == std::string::npos &&
         id.find('\0') == std::string::npos;
}

namespace {

std::filesystem::path folder_of(const char* kind, const std::string& out_dir,
                                const std::string& id) {
  if (!is_student_id(id))
    throw std::invalid_argument("'" + printable(id) +
                                "' is not a student id, expected the name of one folder");
  return std::filesystem::path(out_dir) / kind / id;
}

}  // namespace

std::filesystem::path student_folder(const std::string& out_dir, const std::string& id) {
  return folder_of(kStudentsFolder, out_dir, id);
}

std::filesystem::path staff_folder(const std::string& out_dir, const std::string& id) {
  return folder_of(kStaffFolder, out_dir, id);
}

std::string student_report_href(const std::string& id) {
  return url_path(std::string(kStudentsFolder) + "/" + id + "/report.html");  // id holds no '/'
}

std::string staff_report_href(const std::string& id) {
  return url_path(std::string(kStaffFolder) + "/" + id + "/report.html");
}

}  // namespace glc
