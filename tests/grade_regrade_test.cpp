// glconform grade on a real course's terms: a hanging student costs one time limit, not one per
// item; regrading one student into a class folder updates that row and folder and keeps the
// others; folders no row lists are removed; a near-miss shader name is named; the sample rubric
// grades from any directory; and the student's folder can be opened anywhere: no path of the
// grader's machine, no command line, no link out of the folder.
#include <chrono>
#include <regex>
#include <string>

#include <catch2/catch.hpp>

#include "tests/run_helpers.h"

namespace glc::test {
namespace {

const std::string kSource = GLC_SOURCE_DIR;
const fs::path kSubmissions = kSource + "/examples/grading/submissions";
const std::string kRubric = kSource + "/examples/grading/phong_rubric.yaml";

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

std::string grade(const fs::path& submissions, const fs::path& rubric, const fs::path& out,
                  const std::string& more = "") {
  return "grade " + q(submissions) + " --rubric " + q(rubric) + " --out " + q(out) + " " + more;
}

// The line of class.csv that starts with the student's id.
std::string csv_row(const fs::path& csv, const std::string& student) {
  std::istringstream lines(read_text(csv));
  for (std::string line; std::getline(lines, line);)
    if (line.starts_with(student + ",")) return line;
  return "";
}

int csv_rows(const fs::path& csv) {
  std::istringstream lines(read_text(csv));
  int n = -1;  // the header
  for (std::string line; std::getline(lines, line);) ++n;
  return n;
}

TEST_CASE("grade: a looping student costs one time limit, the rest of their items not run") {
  const fs::path dir = fresh_dir("grade_hang");
  fs::create_directories(dir / "class");
  fs::copy(kSubmissions / "dave_endless", dir / "class/dave_endless");
  fs::copy(kSubmissions / "alice_correct", dir / "class/alice_correct");
  const double timeout = 3;
  const auto start = std::chrono::steady_clock::now();
  const CommandResult r =
      run_glconform(grade(dir / "class", kRubric, dir / "out", "--timeout 3"), "LP_NUM_THREADS=1");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO(r.output << "took " << seconds << " s");
  REQUIRE(r.exit_code == 0);
  // Four items: rendering each would take 4 x 3 s; the cut-off takes one limit and the rest.
  CHECK(seconds < 2 * timeout + 2.5);
  CHECK_THAT(csv_row(dir / "out/class.csv", "dave_endless"), Catch::Contains(",timeout,"));
  const std::string report = read_text(dir / "out/students/dave_endless/report.html");
  CHECK_THAT(report, Catch::Contains("timeout: basics/ambient_diffuse: no result after 3 s"));
  std::size_t not_run = 0;
  for (std::size_t at = report.find("not run: an earlier item timed out"); at != std::string::npos;
       at = report.find("not run: an earlier item timed out", at + 1))
    ++not_run;
  CHECK(not_run == 3);
  CHECK_THAT(read_text(dir / "out/students/dave_endless/results.json"),
             Catch::Contains("\"output\": \"0 of 3 points; not run: an earlier item timed out\""));
  CHECK_THAT(csv_row(dir / "out/class.csv", "alice_correct"), Catch::Contains(",10,10,100.0,"));
}

TEST_CASE("grade: regrading one student keeps the class's other rows; stale folders go") {
  const fs::path dir = fresh_dir("grade_regrade");
  fs::create_directories(dir / "class");
  fs::copy(kSubmissions / "alice_correct", dir / "class/alice");
  fs::copy(kSubmissions / "bob_reflection", dir / "class/bob");
  REQUIRE(run_glconform(grade(dir / "class", kRubric, dir / "out")).exit_code == 0);
  REQUIRE(csv_rows(dir / "out/class.csv") == 2);
  CHECK_THAT(csv_row(dir / "out/class.csv", "bob"), Catch::Contains(",4,10,"));

  // Bob resubmits the correct shaders; only he is graded again.
  fs::create_directories(dir / "again");
  fs::copy(kSubmissions / "alice_correct", dir / "again/bob");
  const std::string alice_before = read_text(dir / "out/students/alice/report.html");
  const CommandResult r = run_glconform(grade(dir / "again", kRubric, dir / "out"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(csv_rows(dir / "out/class.csv") == 2);
  CHECK_THAT(csv_row(dir / "out/class.csv", "bob"), Catch::Contains(",10,10,"));
  CHECK_THAT(csv_row(dir / "out/class.csv", "alice"), Catch::Contains(",10,10,"));
  CHECK(read_text(dir / "out/students/alice/report.html") == alice_before);
  CHECK_THAT(read_text(dir / "out/index.html"), Catch::Contains("students/alice/report.html"));
  CHECK_THAT(r.output, Catch::Contains("1 earlier rows kept"));

  // A rubric with other items: the earlier rows no longer fit, and their folders are removed.
  write_text(dir / "other.yaml",
             "title: Other\nshaders: {vertex: phong.vert, fragment: phong.frag}\n"
             "cases_root: " +
                 (fs::path(kSource) / "cases").string() +
                 "\nexpected: reference-phong\nitems:\n  - {case: basics/ambient_diffuse, "
                 "points: 1}\n");
  const CommandResult other = run_glconform(grade(dir / "again", dir / "other.yaml", dir / "out"));
  INFO(other.output);
  REQUIRE(other.exit_code == 0);
  CHECK(csv_rows(dir / "out/class.csv") == 1);
  CHECK(!fs::exists(dir / "out/students/alice"));
  CHECK(!fs::exists(dir / "out/staff/alice"));
  CHECK(fs::exists(dir / "out/students/bob/results.json"));
  CHECK_THAT(other.output, Catch::Contains("removed the folders of alice"));
}

TEST_CASE("grade: a near-miss shader name says what was found and what the rubric asks for") {
  const fs::path dir = fresh_dir("grade_near_miss");
  fs::create_directories(dir / "class/erin");
  fs::copy_file(kSubmissions / "alice_correct/phong.vert", dir / "class/erin/phong.vert");
  fs::copy_file(kSubmissions / "alice_correct/phong.frag", dir / "class/erin/Phong.frag");
  fs::create_directories(dir / "class/finn");
  fs::copy_file(kSubmissions / "alice_correct/phong.vert", dir / "class/finn/phong.vrt");
  fs::copy_file(kSubmissions / "alice_correct/phong.frag", dir / "class/finn/phong.frag");
  const CommandResult r = run_glconform(grade(dir / "class", kRubric, dir / "out"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(csv_row(dir / "out/class.csv", "erin"),
             Catch::Contains(",missing,") &&
                 Catch::EndsWith("missing phong.frag; found Phong.frag; the rubric asks for "
                                 "phong.frag\r"));
  CHECK_THAT(csv_row(dir / "out/class.csv", "finn"),
             Catch::Contains("found phong.vrt; the rubric asks for phong.vert"));
  CHECK_THAT(read_text(dir / "out/students/erin/report.html"),
             Catch::Contains("found Phong.frag; the rubric asks for phong.frag"));
}

TEST_CASE("grade: the sample rubric grades from any directory, and a student folder stands alone") {
  const fs::path dir = fresh_dir("grade_elsewhere");
  fs::create_directories(dir / "class");
  fs::copy(kSubmissions / "bob_reflection", dir / "class/bob");
  fs::copy(kSubmissions / "carol_syntax", dir / "class/carol");
  // No --cases-root: the rubric's cases_root is relative to the rubric's folder.
  const CommandResult r = run_glconform(grade(dir / "class", kRubric, dir / "out"), "cd / &&");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(csv_row(dir / "out/class.csv", "bob"), Catch::Contains(",4,10,"));
  for (const char* student : {"bob", "carol"}) {
    const fs::path folder = dir / "out/students" / student;
    const std::string report = read_text(folder / "report.html");
    INFO(student << ": " << report);
    CHECK_THAT(report, !Catch::Contains(kSource) && !Catch::Contains(dir.string()));
    CHECK_THAT(report, !Catch::Contains("glconform grade") && !Catch::Contains("glconform 0."));
    CHECK_THAT(report, !Catch::Contains(".yaml") && !Catch::Contains("../"));
    CHECK_THAT(read_text(folder / "results.json"), !Catch::Contains(kSource));
    // Every link of the report names a file in the folder.
    const std::regex link("(?:src|href)=\"([^\"]*)\"");
    for (std::sregex_iterator m(report.begin(), report.end(), link), end; m != end; ++m) {
      INFO((*m)[1].str());
      CHECK(fs::is_regular_file(folder / (*m)[1].str()));
    }
  }
  const std::string bob = read_text(dir / "out/students/bob/report.html");
  CHECK_THAT(bob, Catch::Contains("images/item3/reference.png") &&
                      Catch::Contains("images/item3/yours.png") &&
                      Catch::Contains("images/item3/difference.png"));
  // The compiler's log once, at the top.
  const std::string carol = read_text(dir / "out/students/carol/report.html");
  const std::size_t first = carol.find("compile failed");
  REQUIRE(first != std::string::npos);
  CHECK(carol.find("compile failed", first + 1) == std::string::npos);
  // The class page, for staff: the histogram and each item's pass rate.
  const std::string index = read_text(dir / "out/index.html");
  CHECK_THAT(index, Catch::Contains("<h2>Scores</h2>") && Catch::Contains("pass rate") &&
                        Catch::Contains("1 of 2"));
  CHECK_THAT(index, Catch::Contains("staff/bob/report.html"));
}

}  // namespace
}  // namespace glc::test
