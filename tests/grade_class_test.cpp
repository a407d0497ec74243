// glconform grade end to end on the whole sample class of examples/grading/ with
// class_rubric.yaml, whose items expose every typical mistake of the catalogue
// (harness/grade/mistakes.cpp, docs/mistakes.md): the complete student gets full marks, the
// syntax error and the endless loop get their statuses, and each one-mistake student is
// diagnosed with its own mistake on at least one item.
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>

#include "tests/csv_oracle.h"
#include "tests/run_helpers.h"

namespace glc::test {
namespace {

const std::string kSource = GLC_SOURCE_DIR;
const std::string kSubmissions = kSource + "/examples/grading/submissions";
const std::string kRubric = kSource + "/examples/grading/class_rubric.yaml";

// The items of a student's results.json (Gradescope's format) whose machine-readable
// diagnosis, extra_data.diagnosis, names `mistake`; and every item's diagnosis, for the log.
std::vector<std::string> items_diagnosed(const fs::path& results, const std::string& mistake,
                                         std::string& all) {
  std::vector<std::string> items;
  const YAML::Node json = YAML::LoadFile(results.string());
  for (const YAML::Node& test : json["tests"]) {
    const std::string name = test["name"].as<std::string>();
    const YAML::Node extra = test["extra_data"];  // only on a failing item with a diagnosis
    if (!extra || !extra["diagnosis"]) continue;
    const YAML::Node diagnosis = extra["diagnosis"];
    all += name + ":";
    for (const YAML::Node& named : diagnosis) {
      all += " " + named.as<std::string>();
      if (named.as<std::string>() == mistake) items.push_back(name);
    }
    all += "\n";
  }
  return items;
}

TEST_CASE("grade: the class rubric diagnoses every one-mistake student with its own mistake") {
  const fs::path out = fresh_dir("grade_class_rubric");
  // One llvmpipe thread per render (pixels do not depend on it) keeps the endless student's
  // render, which holds a core until the rubric's 5 s timeout kills it, clear of the others.
  const CommandResult r = run_glconform(
      "grade '" + kSubmissions + "' --rubric '" + kRubric + "' --out '" + out.string() + "' -j2",
      "LP_NUM_THREADS=1");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const auto rows = csv_by_student(out / "class.csv");

  // The complete, correct shader passes every item.
  const auto& peggy = rows.at("peggy_complete");
  CHECK(peggy.at("status") == "graded");
  CHECK(peggy.at("points") == peggy.at("max_points"));
  CHECK(peggy.at("percent") == "100.0");
  const YAML::Node peggy_json =
      YAML::LoadFile((out / "students/peggy_complete/results.json").string());
  CHECK(peggy_json["tests"].size() >= 10);
  for (const YAML::Node& test : peggy_json["tests"]) {
    INFO(test["name"].as<std::string>() << ": " << test["output"].as<std::string>());
    CHECK(test["status"].as<std::string>() == "passed");
    CHECK(test["score"].as<double>() == test["max_score"].as<double>());
  }

  CHECK(rows.at("carol_syntax").at("status") == "compile_error");
  CHECK(rows.at("carol_syntax").at("points") == "0");
  CHECK(rows.at("dave_endless").at("status") == "timeout");
  CHECK(rows.at("dave_endless").at("points") == "0");
  CHECK_THAT(rows.at("dave_endless").at("note"), Catch::Contains("no result after 5 s"));

  // Each student's folder is named after its one mistake, a name of the catalogue.
  const std::map<std::string, std::string> mistakes = {
      {"bob_reflection", "reflection_specular"},
      {"erin_no_global_ambient", "no_global_ambient"},
      {"frank_no_light_ambient", "no_light_ambient"},
      {"grace_no_emission", "no_emission"},
      {"heidi_unnormalized_interpolated_normal", "unnormalized_interpolated_normal"},
      {"ivan_modelview_normal", "modelview_normal"},
      {"judy_object_space_light", "object_space_light"},
      {"mallory_per_vertex_lighting", "per_vertex_lighting"},
      {"niaj_specular_without_diffuse_gate", "specular_without_diffuse_gate"},
      {"olivia_no_clamp", "no_clamp"},
      {"quinn_no_attenuation", "no_attenuation"},
      {"rupert_no_spot", "no_spot"},
      {"sybil_first_light_only", "first_light_only"},
      {"trent_all_lights_enabled", "all_lights_enabled"},
      {"uma_one_sided", "one_sided"},
  };
  for (const auto& [student, mistake] : mistakes) {
    INFO(student << " (" << mistake << ")");
    CHECK(rows.at(student).at("status") == "graded");
    std::string all;
    const std::vector<std::string> items =
        items_diagnosed(out / "students" / student / "results.json", mistake, all);
    INFO("diagnoses:\n" << all);
    CHECK_FALSE(items.empty());
  }
  // The five students of the complete shader make one mistake each: only the items that
  // expose it fail, so each keeps most of the points.
  for (const char* student : {"quinn_no_attenuation", "rupert_no_spot", "sybil_first_light_only",
                              "trent_all_lights_enabled", "uma_one_sided"}) {
    INFO(student);
    CHECK(std::stod(rows.at(student).at("points")) >=
          std::stod(rows.at(student).at("max_points")) * 0.8);
  }
}

}  // namespace
}  // namespace glc::test
