#include "harness/grade/grade_gradescope.h"

#include "harness/grade/grade_feedback.h"
#include "harness/text/json.h"

namespace glc {
namespace {

std::string overall_output(const Rubric& rubric, const StudentGrade& grade) {
  std::string text = score_text(rubric, grade);
  const std::string status = status_text(rubric, grade);
  if (!status.empty()) text += "\n" + status;
  if (!grade.compile_log.empty()) text += "\n\nThe compiler's log:\n" + grade.compile_log;
  return text;
}

}  // namespace

std::string gradescope_results_json(const Rubric& rubric, const StudentGrade& grade) {
  Json tests = Json::array();
  for (std::size_t i = 0; i < rubric.items.size(); ++i) {
    const RubricItem& item = rubric.items[i];
    const ItemGrade& g = grade.items[i];
    Json test = Json::object();
    test.set("name", Json::string(item_label(rubric, i)));
    test.set("number", Json::string(std::to_string(i + 1)));
    test.set("score", Json::number(g.points));
    test.set("max_score", Json::number(item.points));
    test.set("status", Json::string(g.passed ? "passed" : "failed"));
    const bool details = shows_details(item.visibility);
    test.set("output", Json::string(item_text(rubric, grade, i) +
                                    (details && !g.feedback.empty() ? "\n" + g.feedback : "")));
    test.set("visibility", Json::string(visibility_name(item.visibility)));
    if (details && !g.diagnosis.empty()) {
      Json mistakes = Json::array();
      for (const std::string& m : g.diagnosis) mistakes.push(Json::string(m));
      Json extra = Json::object();
      extra.set("diagnosis", std::move(mistakes));
      test.set("extra_data", std::move(extra));
    }
    tests.push(std::move(test));
  }
  Json root = Json::object();
  root.set("score", Json::number(grade.points));
  root.set("execution_time", Json::number(grade.seconds));
  root.set("output", Json::string(overall_output(rubric, grade)));
  root.set("stdout_visibility", Json::string("hidden"));
  root.set("visibility", Json::string("visible"));
  root.set("tests", std::move(tests));
  return root.dump() + "\n";
}

}  // namespace glc
