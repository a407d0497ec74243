#include "harness/case/build_expectations.h"

#include "harness/case/reading.h"

namespace glc {

namespace {

std::string text_or(const YAML::Node& n, const char* key, std::string fallback) {
  return n[key] ? n[key].Scalar() : fallback;
}

void check_renders_reflection(const YAML::Node& n, const char* key, const std::string& file,
                              const BackendVocabulary& backends) {
  if (!n[key] || backends.renders_reflection(n[key].Scalar())) return;
  fail_at(file, n[key],
          "backend '" + n[key].Scalar() + "' " + kReflectionNotSupported +
              "; compare reference backends or a user's shaders (glsl:VERT,FRAG)");
}

Comparison comparison_from(const YAML::Node& n, bool reference_only, const std::string& file,
                           const BackendVocabulary& backends) {
  if (reference_only) {
    check_renders_reflection(n, "expected", file, backends);
    check_renders_reflection(n, "actual", file, backends);
  }
  Comparison c;
  c.expected = text_or(n, "expected", c.expected);
  c.actual = n["actual"].Scalar();
  c.threshold = value_or(n, "threshold", c.threshold, number_of);
  c.edge = value_or(n, "edge", c.edge, number_of);
  return c;
}

}  // namespace

Expectations build_expectations(const YAML::Node& expect, bool reference_only,
                                const std::string& file, const BackendVocabulary& backends) {
  Expectations e;
  e.reference_only = reference_only;
  if (!expect) return e;
  if (const YAML::Node list = expect["compare"]) {
    e.explicit_compare = true;
    for (const YAML::Node& n : list)
      e.compare.push_back(comparison_from(n, reference_only, file, backends));
  }
  if (const YAML::Node list = expect["known_deviations"])
    for (const YAML::Node& n : list)
      e.known_deviations.push_back(
          {n["backend"].Scalar(), n["reason"].Scalar(), n["evidence"].Scalar()});
  if (const YAML::Node list = expect["require"])
    for (const YAML::Node& n : list) e.require.push_back(n.Scalar());
  return e;
}

}  // namespace glc
