// The built-in uniforms of GLSL 1.20 (section 7.5) that the lighting chapter reads, one member
// per row (docs/builtin-state.md): the matrices column by column, gl_NormalScale,
// gl_LightSource[0..7] (12 members each), gl_LightModel.ambient, gl_FrontMaterial and
// gl_BackMaterial (5 each), gl_Front/BackLightModelProduct.sceneColor and
// gl_Front/BackLightProduct[0..7] (3 each). Every other part of the probe (the GL readback, the
// spec's derivation, the report) takes the list from here.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glc {

// What a member holds, which decides how the spec derives it (builtin_expected.h).
enum class BuiltinQuantity {
  modelview_matrix,
  projection_matrix,
  modelview_projection_matrix,
  modelview_matrix_inverse,
  projection_matrix_inverse,
  modelview_projection_matrix_inverse,
  normal_matrix,
  normal_scale,
  light_ambient,
  light_diffuse,
  light_specular,
  light_position,
  light_half_vector,
  light_spot_direction,
  light_spot_exponent,
  light_spot_cutoff,
  light_spot_cos_cutoff,
  light_constant_attenuation,
  light_linear_attenuation,
  light_quadratic_attenuation,
  light_model_ambient,
  material_emission,
  material_ambient,
  material_diffuse,
  material_specular,
  material_shininess,
  light_model_product_scene_color,
  light_product_ambient,
  light_product_diffuse,
  light_product_specular,
};

struct BuiltinMember {
  std::string name{};  // as GLSL spells it: "gl_LightSource[3].halfVector", "gl_ModelViewMatrix[2]"
  std::string glsl{};  // an expression of type vec4 holding the member (zeros after its components)
  int components = 4;  // how many of the vec4's components the member has (1 for a float)
  BuiltinQuantity quantity = BuiltinQuantity::modelview_matrix;
  int light = 0;      // gl_LightSource[light], gl_*LightProduct[light]
  bool back = false;  // gl_Back*: the back face's material and products
  int column = 0;     // a matrix's column
};

// Every member, in the order of GLSL 1.20 section 7.5; the readback's texel i holds member i.
const std::vector<BuiltinMember>& builtin_members();

// The index of the member GLSL spells `name` ("gl_LightSource[0].halfVector"), or nullopt.
std::optional<std::size_t> builtin_member_index(std::string_view name);

}  // namespace glc
