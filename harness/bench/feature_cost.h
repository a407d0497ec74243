// What each feature of a case costs the reference (`glconform bench --features`): one sphere
// rendered with 1 light, 8 lights, 1 light with a spot, 1 light with attenuation, and unlit, per
// vertex and per fragment (Phong). For each, the whole render and the lighting stage alone (the
// reference's light() over the inputs the render gives it: every vertex per vertex, every
// covered fragment per fragment), the median CPU time of `repeat` runs after a warm-up, all in
// one process one after another, so the ratios compare like with like.
#pragma once

#include <string>
#include <vector>

namespace glc {

struct FeatureCost {
  std::string variant;  // "1 light", "8 lights", "1 light + spot", ...
  std::string shading;  // "per vertex" or "per fragment"
  long lit_points = 0;  // light() calls in the lighting stage: vertices or covered fragments
  double render_ms = 0;
  double lighting_ms = 0;
};

// Writes the variants' cases under OUT/cases/features/. Throws std::runtime_error.
std::vector<FeatureCost> measure_feature_costs(const std::string& out_dir, int size, int repeat);

// Markdown: the table, then the ratios (8 lights / 1 light, spot / none, attenuation / none,
// unlit / 1 light) for the whole render and for the lighting stage, per shading.
std::string feature_cost_markdown(const std::vector<FeatureCost>& costs, int size, int repeat);

}  // namespace glc
