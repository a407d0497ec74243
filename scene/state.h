// Fixed-function state of OpenGL 2.1 as plain data: lights, materials, light model, colour
// material, enables, shading, facing. Field names follow the GL enums (GL_SPOT_CUTOFF is
// spot_cutoff). The defaults live in one place, state_defaults.cpp, checked against the spec's
// state tables 6.9-6.11 (OpenGL 2.1, section 6.2) by state_defaults_test.cpp.
#pragma once

#include <array>

#include <glm/glm.hpp>

namespace glc {

using Rgba = glm::dvec4;  // a colour with alpha, as glLightfv/glMaterialfv take it

inline constexpr int kMaxLights = 8;  // GL_MAX_LIGHTS in OpenGL 2.1 is at least 8; we model 8

enum class Face { front, back, front_and_back };
enum class ShadeModel { flat, smooth };
enum class FrontFace { ccw, cw };
enum class ColorMaterialMode { emission, ambient, diffuse, specular, ambient_and_diffuse };
enum class ColorControl { single_color, separate_specular_color };
// How the specular term is formed. half_vector is GL's (spec 2.14.1, n . h); reflection is the
// (r . v)^s form courses teach as the Phong model and many assignment shaders implement. Not GL
// state: a draw carries it (scene.h), and only the reference and users' shaders model it.
enum class SpecularModel { half_vector, reflection };

// One light source, parameters as specified with glLightfv (spec 2.14.1, table 2.10).
// position and spot_direction are stored as given; eye_from_specification is the modelview that
// was current at glLightfv time, which GL applies to them (spec 2.14.1: "transformed by the
// model-view matrix"). The lighting code reads them through eye_position()/eye_spot_direction().
struct Light {
  bool enabled = false;
  Rgba ambient{0, 0, 0, 1};
  Rgba diffuse{0, 0, 0, 1};
  Rgba specular{0, 0, 0, 1};
  glm::dvec4 position{0, 0, 1, 0};
  glm::dvec3 spot_direction{0, 0, -1};
  double spot_exponent = 0;
  double spot_cutoff = 180;
  double constant_attenuation = 1;
  double linear_attenuation = 0;
  double quadratic_attenuation = 0;
  glm::dmat4 eye_from_specification{1.0};

  // P_pli in eye coordinates (spec 2.14.1 / 2.11: positions are transformed by the modelview).
  glm::dvec4 eye_position() const { return eye_from_specification * position; }
  // s_dli in eye coordinates: transformed by the upper 3x3 of the modelview (spec 2.14.1).
  glm::dvec3 eye_spot_direction() const {
    return glm::dmat3(eye_from_specification) * spot_direction;
  }
  bool positional() const { return position.w != 0.0; }
};

// glMaterial parameters (spec 2.14.1, table 2.9).
struct Material {
  Rgba ambient{0.2, 0.2, 0.2, 1};
  Rgba diffuse{0.8, 0.8, 0.8, 1};
  Rgba specular{0, 0, 0, 1};
  Rgba emission{0, 0, 0, 1};
  double shininess = 0;
};

// glLightModel parameters (spec 2.14.1, table 2.11).
struct LightModel {
  Rgba ambient{0.2, 0.2, 0.2, 1};
  bool local_viewer = false;
  bool two_side = false;
  ColorControl color_control = ColorControl::single_color;
};

// glColorMaterial (spec 2.14.3).
struct ColorMaterial {
  Face face = Face::front_and_back;
  ColorMaterialMode mode = ColorMaterialMode::ambient_and_diffuse;
};

// glEnable / glDisable capabilities that matter to lighting and rasterization.
struct Enables {
  bool lighting = false;
  bool normalize = false;
  bool rescale_normal = false;
  bool color_material = false;
  bool cull_face = false;
  bool depth_test = false;
};

// Everything a draw call's result depends on besides its vertices and matrices.
struct FixedFunctionState {
  std::array<Light, kMaxLights> lights = default_lights();
  Material front_material;
  Material back_material;
  LightModel light_model;
  ColorMaterial color_material;
  Enables enable;
  ShadeModel shade_model = ShadeModel::smooth;
  FrontFace front_face = FrontFace::ccw;
  Face cull_face = Face::back;

  // Lights 0..7 with their GL defaults; light 0's diffuse and specular are (1,1,1,1), the
  // others' (0,0,0,1) (spec table 6.10, glLight reference page).
  static std::array<Light, kMaxLights> default_lights();
};

}  // namespace glc
