#include "harness/case/build_expectations.h"

#include "harness/case/enum_names.h"
#include "harness/case/reading.h"
#include "harness/case/validate.h"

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

// One probe; the validator has checked the types, `at` xor `region`, and the ranges.
PixelProbe probe_from(const YAML::Node& n, const std::string& file, int width, int height) {
  PixelProbe p;
  if (const YAML::Node at = n["at"]) {
    p.x0 = p.x1 = static_cast<int>(number_of(at[0]));
    p.y0 = p.y1 = static_cast<int>(number_of(at[1]));
  } else {
    const YAML::Node r = n["region"];
    p.x0 = static_cast<int>(number_of(r[0]));
    p.y0 = static_cast<int>(number_of(r[1]));
    p.x1 = static_cast<int>(number_of(r[2]));
    p.y1 = static_cast<int>(number_of(r[3]));
    if (p.x1 < p.x0 || p.y1 < p.y0)
      fail_at(file, r, "region must be [x0, y0, x1, y1] with x0 <= x1 and y0 <= y1");
  }
  const YAML::Node where = n["at"] ? n["at"] : n["region"];
  if (p.x1 >= width || p.y1 >= height)
    fail_at(file, where,
            "the probe lies outside the " + std::to_string(width) + " x " + std::to_string(height) +
                " framebuffer (x in 0.." + std::to_string(width - 1) + ", y in 0.." +
                std::to_string(height - 1) + ")");
  const YAML::Node rgba = n["rgba"], rgb = n["rgb"];
  if (bool(rgba) == bool(rgb)) fail_at(file, n, "a probe needs exactly one of 'rgba', 'rgb'");
  const YAML::Node colour = rgba ? rgba : rgb;
  p.check_alpha = bool(rgba);
  for (std::size_t c = 0; c < colour.size(); ++c)
    p.rgba[c] = static_cast<int>(number_of(colour[c]));
  if (!rgba) p.rgba[3] = 255;
  p.tolerance = value_or(n, "tolerance", p.tolerance, number_of);
  if (const YAML::Node s = n["shading"]) p.shading = probe_shading_names().at(s.Scalar());
  p.why = n["why"].Scalar();
  p.line = location_of(n).line;
  return p;
}

}  // namespace

Expectations build_expectations(const YAML::Node& expect, bool reference_only,
                                const std::string& file, const BackendVocabulary& backends,
                                int width, int height) {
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
  if (const YAML::Node list = expect["probes"])
    for (const YAML::Node& n : list) e.probes.push_back(probe_from(n, file, width, height));
  return e;
}

}  // namespace glc
