// Partial credit and accepted readings end to end (harness/grade/grade_credit.h): the
// reflection-vector student of examples/grading/ graded on the highlight case under each rule.
#include <string>

#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>

#include "tests/csv_oracle.h"
#include "tests/run_helpers.h"

namespace glc::test {
namespace {

const std::string kSource = GLC_SOURCE_DIR;

// bob_reflection alone, in a class folder of its own.
fs::path bob_class(const std::string& name) {
  const fs::path dir = fresh_dir(name) / "submissions";
  fs::create_directories(dir);
  fs::copy(kSource + "/examples/grading/submissions/bob_reflection", dir / "bob_reflection");
  return dir;
}

// Bob's score, in points, on one item of `points` points with `extra` rubric keys.
double bob_score(const std::string& name, const std::string& extra) {
  const fs::path submissions = bob_class(name);
  const fs::path rubric = submissions.parent_path() / "rubric.yaml";
  write_text(rubric,
             "title: Highlight\nshaders: {vertex: phong.vert, fragment: phong.frag}\n"
             "expected: reference-phong\nitems:\n  - {case: basics/specular_32, points: 4" +
                 extra + "}\n");
  const fs::path out = submissions.parent_path() / "out";
  const CommandResult r =
      run_glconform("grade '" + submissions.string() + "' --rubric '" + rubric.string() +
                    "' --out '" + out.string() + "' --cases-root '" + kSource + "/cases'");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const YAML::Node json = YAML::LoadFile((out / "students/bob_reflection/results.json").string());
  return json["score"].as<double>();
}

TEST_CASE("grade: the rubric chooses how an item's points are earned") {
  // GL's half vector against the reflection vector: a smaller highlight, so Bob fails.
  const double strict = bob_score("credit_strict", "");
  CHECK(strict == 0);
  // The same image, accepted as the reading the course teaches: full points, no threshold moved.
  CHECK(bob_score("credit_accept", ", accept: [reflection_specular]") == 4);
  // The share of pixels within the tolerance: most of the sphere is right.
  const double share = bob_score("credit_share", ", credit: pixel_share");
  CHECK(share > 2);
  CHECK(share < 4);
  // Tiers by the largest difference: the highlight is far off, so only a loose tier pays.
  CHECK(bob_score("credit_tiers_tight", ", credit: tiers, tiers: [{max_lsb: 4, share: 0.5}]") == 0);
  CHECK(bob_score("credit_tiers_loose", ", credit: tiers, tiers: [{max_lsb: 255, share: 0.25}]") ==
        1);
}

TEST_CASE("grade: class.csv gives each item's points under partial credit, kept by a regrade") {
  const double share = bob_score("credit_csv", ", credit: pixel_share");
  const fs::path dir = fs::path(GLC_BINARY_DIR) / "test-output" / "credit_csv";  // bob_score's
  const std::string item = "basics/specular_32";
  const auto bob = [&] { return csv_by_student(dir / "out/class.csv").at("bob_reflection"); };
  // The comparer's verdict stays pass or fail; the points column holds the partial credit.
  CHECK(bob().at(item) == "fail");
  CHECK(std::stod(bob().at(item + " points")) == Approx(share).margin(0.005));
  CHECK(std::stod(bob().at("points")) == Approx(share).margin(0.005));
  CHECK_THAT(bob().at(item + " diagnosis"), Catch::Contains("reflection_specular"));
  // Regrading another student alone keeps Bob's row, partial points and diagnosis included.
  const fs::path again = dir / "again";
  fs::create_directories(again);
  fs::copy(kSource + "/examples/grading/submissions/alice_correct", again / "alice_correct");
  const std::string before = bob().at(item + " points");
  const CommandResult r = run_glconform(
      "grade '" + again.string() + "' --rubric '" + (dir / "rubric.yaml").string() + "' --out '" +
      (dir / "out").string() + "' --cases-root '" + kSource + "/cases'");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const auto rows = csv_by_student(dir / "out/class.csv");
  REQUIRE(rows.size() == 2);
  CHECK(rows.at("bob_reflection").at(item + " points") == before);
  CHECK_THAT(rows.at("bob_reflection").at(item + " diagnosis"),
             Catch::Contains("reflection_specular"));
  CHECK(rows.at("alice_correct").at(item) == "pass");
  CHECK(rows.at("alice_correct").at(item + " points") == "4");
}

TEST_CASE("grade: a bad credit rule or accepted reading is refused at its place") {
  const fs::path dir = fresh_dir("credit_bad");
  const auto refused = [&](const std::string& extra, const std::string& message) {
    const fs::path rubric = dir / "rubric.yaml";
    write_text(rubric,
               "title: T\nshaders: {vertex: a.vert, fragment: a.frag}\nexpected: reference-phong\n"
               "items:\n  - {case: basics/specular_32, points: 1" +
                   extra + "}\n");
    const CommandResult r =
        run_glconform("grade '" + dir.string() + "' --rubric '" + rubric.string() + "' --out '" +
                      (dir / "out").string() + "' --cases-root '" + kSource + "/cases'");
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains(message));
    CHECK_FALSE(fs::exists(dir / "out"));
  };
  refused(", credit: partial", "rubric.yaml:5:");
  refused(", credit: tiers", "credit: tiers needs a 'tiers' list");
  refused(", tiers: [{max_lsb: 4, share: 0.5}]", "'tiers' applies only with credit: tiers");
  refused(", credit: tiers, tiers: [{max_lsb: 4, share: 2}]", "rubric.yaml:5:");
  refused(", accept: [reflection]", "rubric.yaml:5:");
}

}  // namespace
}  // namespace glc::test
