#include "harness/grade/mistakes.h"

#include <array>

namespace glc {
namespace {

// Each change edits every draw the way the mistaken shader ignores it; an unlit draw is
// unaffected because lighting reads none of it (spec 2.14).
template <typename Edit>
void for_each_draw(Scene& scene, Edit edit) {
  for (Draw& draw : scene.draws) edit(draw);
}

// Drops a_cm * a_cs, the light model's ambient term (spec 2.14.1).
void drop_global_ambient(Scene& scene) {
  for_each_draw(scene, [](Draw& d) {
    const double alpha = d.state.light_model.ambient.a;
    d.state.light_model.ambient = {0, 0, 0, alpha};
  });
}

// Drops a_cm * a_cli, every light's ambient term (spec 2.14.1).
void drop_light_ambient(Scene& scene) {
  for_each_draw(scene, [](Draw& d) {
    for (Light& l : d.state.lights) l.ambient = {0, 0, 0, l.ambient.a};
  });
}

// Drops e_cm (spec 2.14.1), also where colour material tracks it (spec 2.14.3).
void drop_emission(Scene& scene) {
  for_each_draw(scene, [](Draw& d) {
    for (Material* m : {&d.state.front_material, &d.state.back_material})
      m->emission = {0, 0, 0, m->emission.a};
    if (d.state.color_material.mode == ColorMaterialMode::emission)
      d.state.enable.color_material = false;
  });
}

// Spec 2.14.1: att_i = 1 as for k0 = 1, k1 = k2 = 0.
void drop_attenuation(Scene& scene) {
  for_each_draw(scene, [](Draw& d) {
    for (Light& l : d.state.lights) {
      l.constant_attenuation = 1;
      l.linear_attenuation = l.quadratic_attenuation = 0;
    }
  });
}

// Spec 2.14.1: spot_i = 1 as for a cutoff of 180.
void drop_spot(Scene& scene) {
  for_each_draw(scene, [](Draw& d) {
    for (Light& l : d.state.lights) l.spot_cutoff = 180;
  });
}

// gl_LightSource[0] alone, whether GL_LIGHT0 is enabled or not.
void light_0_only(Scene& scene) {
  for_each_draw(scene, [](Draw& d) {
    for (int i = 0; i < kMaxLights; ++i) d.state.lights[i].enabled = i == 0;
  });
}

// Lights 0..7 all, whatever GL_LIGHTi's enable says.
void every_light(Scene& scene) {
  for_each_draw(scene, [](Draw& d) {
    for (Light& l : d.state.lights) l.enabled = true;
  });
}

// Spec 2.14.1: without GL_LIGHT_MODEL_TWO_SIDE every polygon takes the front colour.
void drop_two_side(Scene& scene) {
  for_each_draw(scene, [](Draw& d) { d.state.light_model.two_side = false; });
}

// (R . V)^s_rm instead of (n . h_i)^s_rm of spec 2.14.1 (SpecularModel, scene/state.h).
void reflection_specular(Scene& scene) {
  for_each_draw(scene, [](Draw& d) { d.specular_model = SpecularModel::reflection; });
}

// P_pli taken as an object-space position: transformed once more by the draw's modelview, as
// gl_ModelViewMatrix * gl_LightSource[i].position does, so the light moves with the object
// (spec 2.14.1 transforms it only by the modelview current at glLightfv time).
void object_space_light(Scene& scene) {
  for_each_draw(scene, [](Draw& d) {
    for (Light& l : d.state.lights)
      l.eye_from_specification = d.modelview * l.eye_from_specification;
  });
}

constexpr DeliberateMistakes kNone{};

constexpr std::array kCatalogue = {
    Mistake{"reflection_specular", "the reflection vector R.V instead of the half vector N.H",
            &reflection_specular},
    Mistake{"no_global_ambient", "the global ambient term gl_LightModel.ambient * a_cm left out",
            &drop_global_ambient},
    Mistake{"no_light_ambient", "the light's ambient term a_cm * a_cli left out",
            &drop_light_ambient},
    Mistake{"no_emission", "the material's emission e_cm left out", &drop_emission},
    Mistake{"unnormalized_interpolated_normal",
            "the interpolated normal used per fragment without normalizing it again", nullptr,
            DeliberateMistakes{.unnormalized_interpolated_normal = true}},
    Mistake{"modelview_normal",
            "normals transformed by the modelview matrix instead of gl_NormalMatrix (wrong under "
            "non-uniform scale)",
            nullptr, DeliberateMistakes{.modelview_normal = true}},
    Mistake{"object_space_light",
            "the light position treated as in object coordinates, so the light moves with the "
            "object",
            &object_space_light},
    Mistake{"no_attenuation", "the distance attenuation of a positional light left out",
            &drop_attenuation},
    Mistake{"no_spot", "the spotlight cone and exponent left out", &drop_spot},
    Mistake{"first_light_only", "only light 0 lit, the other enabled lights ignored",
            &light_0_only},
    Mistake{"all_lights_enabled", "every light 0..7 lit whether it is enabled or not",
            &every_light},
    Mistake{"per_vertex_lighting",
            "lighting computed per vertex and interpolated (Gouraud) instead of per fragment",
            nullptr, kNone, true},
    Mistake{"specular_without_diffuse_gate",
            "the specular term added also where N.L <= 0 (the light is behind the surface)",
            nullptr, DeliberateMistakes{.specular_without_diffuse_gate = true}},
    Mistake{"one_sided", "two-sided lighting ignored: back faces lit with the front normal",
            &drop_two_side},
    Mistake{"no_clamp", "N.L not clamped at 0, so a light behind the surface darkens it", nullptr,
            DeliberateMistakes{.no_clamp = true}},
};

// The per-vertex variant of each per-fragment reference (harness/backends/reference_backend.h).
struct PerVertexVariant {
  std::string_view phong;
  std::string_view per_vertex;
};
constexpr PerVertexVariant kPerVertex[] = {
    {"reference-phong", "reference"},
    {"reference-phong-float", "reference-float"},
};

}  // namespace

std::span<const Mistake> mistake_catalogue() {
  return kCatalogue;
}

const Mistake* find_mistake(std::string_view name) {
  for (const Mistake& m : kCatalogue)
    if (m.name == name) return &m;
  return nullptr;
}

Scene scene_with_mistake(const Scene& scene, const Mistake& mistake) {
  Scene changed = scene;
  if (mistake.change_scene) mistake.change_scene(changed);
  return changed;
}

std::string backend_with_mistake(const std::string& expected_backend, const Mistake& mistake) {
  if (mistake.per_vertex)
    for (const PerVertexVariant& v : kPerVertex)
      if (v.phong == expected_backend) return std::string(v.per_vertex);
  return expected_backend;
}

}  // namespace glc
