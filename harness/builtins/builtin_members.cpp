#include "harness/builtins/builtin_members.h"

namespace glc {
namespace {

using Q = BuiltinQuantity;

std::string vec4_of(const std::string& expression, int components) {
  switch (components) {
    case 1:
      return "vec4(" + expression + ", 0.0, 0.0, 0.0)";
    case 3:
      return "vec4(" + expression + ", 0.0)";
    default:
      return expression;
  }
}

void add(std::vector<BuiltinMember>& members, std::string name, int components, Q quantity,
         int light = 0, bool back = false, int column = 0) {
  BuiltinMember m;
  m.glsl = vec4_of(name, components);
  m.name = std::move(name);
  m.components = components;
  m.quantity = quantity;
  m.light = light;
  m.back = back;
  m.column = column;
  members.push_back(std::move(m));
}

void add_matrix(std::vector<BuiltinMember>& members, const std::string& name, int size,
                Q quantity) {
  for (int c = 0; c < size; ++c)
    add(members, name + "[" + std::to_string(c) + "]", size, quantity, 0, false, c);
}

std::vector<BuiltinMember> make_members() {
  std::vector<BuiltinMember> m;
  add_matrix(m, "gl_ModelViewMatrix", 4, Q::modelview_matrix);
  add_matrix(m, "gl_ProjectionMatrix", 4, Q::projection_matrix);
  add_matrix(m, "gl_ModelViewProjectionMatrix", 4, Q::modelview_projection_matrix);
  add_matrix(m, "gl_ModelViewMatrixInverse", 4, Q::modelview_matrix_inverse);
  add_matrix(m, "gl_ProjectionMatrixInverse", 4, Q::projection_matrix_inverse);
  add_matrix(m, "gl_ModelViewProjectionMatrixInverse", 4, Q::modelview_projection_matrix_inverse);
  add_matrix(m, "gl_NormalMatrix", 3, Q::normal_matrix);
  add(m, "gl_NormalScale", 1, Q::normal_scale);
  struct LightMember {
    const char* name;
    int components;
    Q quantity;
  };
  constexpr LightMember kLightMembers[] = {
      {"ambient", 4, Q::light_ambient},
      {"diffuse", 4, Q::light_diffuse},
      {"specular", 4, Q::light_specular},
      {"position", 4, Q::light_position},
      {"halfVector", 4, Q::light_half_vector},
      {"spotDirection", 3, Q::light_spot_direction},
      {"spotExponent", 1, Q::light_spot_exponent},
      {"spotCutoff", 1, Q::light_spot_cutoff},
      {"spotCosCutoff", 1, Q::light_spot_cos_cutoff},
      {"constantAttenuation", 1, Q::light_constant_attenuation},
      {"linearAttenuation", 1, Q::light_linear_attenuation},
      {"quadraticAttenuation", 1, Q::light_quadratic_attenuation},
  };
  for (int i = 0; i < 8; ++i)
    for (const LightMember& lm : kLightMembers)
      add(m, "gl_LightSource[" + std::to_string(i) + "]." + lm.name, lm.components, lm.quantity, i);
  add(m, "gl_LightModel.ambient", 4, Q::light_model_ambient);
  for (const bool back : {false, true}) {
    const std::string material = back ? "gl_BackMaterial." : "gl_FrontMaterial.";
    add(m, material + "emission", 4, Q::material_emission, 0, back);
    add(m, material + "ambient", 4, Q::material_ambient, 0, back);
    add(m, material + "diffuse", 4, Q::material_diffuse, 0, back);
    add(m, material + "specular", 4, Q::material_specular, 0, back);
    add(m, material + "shininess", 1, Q::material_shininess, 0, back);
  }
  add(m, "gl_FrontLightModelProduct.sceneColor", 4, Q::light_model_product_scene_color, 0, false);
  add(m, "gl_BackLightModelProduct.sceneColor", 4, Q::light_model_product_scene_color, 0, true);
  for (const bool back : {false, true})
    for (int i = 0; i < 8; ++i) {
      const std::string product =
          std::string(back ? "gl_BackLightProduct[" : "gl_FrontLightProduct[") + std::to_string(i) +
          "].";
      add(m, product + "ambient", 4, Q::light_product_ambient, i, back);
      add(m, product + "diffuse", 4, Q::light_product_diffuse, i, back);
      add(m, product + "specular", 4, Q::light_product_specular, i, back);
    }
  return m;
}

}  // namespace

const std::vector<BuiltinMember>& builtin_members() {
  static const std::vector<BuiltinMember> members = make_members();
  return members;
}

std::optional<std::size_t> builtin_member_index(std::string_view name) {
  const std::vector<BuiltinMember>& members = builtin_members();
  for (std::size_t i = 0; i < members.size(); ++i)
    if (members[i].name == name) return i;
  return std::nullopt;
}

}  // namespace glc
