#include "harness/explore/check_pair.h"

#include <algorithm>

#include "harness/backends/catalog.h"

namespace glc {
namespace {

bool has_capability(const std::string& backend, std::string_view capability) {
  const CatalogRow* row = find_backend(backend);
  return row && std::find(row->capabilities.begin(), row->capabilities.end(), capability) !=
                    row->capabilities.end();
}

// The suite's default comparisons, then each geometry submission variant of a fixed-function
// row (osmesa@arrays, ...) against the reference that models its row: the paths must agree with
// each other and with the reference.
std::vector<std::pair<std::string, std::string>> explore_comparisons(bool reference_only) {
  std::vector<std::pair<std::string, std::string>> out = default_comparisons(reference_only);
  if (reference_only) return out;
  for (const std::string& variant : submit_variant_names())
    out.emplace_back(modelling_reference(variant).backend, variant);
  return out;
}

}  // namespace

std::string CheckPair::label() const {
  if (builtin_state) return "spec vs builtin-state";
  return expected.label() + " vs " + actual.label();
}

std::vector<CheckPair> plan_check_pairs(const LoadedCase& loaded,
                                        const std::vector<std::string>& backends) {
  std::vector<CheckPair> out;
  bool glsl = false;
  for (const auto& [expected, actual] : explore_comparisons(loaded.expect.reference_only)) {
    if (!backends.empty() && std::find(backends.begin(), backends.end(), actual) == backends.end())
      continue;
    if (cannot_render(actual, loaded.expect.reference_only, loaded.expect.require)) continue;
    out.push_back({modelling_variant(expected, actual), modelling_variant(actual, expected),
                   Tolerance{}, false});
    glsl = glsl || has_capability(actual, "glsl-120");
  }
  if (glsl) {
    CheckPair probe;
    probe.expected.backend = "spec";
    probe.actual.backend = "builtin-state";
    probe.tolerance = Tolerance{0, 0};
    probe.builtin_state = true;
    out.push_back(probe);
  }
  return out;
}

std::vector<std::string> default_explore_backends() {
  std::vector<std::string> out;
  for (const auto& [expected, actual] : explore_comparisons(false)) out.push_back(actual);
  return out;
}

}  // namespace glc
