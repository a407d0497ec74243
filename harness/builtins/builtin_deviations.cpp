#include "harness/builtins/builtin_deviations.h"

#include <array>

#include <glm/glm.hpp>

#include "harness/builtins/builtin_expected.h"

namespace glc {
namespace {

// Light `light`'s position in eye coordinates as the GL computes it in float at glLightfv.
glm::vec4 eye_position_in_float(const Light& light) {
  return glm::mat4(light.eye_from_specification) * glm::vec4(light.position);
}

// Mesa stores halfVector when glLightfv(GL_POSITION) changes the eye-space position, and never
// otherwise: until a draw gives the light a position other than the initial (0, 0, 1, 0), the
// member keeps the zeros the context started with.
bool half_vector_never_computed(const BuiltinMember& member, const Scene& scene, std::size_t draw) {
  if (member.quantity != BuiltinQuantity::light_half_vector) return false;
  for (std::size_t d = 0; d <= draw; ++d) {
    const Light& light = scene.draws[d].state.lights[static_cast<std::size_t>(member.light)];
    if (eye_position_in_float(light) != glm::vec4(0, 0, 1, 0)) return false;
  }
  return true;
}

// Mesa clamps the stored cosine at 0, so a cutoff of 180 (cos = -1) reads 0.
bool cos_cutoff_clamped(const BuiltinMember& member, const Scene& scene, std::size_t draw) {
  if (member.quantity != BuiltinQuantity::light_spot_cos_cutoff) return false;
  return scene.draws[draw].state.lights[static_cast<std::size_t>(member.light)].spot_cutoff ==
         180.0;
}

glm::vec4 first_color(const Scene& scene, std::size_t draw) {
  const Draw& d = scene.draws[draw];
  return d.vertices.empty() ? glm::vec4(1) : glm::vec4(d.vertices.front().color);
}

bool depends_on_material(BuiltinQuantity q) {
  using Q = BuiltinQuantity;
  switch (q) {
    case Q::material_emission:
    case Q::material_ambient:
    case Q::material_diffuse:
    case Q::material_specular:
    case Q::light_model_product_scene_color:
    case Q::light_product_ambient:
    case Q::light_product_diffuse:
    case Q::light_product_specular:
      return true;
    default:
      return false;
  }
}

// The member as it reads with colour material off: the glMaterialfv values.
ExpectedMember untracked_member(const BuiltinMember& member, const Draw& d) {
  Draw untracked;
  untracked.state = d.state;
  untracked.modelview = d.modelview;
  untracked.projection = d.projection;
  untracked.state.enable.color_material = false;
  return expected_member(member, untracked);
}

// Mesa's glMaterialfv outside glBegin/glEnd is a vertex attribute, copied into the material
// (ctx->Light.Material, which the built-ins read) whenever the buffered vertices are flushed;
// the current colour is applied to the tracked members by glEnable(GL_COLOR_MATERIAL) and
// again only when a flush finds the colour changed (src/mesa/vbo/vbo_exec_api.c,
// vbo_exec_copy_to_current; src/mesa/main/enable.c). The replay sends the materials with colour
// material off before every draw (gl_state_replay.h), so when a flush copies them after the
// glEnable, a draw whose colour is the one already current (the previous draw's, or the initial
// (1, 1, 1, 1)) reads the glMaterial values. Whether such a flush falls between the glEnable and
// the draw depends on what Mesa still holds buffered (the previous draw's glEnd leaves its
// vertices to be flushed by the next state change that differs), which no Scene records: the
// condition here is necessary, not sufficient (`sometimes`).
bool color_material_not_reapplied(const BuiltinMember& member, const Scene& scene,
                                  std::size_t draw) {
  const Draw& d = scene.draws[draw];
  if (!d.state.enable.color_material || !depends_on_material(member.quantity)) return false;
  const glm::vec4 previous = draw == 0 ? glm::vec4(1) : first_color(scene, draw - 1);
  if (first_color(scene, draw) != previous) return false;
  return expected_member(member, d).value != untracked_member(member, d).value;
}

// The material member a light product multiplies: gl_FrontMaterial.diffuse for
// gl_FrontLightProduct[i].diffuse; nullopt for any other member.
std::optional<BuiltinMember> material_of_light_product(const BuiltinMember& member) {
  using Q = BuiltinQuantity;
  BuiltinMember material = member;
  switch (member.quantity) {
    case Q::light_product_ambient:
      material.quantity = Q::material_ambient;
      return material;
    case Q::light_product_diffuse:
      material.quantity = Q::material_diffuse;
      return material;
    case Q::light_product_specular:
      material.quantity = Q::material_specular;
      return material;
    default:
      return std::nullopt;
  }
}

// Mesa's gl_FrontLightProduct[i] and gl_BackLightProduct[i] hold the product of the light's and
// the material's red, green and blue, and the material's alpha where GLSL's a_cm * a_cli (and
// d_cm * d_cli, s_cm * s_cli) multiplies the alphas too: they differ when the light's alpha is
// not 1 (and the material's is not 0).
bool light_product_alpha_is_materials(const BuiltinMember& member, const Scene& scene,
                                      std::size_t draw) {
  const std::optional<BuiltinMember> material = material_of_light_product(member);
  if (!material) return false;
  const Draw& d = scene.draws[draw];
  return expected_member(member, d).value.a != expected_member(*material, d).value.a;
}

// The spec's light product with the material's alpha, as Mesa stores it.
std::optional<ExpectedMember> light_product_with_materials_alpha(const BuiltinMember& member,
                                                                 const Scene& scene,
                                                                 std::size_t draw) {
  const std::optional<BuiltinMember> material = material_of_light_product(member);
  if (!material) return std::nullopt;
  ExpectedMember e = expected_member(member, scene.draws[draw]);
  e.value.a = expected_member(*material, scene.draws[draw]).value.a;
  return e;
}

// The glMaterial value, with a light product's alpha the material's as Mesa stores it
// (mesa-light-product-alpha, which holds in the same draw).
std::optional<ExpectedMember> color_material_glmaterial_value(const BuiltinMember& member,
                                                              const Scene& scene,
                                                              std::size_t draw) {
  ExpectedMember e = untracked_member(member, scene.draws[draw]);
  if (const std::optional<BuiltinMember> material = material_of_light_product(member))
    e.value.a = untracked_member(*material, scene.draws[draw]).value.a;
  return e;
}

constexpr std::array<BuiltinDeviation, 4> kDeviations = {{
    {.id = "mesa-half-vector-default-position",
     .reason =
         "gl_LightSource[i].halfVector reads (0, 0, 0, 0) while the light has kept its initial "
         "eye-space position (0, 0, 1, 0): Mesa computes the member only when glLightfv "
         "(GL_POSITION) changes the position, and sending the same value again changes "
         "nothing; the spec's h_i is (0, 0, 2) (unit: (0, 0, 1))",
     .evidence =
         "GL 2.1 2.14.1 and GLSL 1.20 7.5; measured by the probe on Mesa 22.3.6 llvmpipe; "
         "Mesa src/mesa/main/light.c do_light(): the GL_POSITION case returns early when the "
         "eye position is unchanged, and init_light() never sets _HalfVector",
     .case_file = "builtins/half_vector_default_light.yaml",
     .applies = half_vector_never_computed},
    {.id = "mesa-spot-cos-cutoff-180",
     .reason =
         "gl_LightSource[i].spotCosCutoff reads 0 instead of cos(180) = -1 for a light that is "
         "no spotlight: Mesa clamps the stored cosine at 0",
     .evidence =
         "GLSL 1.20 7.5 (spotCosCutoff: cos(c_rli), range [1, 0] and -1); measured by the "
         "probe on Mesa 22.3.6 llvmpipe; Mesa src/mesa/main/light.c do_light(), GL_SPOT_CUTOFF",
     .case_file = "builtins/half_vector_default_light.yaml",
     .applies = cos_cutoff_clamped},
    {.id = "mesa-color-material-not-reapplied",
     .reason = "under GL_COLOR_MATERIAL, gl_FrontMaterial, gl_BackMaterial and the products built "
               "from them can keep the glMaterialfv values when glEnable(GL_COLOR_MATERIAL) "
               "follows glMaterialfv and the current colour does not change before the draw "
               "(they do when a flush of Mesa's vertex buffer copies the glMaterialfv values "
               "after the glEnable); the spec's tracked parameters follow the current colour "
               "continuously",
     .evidence =
         "GL 2.1 2.14.3 (the material parameters track the current colour); measured by the "
         "probe on Mesa 22.3.6 llvmpipe: two draws of colour (1, 0.6, 0.2) read the glMaterial "
         "diffuse (0.8, 0.8, 0.8) at the second draw, and read (0.5, 0.6, 0.2) when the second "
         "draw's colour is (0.5, 0.6, 0.2); Mesa src/mesa/vbo/vbo_exec_api.c: glMaterialfv is "
         "a vertex attribute that vbo_exec_copy_to_current copies into the material at a flush, "
         "re-applying the colour only when it changed; glconform explore (seed 2026) found "
         "draws of this state reading the spec's values, where no flush fell between",
     .case_file = "builtins/color_material_unchanged_color.yaml",
     .applies = color_material_not_reapplied,
     .sometimes = true,
     .deviant = color_material_glmaterial_value},
    {.id = "mesa-light-product-alpha",
     .reason = "the alpha of gl_FrontLightProduct[i] and gl_BackLightProduct[i] (ambient, diffuse, "
               "specular) is the material's alpha, not the product of the material's and the "
               "light's alphas that GLSL's a_cm * a_cli gives; red, green and blue are the "
               "products",
     .evidence = "GLSL 1.20 7.5 (gl_LightProducts: ambient = Acm * Acli, diffuse = Dcm * Dcli, "
                 "specular = Scm * Scli); found by glconform explore (seed 1, scenes 4, 6 and 12) "
                 "and measured by the probe on Mesa 22.3.6 llvmpipe: a light ambient of alpha 0 "
                 "reads alpha 1 with a material alpha of 1; Mesa "
                 "src/mesa/program/prog_statevars.c, STATE_LIGHTPROD: value[3] = the material "
                 "attribute's alpha",
     .case_file = "builtins/light_product_alpha.yaml",
     .applies = light_product_alpha_is_materials,
     .deviant = light_product_with_materials_alpha},
}};

}  // namespace

std::vector<const BuiltinDeviation*> predicted_deviations(const BuiltinMember& member,
                                                          const Scene& scene, std::size_t draw) {
  std::vector<const BuiltinDeviation*> out;
  for (const BuiltinDeviation& d : kDeviations)
    if (d.applies(member, scene, draw)) out.push_back(&d);
  return out;
}

const BuiltinDeviation* builtin_deviations_begin() {
  return kDeviations.data();
}
const BuiltinDeviation* builtin_deviations_end() {
  return kDeviations.data() + kDeviations.size();
}

}  // namespace glc
