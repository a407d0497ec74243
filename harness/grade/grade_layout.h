// Where `glconform grade --out DIR` writes: the class files (class.csv, index.html) at DIR/,
// each student's report in DIR/students/<id>/, so that no student id, whatever the folder is
// called (`class.csv`, `index.html`, `students`), lands on a class file or on another student.
#pragma once

#include <filesystem>
#include <string>

namespace glc {

// The folder under DIR that holds one folder per student.
inline constexpr const char* kStudentsFolder = "students";

// True when `id` is one folder name: not empty, not "." or "..", without '/' or NUL. A
// submission folder's name always is one; anything else could name a path outside DIR/students/.
bool is_student_id(const std::string& id);

// DIR/students/<id>. Throws std::invalid_argument when `id` is not a student id.
std::filesystem::path student_folder(const std::string& out_dir, const std::string& id);

// The link from DIR/index.html to the student's report: "students/<id>/report.html", the id
// percent-encoded.
std::string student_report_href(const std::string& id);

}  // namespace glc
