// The output layout of glconform grade: class files at DIR/, each student under
// DIR/students/<id>/, and no id that could name a path elsewhere.
#include "harness/grade/grade_layout.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "harness/text/escape.h"

TEST_CASE("a student's folder is under students/, so ids named like class files do not collide") {
  CHECK(glc::student_folder("out", "alice") == std::filesystem::path("out/students/alice"));
  CHECK(glc::student_folder("out", "class.csv") == std::filesystem::path("out/students/class.csv"));
  CHECK(glc::student_folder("out", "index.html") ==
        std::filesystem::path("out/students/index.html"));
  CHECK(glc::student_folder("out", "students") == std::filesystem::path("out/students/students"));
}

TEST_CASE("an id that is not one folder name is refused rather than written outside students/") {
  const std::vector<std::string> bad = {"", ".", "..", "a/b", "/etc", "../x", {"a\0b", 3}};
  for (const std::string& id : bad) {
    INFO("id '" << id << "'");
    CHECK(!glc::is_student_id(id));
    CHECK_THROWS_WITH(
        glc::student_folder("out", id),
        "'" + glc::printable(id) + "' is not a student id, expected the name of one folder");
  }
  for (const std::string id : {"alice", "...", ".hidden", "smith, \"jo\"", "=1"})
    CHECK(glc::is_student_id(id));
}

TEST_CASE("index.html links each student's report under students/, the id percent-encoded") {
  CHECK(glc::student_report_href("class.csv") == "students/class.csv/report.html");
  CHECK(glc::student_report_href("smith, \"jo\"") == "students/smith%2C%20%22jo%22/report.html");
  CHECK(glc::student_report_href("a?c#d") == "students/a%3Fc%23d/report.html");
}
