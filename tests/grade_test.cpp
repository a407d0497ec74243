// glconform grade end to end on examples/grading/: the sample class graded against the Phong
// rubric (a correct student, one using the reflection vector, one that does not compile, one
// with an endless loop), a missing shader, CSV quoting, bad rubrics refused with FILE:LINE:COL
// and nothing written, and a folder item's points split over its cases.
#include <map>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "harness/case/load_case.h"
#include "harness/grade/grade_rubric.h"
#include "tests/run_helpers.h"

namespace glc::test {
namespace {

const std::string kSource = GLC_SOURCE_DIR;
const std::string kRubric = kSource + "/examples/grading/phong_rubric.yaml";

std::string in_quotes(const fs::path& p) {
  return "'" + p.string() + "'";
}

std::string grade_args(const fs::path& submissions, const fs::path& rubric, const fs::path& out,
                       const std::string& more = "") {
  return "grade " + in_quotes(submissions) + " --rubric " + in_quotes(rubric) + " --out " +
         in_quotes(out) + " --cases-root " + in_quotes(kSource + "/cases") + " " + more;
}

// RFC 4180 records: fields split on commas outside quotes, "" inside quotes is a quote.
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted_field = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted_field) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
        rows.back().back() += text[++i];
      else if (c == '"')
        quoted_field = false;
      else
        rows.back().back() += c;
    } else if (c == '"') {
      quoted_field = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\n') {
      rows.emplace_back(1);
    } else if (c != '\r') {
      rows.back().back() += c;
    }
  }
  if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();
  return rows;
}

// Rows by student: column name -> value.
std::map<std::string, std::map<std::string, std::string>> csv_by_student(const fs::path& csv) {
  const auto rows = parse_csv(read_text(csv));
  std::map<std::string, std::map<std::string, std::string>> out;
  REQUIRE(!rows.empty());
  for (std::size_t r = 1; r < rows.size(); ++r) {
    REQUIRE(rows[r].size() == rows[0].size());
    for (std::size_t c = 0; c < rows[0].size(); ++c) out[rows[r][0]][rows[0][c]] = rows[r][c];
  }
  return out;
}

TEST_CASE("grade: the sample class gets its marks, one report per student and a class CSV") {
  const fs::path out = fresh_dir("grade_class");
  // The endless student's renders each hold a core until killed: one llvmpipe thread apiece
  // (pixels do not depend on the thread count) and a limit well above a normal render's 0.3 s
  // keep the other students' renders clear of it on a busy machine.
  const CommandResult r = run_glconform(
      grade_args(kSource + "/examples/grading/submissions", kRubric, out, "-j 4 --timeout 5"),
      "LP_NUM_THREADS=1");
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
    CHECK(fs::exists(out / student / "report.html"));
    CHECK(fs::exists(out / student / "results.json"));
    CHECK_THAT(read_text(out / "index.html"),
               Catch::Contains("href=\"" + student + "/report.html\""));
  }
  CHECK(fs::exists(out / "bob_reflection/images/basics/specular_32/heat.png"));
  CHECK(fs::exists(out / "alice_correct/images/basics/specular_32/expected.png"));
  CHECK_THAT(read_text(out / "carol_syntax/report.html"), Catch::Contains("compile failed"));
  // The score heads the student's page (not only the command line shown under it).
  CHECK_THAT(read_text(out / "alice_correct/report.html"),
             Catch::Contains("<h2>Assignment 3: per-fragment Phong shading, student "
                             "alice_correct: 10 of 10 points"));
  CHECK_THAT(read_text(out / "bob_reflection/report.html"), Catch::Contains("0 of 3 points"));
}

TEST_CASE("grade: a missing shader is that student's result and odd ids stay whole in the CSV") {
  const fs::path dir = fresh_dir("grade_missing");
  const fs::path correct = kSource + "/examples/grading/submissions/alice_correct";
  fs::create_directories(dir / "class/erin");
  fs::copy_file(correct / "phong.vert", dir / "class/erin/phong.vert");
  fs::create_directories(dir / "class/smith, \"jo\"");
  fs::copy(correct, dir / "class/smith, \"jo\"");
  write_text(dir / "rubric.yaml",
             "title: One item\nshaders: {vertex: phong.vert, fragment: phong.frag}\n"
             "items:\n  - {case: basics/ambient_diffuse, expected: reference-phong, points: 1}\n");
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
  CHECK(fs::exists(dir / "out/erin/report.html"));
  CHECK_THAT(read_text(dir / "out/index.html"),
             Catch::Contains("href=\"smith%2C%20%22jo%22/report.html\""));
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
