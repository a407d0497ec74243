#include "harness/bench/feature_cost.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "harness/backends/catalog.h"
#include "harness/bench/bench_sweep.h"
#include "harness/case/load_case.h"
#include "harness/report/atomic_file.h"
#include "reference_impl/lighting.h"
#include "reference_impl/render.h"

namespace glc {
namespace {

struct Variant {
  const char* name;
  const char* file;
  const char* lights;  // the case's lights: and enable: lines
};

constexpr const char* kLight0 =
    "  - {index: 0, position: [2, 2, 3, 1], diffuse: [0.8, 0.8, 0.8, 1], specular: [1, 1, 1, 1]";

std::string eight_lights() {
  std::string s;
  for (int i = 0; i < 8; ++i)
    s += "  - {index: " + std::to_string(i) + ", position: [" + std::to_string(i % 3 - 1) + ", " +
         std::to_string(i / 3 - 1) +
         ", 3, 1], diffuse: [0.1, 0.1, 0.1, 1], specular: "
         "[0.1, 0.1, 0.1, 1]}\n";
  return s;
}

std::string case_text(const std::string& lights, bool lighting, int size) {
  return "description: Feature cost sphere.\nsize: [" + std::to_string(size) + ", " +
         std::to_string(size) +
         "]\nprojection:\n  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: "
         "-2, far: 2}\nlights:\n" +
         lights + "material:\n  specular: [1, 1, 1, 1]\n  shininess: 32\nenable: [" +
         (lighting ? "lighting, " : "") +
         "depth_test]\ndraws:\n  - mesh: {sphere: {radius: 1, slices: 64, stacks: 32}}\n";
}

// CPU time of this process: the reference renders on one thread, and on a shared machine other
// processes inflate wall time but not this.
double now_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

template <typename F>
double median_ms(int repeat, F&& f) {
  f();  // warm-up
  std::vector<double> runs;
  for (int i = 0; i < repeat; ++i) {
    const double t0 = now_ms();
    f();
    runs.push_back(now_ms() - t0);
  }
  return summarize(runs).median;
}

struct LightingInput {
  std::vector<DrawSetup<double>> setups;
  std::vector<std::vector<EyeVertex<double>>> vertices;  // per draw
};

LightingInput lighting_input(const Scene& scene) {
  LightingInput in;
  for (const Draw& d : scene.draws) {
    in.setups.push_back(make_draw_setup<double>(d));
    std::vector<EyeVertex<double>> eye;
    for (const Vertex& v : d.vertices) eye.push_back(transform_vertex(in.setups.back(), v));
    in.vertices.push_back(std::move(eye));
  }
  return in;
}

// light() `calls` times over the scene's eye-space vertices in turn: the per-vertex stage when
// calls is the vertex count, the per-fragment one when it is the covered fragment count.
double light_calls(const LightingInput& in, long calls) {
  double sink = 0;
  long done = 0;
  while (done < calls) {
    for (std::size_t d = 0; d < in.setups.size() && done < calls; ++d)
      for (const EyeVertex<double>& e : in.vertices[d]) {
        if (done++ >= calls) break;
        sink += light(in.setups[d], e.eye_position, e.eye_normal, e.color).front_primary.r;
      }
  }
  return sink;
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace

std::vector<FeatureCost> measure_feature_costs(const std::string& out_dir, int size, int repeat) {
  const std::string l0 = kLight0;
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"1 light", case_text(l0 + "}\n", true, size)},
      {"8 lights", case_text(eight_lights(), true, size)},
      {"1 light + spot",
       case_text(l0 + ", spot_direction: [-2, -2, -3], spot_cutoff: 60, spot_exponent: 2}\n", true,
                 size)},
      {"1 light + attenuation",
       case_text(l0 + ", linear_attenuation: 0.1, quadratic_attenuation: 0.05}\n", true, size)},
      {"unlit", case_text(l0 + "}\n", false, size)},
  };
  const std::string root = out_dir + "/cases";
  std::vector<FeatureCost> out;
  int k = 0;
  for (const auto& [name, text] : variants) {
    const std::string path = root + "/features/variant_" + std::to_string(k++) + ".yaml";
    write_file_atomically(path, text);
    const Scene scene = load_case(path, root, backend_vocabulary()).scene;
    const LightingInput input = lighting_input(scene);
    long vertices = 0;
    for (const auto& v : input.vertices) vertices += static_cast<long>(v.size());
    for (const Shading shading : {Shading::fixed_function, Shading::phong}) {
      RenderOptions o;
      o.shading = shading;
      FeatureCost c;
      c.variant = name;
      c.shading = shading == Shading::phong ? "per fragment" : "per vertex";
      const Image image = render(scene, o);
      long covered = 0;
      for (std::size_t i = 0; i < image.rgba8.size(); i += 4) covered += image.rgba8[i + 3] != 0;
      c.lit_points = shading == Shading::phong ? covered : vertices;
      c.render_ms = median_ms(repeat, [&] { render(scene, o); });
      volatile double sink = 0;
      c.lighting_ms = median_ms(repeat, [&] { sink = sink + light_calls(input, c.lit_points); });
      out.push_back(c);
    }
  }
  return out;
}

std::string feature_cost_markdown(const std::vector<FeatureCost>& costs, int size, int repeat) {
  std::ostringstream s;
  s << "A 64 x 32 sphere at " << size << " x " << size
    << ", the double reference, median CPU time of " << repeat
    << " runs after a warm-up, one after another in one process.\n\n"
    << "| variant | shading | light() calls | whole render (ms) | lighting stage (ms) |\n"
    << "|---|---|---|---|---|\n";
  for (const FeatureCost& c : costs)
    s << "| " << c.variant << " | " << c.shading << " | " << c.lit_points << " | "
      << fixed(c.render_ms, 2) << " | " << fixed(c.lighting_ms, 3) << " |\n";
  const auto find = [&](const std::string& variant, const std::string& shading) {
    return std::find_if(costs.begin(), costs.end(), [&](const FeatureCost& c) {
      return c.variant == variant && c.shading == shading;
    });
  };
  s << "\n| ratio | shading | whole render | lighting stage |\n|---|---|---|---|\n";
  for (const char* shading : {"per vertex", "per fragment"}) {
    const auto base = find("1 light", shading);
    if (base == costs.end()) continue;
    for (const char* v : {"8 lights", "1 light + spot", "1 light + attenuation", "unlit"}) {
      const auto c = find(v, shading);
      if (c == costs.end()) continue;
      s << "| " << v << " / 1 light | " << shading << " | "
        << fixed(c->render_ms / base->render_ms, 2) << " | "
        << fixed(c->lighting_ms / base->lighting_ms, 2) << " |\n";
    }
  }
  return s.str();
}

}  // namespace glc
