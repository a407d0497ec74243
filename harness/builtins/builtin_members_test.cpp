// The member catalogue against the declarations of GLSL 1.20 section 7.5: how many members each
// built-in uniform contributes, their names, and how many components each declares.
#include <map>
#include <set>
#include <string>

#include <catch2/catch.hpp>

#include "harness/builtins/builtin_members.h"

namespace glc {
namespace {

using Q = BuiltinQuantity;

const BuiltinMember* find_member(const std::string& name) {
  for (const BuiltinMember& m : builtin_members())
    if (m.name == name) return &m;
  return nullptr;
}

int count_if_quantity(std::initializer_list<Q> quantities) {
  int n = 0;
  for (const BuiltinMember& m : builtin_members())
    for (const Q q : quantities)
      if (m.quantity == q) ++n;
  return n;
}

TEST_CASE("the catalogue has the 185 members of GLSL 1.20 section 7.5 that lighting reads",
          "[builtins][members]") {
  // 6 matrices x 4 columns + 3 normal-matrix columns + gl_NormalScale + 8 lights x 12 members
  // + gl_LightModel.ambient + 2 materials x 5 + 2 sceneColors + 2 faces x 8 lights x 3 products.
  CHECK(builtin_members().size() == 24u + 3u + 1u + 96u + 1u + 10u + 2u + 48u);
  CHECK(builtin_members().size() == 185u);
}

TEST_CASE("every member's name is unique", "[builtins][members]") {
  std::set<std::string> names;
  for (const BuiltinMember& m : builtin_members()) {
    INFO(m.name);
    CHECK(names.insert(m.name).second);
  }
  CHECK(names.size() == builtin_members().size());
}

TEST_CASE("each group contributes the members GLSL 1.20 declares", "[builtins][members]") {
  CHECK(count_if_quantity({Q::modelview_matrix, Q::projection_matrix,
                           Q::modelview_projection_matrix, Q::modelview_matrix_inverse,
                           Q::projection_matrix_inverse, Q::modelview_projection_matrix_inverse}) ==
        24);
  CHECK(count_if_quantity({Q::normal_matrix}) == 3);
  CHECK(count_if_quantity({Q::normal_scale}) == 1);
  CHECK(count_if_quantity({Q::light_ambient, Q::light_diffuse, Q::light_specular, Q::light_position,
                           Q::light_half_vector, Q::light_spot_direction, Q::light_spot_exponent,
                           Q::light_spot_cutoff, Q::light_spot_cos_cutoff,
                           Q::light_constant_attenuation, Q::light_linear_attenuation,
                           Q::light_quadratic_attenuation}) == 96);
  CHECK(count_if_quantity({Q::light_model_ambient}) == 1);
  CHECK(count_if_quantity({Q::material_emission, Q::material_ambient, Q::material_diffuse,
                           Q::material_specular, Q::material_shininess}) == 10);
  CHECK(count_if_quantity({Q::light_model_product_scene_color}) == 2);
  CHECK(count_if_quantity(
            {Q::light_product_ambient, Q::light_product_diffuse, Q::light_product_specular}) == 48);
}

TEST_CASE("the groups' members carry the names GLSL spells", "[builtins][members]") {
  std::map<std::string, int> prefixes;
  for (const BuiltinMember& m : builtin_members()) ++prefixes[m.name.substr(0, m.name.find('['))];
  // Names without an index ("gl_NormalScale", "gl_LightModel.ambient") count under themselves:
  // 6 matrices, gl_NormalMatrix, gl_NormalScale, gl_LightSource, gl_LightModel.ambient, 10
  // material fields, 2 sceneColors, 2 light products. Counted before operator[] adds keys.
  CHECK(prefixes.size() == 24u);
  CHECK(prefixes["gl_ModelViewMatrix"] == 4);
  CHECK(prefixes["gl_ProjectionMatrix"] == 4);
  CHECK(prefixes["gl_ModelViewProjectionMatrix"] == 4);
  CHECK(prefixes["gl_ModelViewMatrixInverse"] == 4);
  CHECK(prefixes["gl_ProjectionMatrixInverse"] == 4);
  CHECK(prefixes["gl_ModelViewProjectionMatrixInverse"] == 4);
  CHECK(prefixes["gl_NormalMatrix"] == 3);
  CHECK(prefixes["gl_NormalScale"] == 1);
  CHECK(prefixes["gl_LightSource"] == 96);
  CHECK(prefixes["gl_LightModel.ambient"] == 1);
  CHECK(prefixes["gl_FrontMaterial.emission"] + prefixes["gl_FrontMaterial.ambient"] +
            prefixes["gl_FrontMaterial.diffuse"] + prefixes["gl_FrontMaterial.specular"] +
            prefixes["gl_FrontMaterial.shininess"] ==
        5);
  CHECK(prefixes["gl_BackMaterial.emission"] + prefixes["gl_BackMaterial.ambient"] +
            prefixes["gl_BackMaterial.diffuse"] + prefixes["gl_BackMaterial.specular"] +
            prefixes["gl_BackMaterial.shininess"] ==
        5);
  CHECK(prefixes["gl_FrontLightModelProduct.sceneColor"] == 1);
  CHECK(prefixes["gl_BackLightModelProduct.sceneColor"] == 1);
  CHECK(prefixes["gl_FrontLightProduct"] == 24);
  CHECK(prefixes["gl_BackLightProduct"] == 24);
  CHECK(prefixes.size() == 24u);
}

TEST_CASE("the members come in the order of section 7.5, matrices first", "[builtins][members]") {
  const std::vector<BuiltinMember>& members = builtin_members();
  REQUIRE(members.size() == 185u);
  CHECK(members.front().name == "gl_ModelViewMatrix[0]");
  CHECK(members[27].name == "gl_NormalScale");
  CHECK(members[28].name == "gl_LightSource[0].ambient");
  CHECK(members[28 + 96].name == "gl_LightModel.ambient");
  CHECK(members.back().name == "gl_BackLightProduct[7].specular");
}

TEST_CASE("every glsl expression reads the member by its name as a vec4", "[builtins][members]") {
  for (const BuiltinMember& m : builtin_members()) {
    INFO(m.name << ": " << m.glsl);
    CHECK(m.glsl.find(m.name) != std::string::npos);
    if (m.components == 4) {
      CHECK(m.glsl == m.name);
    } else {
      CHECK(m.glsl.rfind("vec4(" + m.name + ", ", 0) == 0);
      // The padding zeros bring the member to four components.
      std::size_t zeros = 0;
      for (std::size_t at = m.glsl.find("0.0"); at != std::string::npos;
           at = m.glsl.find("0.0", at + 1))
        ++zeros;
      CHECK(static_cast<int>(zeros) == 4 - m.components);
    }
  }
}

TEST_CASE("each member has the components GLSL 1.20 declares", "[builtins][members]") {
  // GLSL 1.20 7.5: struct gl_LightSourceParameters { vec4 ambient, diffuse, specular, position,
  // halfVector; vec3 spotDirection; float spotExponent, spotCutoff, spotCosCutoff,
  // constantAttenuation, linearAttenuation, quadraticAttenuation; }.
  const std::map<std::string, int> light_components = {
      {"ambient", 4},           {"diffuse", 4},
      {"specular", 4},          {"position", 4},
      {"halfVector", 4},        {"spotDirection", 3},
      {"spotExponent", 1},      {"spotCutoff", 1},
      {"spotCosCutoff", 1},     {"constantAttenuation", 1},
      {"linearAttenuation", 1}, {"quadraticAttenuation", 1},
  };
  for (int i = 0; i < 8; ++i)
    for (const auto& [field, components] : light_components) {
      const std::string name = "gl_LightSource[" + std::to_string(i) + "]." + field;
      INFO(name);
      const BuiltinMember* m = find_member(name);
      REQUIRE(m != nullptr);
      CHECK(m->components == components);
      CHECK(m->light == i);
    }
  // uniform mat3 gl_NormalMatrix; uniform float gl_NormalScale.
  for (int c = 0; c < 3; ++c) {
    const BuiltinMember* m = find_member("gl_NormalMatrix[" + std::to_string(c) + "]");
    REQUIRE(m != nullptr);
    CHECK(m->components == 3);
    CHECK(m->column == c);
  }
  CHECK(find_member("gl_NormalMatrix[3]") == nullptr);
  REQUIRE(find_member("gl_NormalScale") != nullptr);
  CHECK(find_member("gl_NormalScale")->components == 1);
  // uniform mat4 for the six other matrices.
  for (const BuiltinMember& m : builtin_members())
    if (m.name.find("Matrix") != std::string::npos && m.quantity != Q::normal_matrix) {
      INFO(m.name);
      CHECK(m.components == 4);
      CHECK(m.name == m.name.substr(0, m.name.find('[')) + "[" + std::to_string(m.column) + "]");
    }
  // struct gl_MaterialParameters { vec4 emission, ambient, diffuse, specular; float shininess; }.
  for (const std::string face : {"gl_FrontMaterial.", "gl_BackMaterial."}) {
    for (const std::string field : {"emission", "ambient", "diffuse", "specular"}) {
      const BuiltinMember* m = find_member(face + field);
      REQUIRE(m != nullptr);
      CHECK(m->components == 4);
      CHECK(m->back == (face == "gl_BackMaterial."));
    }
    const BuiltinMember* shininess = find_member(face + "shininess");
    REQUIRE(shininess != nullptr);
    CHECK(shininess->components == 1);
    CHECK(shininess->back == (face == "gl_BackMaterial."));
  }
  // gl_LightModelProducts { vec4 sceneColor; }, gl_LightProducts { vec4 ambient, diffuse,
  // specular; }, gl_LightModelParameters { vec4 ambient; }.
  CHECK(find_member("gl_LightModel.ambient")->components == 4);
  CHECK(find_member("gl_FrontLightModelProduct.sceneColor")->components == 4);
  CHECK_FALSE(find_member("gl_FrontLightModelProduct.sceneColor")->back);
  CHECK(find_member("gl_BackLightModelProduct.sceneColor")->back);
  for (const std::string face : {"Front", "Back"})
    for (int i = 0; i < 8; ++i)
      for (const std::string field : {"ambient", "diffuse", "specular"}) {
        const std::string name = "gl_" + face + "LightProduct[" + std::to_string(i) + "]." + field;
        INFO(name);
        const BuiltinMember* m = find_member(name);
        REQUIRE(m != nullptr);
        CHECK(m->components == 4);
        CHECK(m->light == i);
        CHECK(m->back == (face == "Back"));
      }
}

}  // namespace
}  // namespace glc
