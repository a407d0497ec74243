#include "harness/cli/explore_options.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "harness/backends/catalog.h"
#include "harness/cli/option_tokens.h"

namespace glc {

double parse_duration(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const std::string unit = used ? text.substr(used) : "";
  double scale = 0;
  if (unit.empty() || unit == "s")
    scale = 1;
  else if (unit == "m")
    scale = 60;
  else if (unit == "h")
    scale = 3600;
  if (!used || scale == 0 || !std::isfinite(value) || value <= 0 || value * scale > 7 * 86400)
    throw std::invalid_argument(option + " must be a duration such as 90s, 10m or 1h (at most " +
                                "a week), got '" + text + "'");
  return value * scale;
}

ExploreOptions parse_explore_options(const Args& args) {
  ExploreOptions o;
  o.budget_seconds = 600;
  for (const auto& [positional, a, v] : tokenize_options(args)) {
    if (positional) throw std::invalid_argument("unexpected argument '" + v + "'");
    if (a == "--budget") {
      o.budget_seconds = parse_duration(a, v);
    } else if (a == "--seed") {
      if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos || v.size() > 19)
        throw std::invalid_argument("--seed must be a whole number in [0, 10^19), got '" + v + "'");
      o.seed = std::stoull(v);
    } else if (a == "--out") {
      o.out_dir = v;
    } else if (a == "-j" || a == "--jobs") {
      o.jobs = parse_positive_int(a, v);
    } else if (a == "--first-scene") {
      if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos || v.size() > 18)
        throw std::invalid_argument("--first-scene must be a whole number, got '" + v + "'");
      o.first_scene = std::stoull(v);
    } else if (a == "--scenes") {
      o.max_scenes = parse_positive_int(a, v);
    } else if (a == "--backends") {
      o.backends = split_commas(v);
      if (o.backends.empty()) throw std::invalid_argument("--backends needs at least one name");
      const std::vector<std::string> allowed = default_explore_backends();
      for (const std::string& b : o.backends) {
        if (!find_backend(b)) throw std::invalid_argument(unknown_backend(b));
        if (std::find(allowed.begin(), allowed.end(), b) == allowed.end()) {
          std::string list;
          for (const std::string& n : allowed) list += (list.empty() ? "" : ", ") + n;
          throw std::invalid_argument("--backends: '" + b +
                                      "' is not compared with a reference by default (expected "
                                      "one of: " +
                                      list + ")");
        }
      }
    } else if (a == "--known") {
      o.known_cases = v == "none" ? "" : v;
    } else if (a == "--minimize-per-group") {
      o.minimize_per_group = parse_positive_int(a, v);
    } else if (a == "--minimize-tests") {
      o.minimize.max_tests = parse_positive_int(a, v);
    } else {
      throw std::invalid_argument("unknown option '" + a + "'");
    }
  }
  // Findings are matched against the suite's recorded deviations; without the cases that would
  // silently call every known deviation new.
  std::error_code ec;
  if (!o.known_cases.empty() && !std::filesystem::is_directory(o.known_cases, ec))
    throw std::invalid_argument("--known: '" + o.known_cases +
                                "' is not a folder of cases; explore matches findings against "
                                "the known deviations the suite's cases record, so run it from "
                                "the repository, give --known DIR, or --known none");
  return o;
}

}  // namespace glc
