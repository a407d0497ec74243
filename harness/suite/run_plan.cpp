#include "harness/suite/run_plan.h"

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <stdexcept>

#include "harness/backends/catalog.h"
#include "harness/text/shard.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

// The comparisons a case gets when it states none: every row of the catalog against the
// reference variant that models it (a case only the reference can render still checks that the
// single-precision reference agrees with the double one).
std::vector<Comparison> default_comparisons_for(const Expectations& e) {
  std::vector<Comparison> out;
  for (const auto& [expected, actual] : default_comparisons(e.reference_only))
    out.push_back({expected, actual});
  return out;
}

std::optional<KnownDeviation> deviation_for(const Expectations& e, const std::string& backend) {
  for (const KnownDeviation& d : e.known_deviations)
    if (d.backend == backend) return d;
  return std::nullopt;
}

void check_selection(const RunSelection& s) {
  if (s.shard_count < 1 || s.shard_index < 1 || s.shard_index > s.shard_count)
    throw std::invalid_argument("--shard must be I/N with 1 <= I <= N, got " +
                                std::to_string(s.shard_index) + "/" +
                                std::to_string(s.shard_count));
  for (const std::string& b : s.backends)
    if (!find_backend(b)) throw std::invalid_argument(unknown_backend(b));
}

}  // namespace

std::vector<RenderVariant> PlannedCase::renders() const {
  std::vector<RenderVariant> out;
  for (const PlannedComparison& c : comparisons) {
    if (!c.not_supported.empty()) continue;
    for (const RenderVariant* v : {&c.expected, &c.actual})
      if (std::find(out.begin(), out.end(), *v) == out.end()) out.push_back(*v);
  }
  return out;
}

std::vector<PlannedComparison> plan_comparisons(const LoadedCase& loaded,
                                                const std::vector<std::string>& backends) {
  const Expectations& e = loaded.expect;
  const std::vector<Comparison> wanted =
      e.explicit_compare ? e.compare : default_comparisons_for(e);
  std::vector<PlannedComparison> out;
  for (const Comparison& c : wanted) {
    if (!backends.empty() &&
        std::find(backends.begin(), backends.end(), c.actual) == backends.end())
      continue;
    PlannedComparison p{modelling_variant(c.expected, c.actual),
                        modelling_variant(c.actual, c.expected),
                        {c.threshold, c.edge},
                        deviation_for(e, c.actual),
                        {}};
    // The backend under test must have what the case requires; the expected side is the
    // model it is held to (a reference has no glsl-120, and needs none).
    if (std::optional<std::string> why = cannot_render(c.actual, e.reference_only, e.require))
      p.not_supported = *why;
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<PlannedCase> plan_run(const RunSelection& s) {
  check_selection(s);
  std::optional<std::regex> filter;
  try {
    if (!s.filter.empty()) filter.emplace(s.filter, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw std::invalid_argument("--filter '" + s.filter +
                                "' is not a regular expression: " + e.what());
  }
  bool builtin_state = s.backends.empty();
  for (const std::string& b : s.backends) {
    const CatalogRow* row = find_backend(b);
    builtin_state = builtin_state || std::find(row->capabilities.begin(), row->capabilities.end(),
                                               "glsl-120") != row->capabilities.end();
  }
  std::vector<PlannedCase> plan;
  for (const std::string& file : discover_case_files(s.paths)) {
    LoadedCase loaded = load_case(file, s.cases_root, backend_vocabulary());
    if (filter && !std::regex_search(loaded.name, *filter)) continue;
    if (!in_shard(loaded.name, s.shard_index, s.shard_count)) continue;
    std::vector<PlannedComparison> comparisons = plan_comparisons(loaded, s.backends);
    if (comparisons.empty()) continue;  // --backends left nothing to compare
    // The probe reads the GL's state: a case compared on CPU references only has none to read.
    const bool on_gl =
        std::any_of(comparisons.begin(), comparisons.end(), [](const PlannedComparison& p) {
          const CatalogRow* row = find_backend(p.actual.backend);
          return row && row->kind != BackendKind::reference;
        });
    plan.push_back({std::move(loaded), std::move(comparisons), builtin_state && on_gl});
  }
  return plan;
}

}  // namespace glc
