#include "harness/cli/grade_options.h"

#include <cmath>
#include <stdexcept>

#include "harness/cli/option_tokens.h"

namespace glc {
namespace {

double parse_number(const std::string& option, const std::string& text, bool whole) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const bool ok = used == text.size() && std::isfinite(value) && value > 0 &&
                  (!whole || (value >= 1 && value == std::floor(value)));
  if (!ok)
    throw std::invalid_argument(option + (whole ? " must be a whole number >= 1" : " must be > 0") +
                                ", got '" + text + "'");
  return value;
}

std::string command_line(const Args& args) {
  std::string text = "glconform grade";
  for (const std::string& a : args) text += " " + a;
  return text;
}

}  // namespace

GradeOptions parse_grade_options(const Args& args) {
  GradeOptions o;
  std::vector<std::string> positional;
  for (const auto& [is_positional, a, v] : tokenize_options(args)) {
    if (is_positional) {
      positional.push_back(v);
      continue;
    }
    if (a == "--rubric")
      o.rubric = v;
    else if (a == "--out")
      o.out_dir = v;
    else if (a == "-j" || a == "--jobs")
      o.jobs = static_cast<int>(parse_number(a, v, true));
    else if (a == "--timeout")
      o.timeout_seconds = parse_number(a, v, false);
    else if (a == "--cases-root")
      o.cases_root = v;
    else
      throw std::invalid_argument("unknown option '" + a + "'");
  }
  if (positional.size() != 1)
    throw std::invalid_argument("expected one SUBMISSIONS folder, got " +
                                std::to_string(positional.size()));
  if (o.rubric.empty()) throw std::invalid_argument("--rubric is required");
  if (o.out_dir.empty()) throw std::invalid_argument("--out is required");
  o.submissions = positional.front();
  o.command = command_line(args);
  return o;
}

}  // namespace glc
