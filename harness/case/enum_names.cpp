#include "harness/case/enum_names.h"

namespace glc {

const std::map<std::string, Face>& face_names() {
  static const std::map<std::string, Face> names = {
      {"front", Face::front}, {"back", Face::back}, {"front_and_back", Face::front_and_back}};
  return names;
}

const std::map<std::string, ShadeModel>& shade_model_names() {
  static const std::map<std::string, ShadeModel> names = {{"flat", ShadeModel::flat},
                                                          {"smooth", ShadeModel::smooth}};
  return names;
}

const std::map<std::string, FrontFace>& front_face_names() {
  static const std::map<std::string, FrontFace> names = {{"ccw", FrontFace::ccw},
                                                         {"cw", FrontFace::cw}};
  return names;
}

const std::map<std::string, ColorMaterialMode>& color_material_mode_names() {
  static const std::map<std::string, ColorMaterialMode> names = {
      {"emission", ColorMaterialMode::emission},
      {"ambient", ColorMaterialMode::ambient},
      {"diffuse", ColorMaterialMode::diffuse},
      {"specular", ColorMaterialMode::specular},
      {"ambient_and_diffuse", ColorMaterialMode::ambient_and_diffuse}};
  return names;
}

const std::map<std::string, ColorControl>& color_control_names() {
  static const std::map<std::string, ColorControl> names = {
      {"single_color", ColorControl::single_color},
      {"separate_specular_color", ColorControl::separate_specular_color}};
  return names;
}

const std::map<std::string, SpecularModel>& specular_model_names() {
  static const std::map<std::string, SpecularModel> names = {
      {"half_vector", SpecularModel::half_vector}, {"reflection", SpecularModel::reflection}};
  return names;
}

const std::map<std::string, ProbeShading>& probe_shading_names() {
  static const std::map<std::string, ProbeShading> names = {{"any", ProbeShading::any},
                                                            {"vertex", ProbeShading::vertex},
                                                            {"fragment", ProbeShading::fragment}};
  return names;
}

const std::map<std::string, Primitive>& primitive_names() {
  static const std::map<std::string, Primitive> names = {
      {"triangles", Primitive::triangles},       {"triangle_strip", Primitive::triangle_strip},
      {"triangle_fan", Primitive::triangle_fan}, {"quads", Primitive::quads},
      {"quad_strip", Primitive::quad_strip},     {"polygon", Primitive::polygon}};
  return names;
}

const std::map<std::string, bool Enables::*>& capability_names() {
  static const std::map<std::string, bool Enables::*> names = {
      {"lighting", &Enables::lighting},   {"depth_test", &Enables::depth_test},
      {"normalize", &Enables::normalize}, {"rescale_normal", &Enables::rescale_normal},
      {"cull_face", &Enables::cull_face}, {"color_material", &Enables::color_material}};
  return names;
}

std::string primitive_name(Primitive p) {
  for (const auto& [name, value] : primitive_names())
    if (value == p) return name;
  return "?";
}

}  // namespace glc
