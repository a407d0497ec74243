// glconform grade end to end on examples/grading/ (the Gradescope format, visibility, the
// cost of a hang and regrading are in grade_gradescope_test.cpp and grade_regrade_test.cpp):
// the sample class graded against the Phong rubric (a correct student, one using the reflection
// vector, one that does not compile, one with an endless loop), a missing shader, CSV quoting,
// students named like the class files, symbolic link loops and shaders linked out of their folder,
// bad rubrics refused with FILE:LINE:COL and nothing written, and a folder item's points split over
// its cases.
#include <map>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "harness/case/load_case.h"
#include "harness/grade/grade_rubric.h"
#include "tests/csv_oracle.h"
#include "tests/run_helpers.h"

namespace glc::test {
namespace {

const std::string kSource = GLC_SOURCE_DIR;
const std::string kRubric = kSource + "/examples/grading/phong_rubric.yaml";

const fs::path kCorrect = kSource + "/examples/grading/submissions/alice_correct";
// One item the sample's correct student passes: a point for a student graded fully.
const std::string kOneItemRubric =
    "title: One item\nshaders: {vertex: phong.vert, fragment: phong.frag}\n"
    "items:\n  - {case: basics/ambient_diffuse, expected: reference-phong, points: 1}\n";

std::string in_quotes(const fs::path& p) {
  return "'" + p.string() + "'";
}

std::string grade_args(const fs::path& submissions, const fs::path& rubric, const fs::path& out,
                       const std::string& more = "") {
  return "grade " + in_quotes(submissions) + " --rubric " + in_quotes(rubric) + " --out " +
         in_quotes(out) + " --cases-root " + in_quotes(kSource + "/cases") + " " + more;
}

// A copy of the sample's correct student at `to`.
void copy_correct(const fs::path& to) {
  fs::create_directories(to);
  fs::copy(kCorrect, to);
}

// Every file under `dir`, concatenated.
std::string all_files_text(const fs::path& dir) {
  std::string text;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) text += read_text(e.path());
  return text;
}

TEST_CASE("grade: the sample class gets its marks, one report per student and a class CSV") {
  const fs::path out = fresh_dir("grade_class");
  // The four students of the README's table (others added to the sample grade elsewhere).
  const fs::path submissions = out.parent_path() / "grade_class_submissions";
  fs::remove_all(submissions);
  fs::create_directories(submissions);
  for (const char* s : {"alice_correct", "bob_reflection", "carol_syntax", "dave_endless"})
    fs::copy(kSource + "/examples/grading/submissions/" + s, submissions / s);
  // The endless student's renders each hold a core until killed: one llvmpipe thread apiece
  // (pixels do not depend on the thread count) and a limit well above a normal render's 0.3 s
  // keep the other students' renders clear of it on a busy machine.
  const CommandResult r =
      run_glconform(grade_args(submissions, kRubric, out, "-j 4 --timeout 5"), "LP_NUM_THREADS=1");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("4 students, mean 3.5 of 10 points (35.0%); compile "
                                       "errors: 1, missing files: 0, timeouts: 1"));
  const auto rows = csv_by_student(out / "class.csv");
  REQUIRE(rows.size() == 4);
  const std::vector<std::string> order = {"alice_correct", "bob_reflection", "carol_syntax",
                                          "dave_endless"};
  const auto lines = parse_csv(read_text(out / "class.csv"));
  for (std::size_t i = 0; i < order.size(); ++i) CHECK(lines[i + 1][0] == order[i]);

  const auto& alice = rows.at("alice_correct");
  CHECK(alice.at("points") == "10");
  CHECK(alice.at("max_points") == "10");
  CHECK(alice.at("percent") == "100.0");
  CHECK(alice.at("status") == "graded");
  for (const char* item : {"basics/ambient_diffuse", "directional/positional", "basics/specular_32",
                           "shading/coarse_phong"}) {
    CHECK(alice.at(item) == "pass");
    CHECK(std::stoi(alice.at(std::string(item) + " max LSB")) <= 1);
  }

  // (r . v)^n draws a smaller highlight than GL's (n . h)^n: only the specular items fail.
  const auto& bob = rows.at("bob_reflection");
  CHECK(bob.at("points") == "4");
  CHECK(bob.at("status") == "graded");
  CHECK(bob.at("basics/ambient_diffuse") == "pass");
  CHECK(bob.at("directional/positional") == "pass");
  CHECK(bob.at("basics/specular_32") == "fail");
  CHECK(bob.at("shading/coarse_phong") == "fail");
  CHECK(std::stoi(bob.at("basics/specular_32 max LSB")) > 10);

  const auto& carol = rows.at("carol_syntax");
  CHECK(carol.at("points") == "0");
  CHECK(carol.at("status") == "compile_error");
  CHECK_THAT(carol.at("note"), Catch::StartsWith("phong.frag: 0:") && Catch::Contains("error"));
  CHECK(carol.at("basics/specular_32 max LSB").empty());

  const auto& dave = rows.at("dave_endless");
  CHECK(dave.at("points") == "0");
  CHECK(dave.at("status") == "timeout");
  CHECK_THAT(dave.at("note"), Catch::Contains("no result after 5 s"));

  for (const std::string& student : order) {
    CHECK(fs::exists(out / "students" / student / "report.html"));
    CHECK(fs::exists(out / "students" / student / "results.json"));
    CHECK_THAT(read_text(out / "index.html"),
               Catch::Contains("href=\"students/" + student + "/report.html\""));
  }
  // The staff's view of each student is the suite's report, with every item's images.
  CHECK(fs::exists(out / "staff/bob_reflection/images/basics/specular_32/heat.png"));
  CHECK(fs::exists(out / "staff/alice_correct/images/basics/specular_32/expected.png"));
  CHECK_THAT(read_text(out / "staff/alice_correct/report.html"),
             Catch::Contains("<h2>Assignment 3: per-fragment Phong shading, student "
                             "alice_correct: 10 of 10 points"));
  // The student's own folder: Reference | Yours | Difference per item, the log once.
  CHECK(fs::exists(out / "students/bob_reflection/images/item3/difference.png"));
  CHECK(fs::exists(out / "students/alice_correct/images/item3/reference.png"));
  CHECK_THAT(read_text(out / "students/carol_syntax/report.html"),
             Catch::Contains("compile failed"));
  // The score heads the student's page.
  CHECK_THAT(read_text(out / "students/alice_correct/report.html"),
             Catch::Contains("<strong>Assignment 3: per-fragment Phong shading: 10 of 10 points "
                             "(100.0%)</strong>"));
  CHECK_THAT(read_text(out / "students/bob_reflection/report.html"),
             Catch::Contains("0 of 3 points"));
}

TEST_CASE("grade: a missing shader is that student's result and odd ids stay whole in the CSV") {
  const fs::path dir = fresh_dir("grade_missing");
  fs::create_directories(dir / "class/erin");
  fs::copy_file(kCorrect / "phong.vert", dir / "class/erin/phong.vert");
  copy_correct(dir / "class/smith, \"jo\"");
  write_text(dir / "rubric.yaml", kOneItemRubric);
  const CommandResult r =
      run_glconform(grade_args(dir / "class", dir / "rubric.yaml", dir / "out"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const auto rows = csv_by_student(dir / "out/class.csv");
  REQUIRE(rows.size() == 2);
  CHECK(rows.at("erin").at("status") == "missing");
  CHECK(rows.at("erin").at("note") == "missing phong.frag");
  CHECK(rows.at("erin").at("points") == "0");
  CHECK(rows.at("smith, \"jo\"").at("points") == "1");
  CHECK(fs::exists(dir / "out/students/erin/report.html"));
  CHECK_THAT(read_text(dir / "out/index.html"),
             Catch::Contains("href=\"students/smith%2C%20%22jo%22/report.html\""));
}

TEST_CASE("grade: students named class.csv and index.html get reports apart from the class files") {
  const fs::path dir = fresh_dir("grade_layout");
  const std::vector<std::string> ids = {"class.csv", "index.html", "students"};
  for (const std::string& id : ids) copy_correct(dir / "class" / id);
  write_text(dir / "rubric.yaml", kOneItemRubric);
  const CommandResult r =
      run_glconform(grade_args(dir / "class", dir / "rubric.yaml", dir / "out"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  REQUIRE(fs::is_regular_file(dir / "out/class.csv"));
  REQUIRE(fs::is_regular_file(dir / "out/index.html"));
  const auto rows = csv_by_student(dir / "out/class.csv");
  REQUIRE(rows.size() == 3);
  const std::string index = read_text(dir / "out/index.html");
  for (const std::string& id : ids) {
    CHECK(rows.at(id).at("points") == "1");
    CHECK(fs::is_regular_file(dir / "out/students" / id / "report.html"));
    CHECK(fs::is_regular_file(dir / "out/students" / id / "results.json"));
    CHECK_THAT(index, Catch::Contains("href=\"students/" + id + "/report.html\""));
  }
}

TEST_CASE("grade: a symbolic link loop is that student's result and the others are graded") {
  const fs::path dir = fresh_dir("grade_loop");
  copy_correct(dir / "class/alice");
  fs::create_symlink("loop", dir / "class/loop");  // the student's folder itself
  fs::create_directories(dir / "class/cycle");
  fs::copy_file(kCorrect / "phong.vert", dir / "class/cycle/phong.vert");
  fs::create_symlink("a", dir / "class/cycle/phong.frag");  // phong.frag -> a -> b -> a
  fs::create_symlink("b", dir / "class/cycle/a");
  fs::create_symlink("a", dir / "class/cycle/b");
  write_text(dir / "rubric.yaml", kOneItemRubric);
  const CommandResult r =
      run_glconform(grade_args(dir / "class", dir / "rubric.yaml", dir / "out"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, !Catch::Contains("Too many levels"));
  const auto rows = csv_by_student(dir / "out/class.csv");
  REQUIRE(rows.size() == 3);
  CHECK(rows.at("alice").at("points") == "1");
  CHECK(rows.at("alice").at("status") == "graded");
  CHECK(rows.at("loop").at("status") == "missing");
  CHECK(rows.at("loop").at("note") ==
        (dir / "class/loop").string() + ": symbolic link loop, expected a folder");
  CHECK(rows.at("cycle").at("status") == "missing");
  CHECK(rows.at("cycle").at("note") == "phong.frag: symbolic link loop, expected a file");
  CHECK_THAT(read_text(dir / "out/students/cycle/report.html"),
             Catch::Contains("not rendered: phong.frag: symbolic link loop, expected a file"));
  CHECK(fs::is_regular_file(dir / "out/students/loop/report.html"));

  // The submissions folder itself a loop: bad input, nothing written.
  fs::create_symlink("self", dir / "self");
  const CommandResult self =
      run_glconform(grade_args(dir / "self", dir / "rubric.yaml", dir / "o2"));
  INFO(self.output);
  CHECK(self.exit_code == 2);
  CHECK_THAT(self.output, Catch::Contains((dir / "self").string() +
                                          ": symbolic link loop, expected a readable folder "
                                          "of submissions"));
  CHECK(!fs::exists(dir / "o2"));

  // A loop among a folder item's cases: the rubric's error at the item, nothing written.
  fs::create_directories(dir / "mine");
  fs::copy_file(kSource + "/cases/basics/ambient_diffuse.yaml", dir / "mine/ambient.yaml");
  fs::create_symlink("loop.yaml", dir / "mine/loop.yaml");
  write_text(dir / "folder_rubric.yaml",
             "title: T\nshaders: {vertex: phong.vert, fragment: phong.frag}\n"
             "items:\n  - {folder: mine, expected: reference-phong, points: 1}\n");
  const CommandResult cases =
      run_glconform(grade_args(dir / "class", dir / "folder_rubric.yaml", dir / "o3"));
  INFO(cases.output);
  CHECK(cases.exit_code == 2);
  CHECK_THAT(cases.output,
             Catch::Contains((dir / "folder_rubric.yaml").string() +
                             ":4:14: folder 'mine': " + (dir / "mine/loop.yaml").string() +
                             ": symbolic link loop, expected a case file or folder"));
  CHECK(!fs::exists(dir / "o3"));
}

TEST_CASE("grade: a shader linked out of its submission folder is refused and never read") {
  const fs::path dir = fresh_dir("grade_escape");
  // Were it read, the compiler's error would quote the identifier in the note and the report.
  const std::string secret = "glc_secret_7f3a";
  write_text(dir / "secret.frag", "void main() { gl_FragColor = vec4(" + secret + "); }\n");
  copy_correct(dir / "class/alice");
  fs::create_directories(dir / "class/thief");
  fs::copy_file(kCorrect / "phong.vert", dir / "class/thief/phong.vert");
  fs::create_symlink(dir / "secret.frag", dir / "class/thief/phong.frag");
  fs::create_directories(dir / "class/peeker");  // another student's file
  fs::copy_file(kCorrect / "phong.frag", dir / "class/peeker/phong.frag");
  fs::create_symlink("../alice/phong.vert", dir / "class/peeker/phong.vert");
  fs::create_directories(dir / "class/inner");  // a link that stays inside is followed
  fs::copy_file(kCorrect / "phong.vert", dir / "class/inner/phong.vert");
  fs::create_directories(dir / "class/inner/src");
  fs::copy_file(kCorrect / "phong.frag", dir / "class/inner/src/lit.frag");
  fs::create_symlink("src/lit.frag", dir / "class/inner/phong.frag");
  write_text(dir / "rubric.yaml", kOneItemRubric);
  const CommandResult r =
      run_glconform(grade_args(dir / "class", dir / "rubric.yaml", dir / "out"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const auto rows = csv_by_student(dir / "out/class.csv");
  REQUIRE(rows.size() == 4);
  const std::string refused =
      ": symbolic link out of the submission folder, expected a file "
      "inside it";
  CHECK(rows.at("thief").at("status") == "missing");
  CHECK(rows.at("thief").at("note") == "phong.frag" + refused);
  CHECK(rows.at("thief").at("points") == "0");
  CHECK(rows.at("peeker").at("status") == "missing");
  CHECK(rows.at("peeker").at("note") == "phong.vert" + refused);
  CHECK(rows.at("inner").at("points") == "1");
  CHECK(rows.at("alice").at("points") == "1");
  CHECK_THAT(read_text(dir / "out/students/thief/report.html"),
             Catch::Contains("phong.frag" + refused));
  CHECK_THAT(r.output, !Catch::Contains(secret));
  CHECK_THAT(all_files_text(dir / "out"), !Catch::Contains(secret));
}

TEST_CASE("grade: a bad rubric exits 2 with FILE:LINE:COL and writes nothing") {
  const fs::path dir = fresh_dir("grade_bad");
  fs::create_directories(dir / "class/someone");
  struct Bad {
    const char* rubric;
    const char* message;
  };
  const std::string head = "title: T\nshaders: {vertex: a.vert, fragment: a.frag}\nitems:\n";
  const Bad bad[] = {
      {"  - {case: basics/ambient_diffuse, expected: reference-phong, pionts: 1}\n",
       ":4:63: unknown key 'pionts' (did you mean 'points'?)"},
      {"  - {case: basics/no_such_case, expected: reference-phong, points: 1}\n",
       ":4:12: case 'basics/no_such_case' not found beside the rubric"},
      {"  - {case: basics/ambient_diffuse, expected: reference-phogn, points: 1}\n",
       ":4:46: unknown value 'reference-phogn' for expected (did you mean 'reference-phong'?)"},
      {"  - {case: basics/ambient_diffuse, points: 1}\n",
       ":4:5: item has no 'expected' backend and the rubric gives no default"},
      {"  - {case: basics/specular_reflection, expected: osmesa, points: 1}\n",
       ":4:50: case 'basics/specular_reflection' uses specular_model: reflection"},
      {"  - {case: basics/ambient_diffuse, folder: basics, expected: reference, points: 1}\n",
       ":4:36: items[0] has both 'case' and 'folder'"},
      {"title: T\nshaders: {vertex: a.vert, fragment: a.frag}\n",
       ":1:1: the rubric is missing required key 'items'"},
      {"title: T\nshaders: {vertex: ../a.vert, fragment: a.frag}\nitems:\n"
       "  - {case: basics/ambient_diffuse, expected: reference, points: 1}\n",
       ":2:19: a shader file must stay inside the submission folder"},
      {"title: T\nshaders: {vertex: a.vert, fragment: a.frag}\ncases_root: nowhere\nitems:\n"
       "  - {case: basics/ambient_diffuse, expected: reference, points: 1}\n",
       ":3:13: cases_root 'nowhere' is not a folder, expected a folder of cases relative to the "
       "rubric's folder"},
  };
  for (const Bad& b : bad) {
    write_text(dir / "rubric.yaml", b.rubric[0] == ' ' ? head + b.rubric : b.rubric);
    const CommandResult r =
        run_glconform(grade_args(dir / "class", dir / "rubric.yaml", dir / "out"));
    INFO(b.rubric << r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains((dir / "rubric.yaml").string() + b.message));
    CHECK(!fs::exists(dir / "out"));
  }
}

TEST_CASE("grade: a folder item grades every case under it, its points split equally") {
  const fs::path dir = fresh_dir("grade_folder");
  write_text(dir / "rubric.yaml",
             "title: T\nshaders: {vertex: v.glsl, fragment: f.glsl}\nexpected: reference-phong\n"
             "timeout: 2.5\nitems:\n  - {folder: local_viewer, points: 3, threshold: 2}\n"
             "  - {case: basics/specular_32.yaml, expected: reference, edge: 0, points: 1}\n");
  const Rubric rubric = load_rubric((dir / "rubric.yaml").string(), kSource + "/cases");
  CHECK(rubric.timeout_seconds == 2.5);
  REQUIRE(rubric.items.size() == 3);
  CHECK(rubric.items[0].loaded.name == "local_viewer/off");
  CHECK(rubric.items[1].loaded.name == "local_viewer/on");
  CHECK(rubric.items[0].points == 1.5);
  CHECK(rubric.items[1].tolerance.threshold == 2);
  CHECK(rubric.items[1].expected == "reference-phong");
  CHECK(rubric.items[2].expected == "reference");
  CHECK(rubric.items[2].tolerance.edge == 0);
  CHECK(rubric.items[2].tolerance.threshold == 1);
  CHECK(rubric.max_points() == 4);
}

}  // namespace
}  // namespace glc::test
