#include "harness/case/gl_floats.h"

namespace glc {
namespace {

void round(double& v) {
  v = static_cast<float>(v);  // within float range: the loader refuses larger values
}

template <int N>
void round(glm::vec<N, double>& v) {
  for (int i = 0; i < N; ++i) round(v[i]);
}

void round(glm::dmat4& m) {
  for (int c = 0; c < 4; ++c) round(m[c]);
}

void round(Material& m) {
  round(m.ambient);
  round(m.diffuse);
  round(m.specular);
  round(m.emission);
  round(m.shininess);
}

void round(Light& l) {
  round(l.ambient);
  round(l.diffuse);
  round(l.specular);
  round(l.position);
  round(l.spot_direction);
  round(l.spot_exponent);
  round(l.spot_cutoff);
  round(l.constant_attenuation);
  round(l.linear_attenuation);
  round(l.quadratic_attenuation);
  round(l.eye_from_specification);
}

void round(FixedFunctionState& s) {
  for (Light& l : s.lights) round(l);
  round(s.front_material);
  round(s.back_material);
  round(s.light_model.ambient);
}

}  // namespace

void round_to_gl_floats(Scene& scene) {
  round(scene.clear_color);
  for (Draw& d : scene.draws) {
    round(d.modelview);
    round(d.projection);
    round(d.state);
    for (Vertex& v : d.vertices) {
      round(v.position);
      round(v.normal);
      round(v.color);
    }
  }
}

}  // namespace glc
