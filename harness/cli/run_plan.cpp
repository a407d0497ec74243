#include "harness/cli/run_plan.h"

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <stdexcept>

#include "harness/backends/backend.h"
#include "harness/backends/reference_backend.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

// The comparisons a case gets when it states none: every Mesa path against the reference
// variant that models it. The softpipe comparison uses the reference with softpipe's coverage
// rules, so coverage differences between drivers are not reported as lighting differences.
const std::vector<Comparison>& default_comparisons() {
  static const std::vector<Comparison> list = {
      {"reference", "osmesa"},           {"reference", "egl"},
      {"reference", "glsl-gouraud"},     {"reference", "osmesa-softpipe"},
      {"reference-phong", "glsl-phong"},
  };
  return list;
}

// A case only the reference can render (Expectations::reference_only) still checks that the
// single-precision reference agrees with the double one.
const std::vector<Comparison>& reference_only_comparisons() {
  static const std::vector<Comparison> list = {
      {"reference", "reference-float"},
      {"reference-phong", "reference-phong-float"},
  };
  return list;
}

bool known_backend(const std::string& name) {
  const auto& names = known_backend_names();
  return name.starts_with("glsl:") || std::find(names.begin(), names.end(), name) != names.end();
}

RenderVariant variant_for(const std::string& backend, const std::string& compared_with) {
  return {backend, is_reference_backend(backend) && compared_with == "osmesa-softpipe"};
}

std::optional<KnownDeviation> deviation_for(const Expectations& e, const std::string& backend) {
  for (const KnownDeviation& d : e.known_deviations)
    if (d.backend == backend) return d;
  return std::nullopt;
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

void check_selection(const RunSelection& s) {
  if (s.shard_count < 1 || s.shard_index < 1 || s.shard_index > s.shard_count)
    throw std::invalid_argument("--shard must be I/N with 1 <= I <= N, got " +
                                std::to_string(s.shard_index) + "/" +
                                std::to_string(s.shard_count));
  for (const std::string& b : s.backends)
    if (!known_backend(b)) throw std::invalid_argument("unknown backend '" + b + "'");
}

}  // namespace

std::string RenderVariant::label() const {
  return softpipe_coverage ? backend + "[softpipe]" : backend;
}

std::vector<RenderVariant> PlannedCase::renders() const {
  std::vector<RenderVariant> out;
  for (const PlannedComparison& c : comparisons) {
    if (!c.not_supported.empty()) continue;
    for (const RenderVariant* v : {&c.expected, &c.actual})
      if (std::find(out.begin(), out.end(), *v) == out.end()) out.push_back(*v);
  }
  return out;
}

std::vector<std::string> discover_case_files(const std::vector<std::string>& paths) {
  std::set<std::string> files;
  for (const std::string& p : paths) {
    if (fs::is_regular_file(p)) {
      files.insert(fs::path(p).lexically_normal().string());
      continue;
    }
    if (!fs::is_directory(p)) throw std::invalid_argument(p + ": no such case file or folder");
    for (const auto& entry : fs::recursive_directory_iterator(p))
      if (entry.is_regular_file() && entry.path().extension() == ".yaml")
        files.insert(entry.path().lexically_normal().string());
  }
  return {files.begin(), files.end()};
}

bool in_shard(const std::string& case_name, int shard_index, int shard_count) {
  return static_cast<int>(fnv1a(case_name) % static_cast<std::uint64_t>(shard_count)) ==
         shard_index - 1;
}

std::vector<PlannedComparison> plan_comparisons(const LoadedCase& loaded,
                                                const std::vector<std::string>& backends) {
  const Expectations& e = loaded.expect;
  const std::vector<Comparison>& wanted = e.explicit_compare ? e.compare
                                          : e.reference_only ? reference_only_comparisons()
                                                             : default_comparisons();
  std::vector<PlannedComparison> out;
  for (const Comparison& c : wanted) {
    if (!backends.empty() &&
        std::find(backends.begin(), backends.end(), c.actual) == backends.end())
      continue;
    PlannedComparison p{variant_for(c.expected, c.actual),
                        variant_for(c.actual, c.expected),
                        {c.threshold, c.edge},
                        deviation_for(e, c.actual),
                        {}};
    if (e.reference_only && !renders_reflection_specular(c.actual))
      p.not_supported = c.actual + " " + kReflectionNotSupported;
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
  std::vector<PlannedCase> plan;
  for (const std::string& file : discover_case_files(s.paths)) {
    LoadedCase loaded = load_case(file, s.cases_root);
    if (filter && !std::regex_search(loaded.name, *filter)) continue;
    if (!in_shard(loaded.name, s.shard_index, s.shard_count)) continue;
    std::vector<PlannedComparison> comparisons = plan_comparisons(loaded, s.backends);
    if (comparisons.empty()) continue;  // --backends left nothing to compare
    plan.push_back({std::move(loaded), std::move(comparisons)});
  }
  return plan;
}

}  // namespace glc
