// Where `glconform grade --out DIR` writes: the class files (class.csv, index.html) at DIR/,
// each student's own folder, the one handed out, in DIR/students/<id>/ (report.html,
// results.json in Gradescope's format, the images of the items the student may see), and the
// staff's view of that student (the suite's report.html and results.json with every item's
// images and case) in DIR/staff/<id>/, so that no student id, whatever the folder is called
// (`class.csv`, `index.html`, `students`), lands on a class file or on another student.
#pragma once

#include <filesystem>
#include <string>

namespace glc {

// The folders under DIR that hold one folder per student: the students' own, the staff's.
inline constexpr const char* kStudentsFolder = "students";
inline constexpr const char* kStaffFolder = "staff";

// True when `id` is one folder name: not empty, not "." or "..", without '/' or NUL. A
// submission folder's name always is one; anything else could name a path outside DIR/students/.
bool is_student_id(const std::string& id);

// DIR/students/<id>. Throws std::invalid_argument when `id` is not a student id.
std::filesystem::path student_folder(const std::string& out_dir, const std::string& id);

// DIR/staff/<id>. Throws std::invalid_argument when `id` is not a student id.
std::filesystem::path staff_folder(const std::string& out_dir, const std::string& id);

// The links from DIR/index.html to the student's report, "students/<id>/report.html", and to
// the staff's, "staff/<id>/report.html", the id percent-encoded.
std::string student_report_href(const std::string& id);
std::string staff_report_href(const std::string& id);

}  // namespace glc
