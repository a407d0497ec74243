#include "harness/cli/grade_options.h"

#include <stdexcept>

#include "harness/cli/option_tokens.h"

namespace glc {
namespace {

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
      o.jobs = parse_positive_int(a, v);
    else if (a == "--timeout")
      o.timeout_seconds = parse_timeout(a, v);
    else if (a == "--cases-root")
      o.cases_root = v;
    else if (a == "--submission")
      o.submission = v;
    else if (a == "--results")
      o.results = v;
    else if (a == "--shard") {
      const ShardOption shard = parse_shard("--shard", v);
      o.shard_index = shard.index;
      o.shard_count = shard.count;
    } else
      throw std::invalid_argument("unknown option '" + a + "'");
  }
  if (o.rubric.empty()) throw std::invalid_argument("--rubric is required");
  o.command = command_line(args);
  if (!o.submission.empty() || !o.results.empty()) {  // Gradescope's layout: one submission
    if (o.shard_count > 1) throw std::invalid_argument("--shard splits a class, not --submission");
    if (!positional.empty() || !o.out_dir.empty())
      throw std::invalid_argument(
          "--submission grades one folder into --results; SUBMISSIONS and --out are for a class");
    if (o.submission.empty()) throw std::invalid_argument("--results needs --submission DIR");
    if (o.results.empty()) throw std::invalid_argument("--submission needs --results FILE");
    return o;
  }
  if (positional.size() != 1)
    throw std::invalid_argument("expected one SUBMISSIONS folder, got " +
                                std::to_string(positional.size()));
  if (o.out_dir.empty()) throw std::invalid_argument("--out is required");
  o.submissions = positional.front();
  return o;
}

}  // namespace glc
