#include "harness/case/build_state.h"

#include <map>
#include <set>

#include "harness/case/enum_names.h"
#include "harness/case/reading.h"

namespace glc {
namespace {

template <typename T>
void set_enum(const YAML::Node& node, const char* key, const std::map<std::string, T>& names,
              T& out) {
  if (const YAML::Node v = node[key]) out = names.at(v.Scalar());
}

void set_rgba(const YAML::Node& node, const char* key, Rgba& out) {
  if (const YAML::Node v = node[key]) out = vec4_of(v);
}

void set_number(const YAML::Node& node, const char* key, double& out) {
  if (const YAML::Node v = node[key]) out = number_of(v);
}

void set_bool(const YAML::Node& node, const char* key, bool& out) {
  if (const YAML::Node v = node[key]) out = boolean_of(v);
}

// glLight for one listed light, on top of that light's GL defaults (spec table 6.10).
Light light_from(const YAML::Node& n, const Light& defaults, const glm::dmat4& view) {
  Light light = defaults;
  light.enabled = true;
  set_rgba(n, "ambient", light.ambient);
  set_rgba(n, "diffuse", light.diffuse);
  set_rgba(n, "specular", light.specular);
  if (const YAML::Node v = n["position"]) light.position = vec4_of(v);
  if (const YAML::Node v = n["spot_direction"]) light.spot_direction = vec3_of(v);
  set_number(n, "spot_exponent", light.spot_exponent);
  set_number(n, "spot_cutoff", light.spot_cutoff);
  set_number(n, "constant_attenuation", light.constant_attenuation);
  set_number(n, "linear_attenuation", light.linear_attenuation);
  set_number(n, "quadratic_attenuation", light.quadratic_attenuation);
  const bool eye_space = n["space"] && n["space"].Scalar() == "eye";
  light.eye_from_specification = eye_space ? glm::dmat4{1.0} : view;
  return light;
}

void apply_lights(const YAML::Node& list, const glm::dmat4& view, FixedFunctionState& state,
                  const std::string& file) {
  const auto defaults = FixedFunctionState::default_lights();
  state.lights = defaults;
  std::set<int> seen;
  for (const YAML::Node& n : list) {
    const int index = static_cast<int>(number_of(n["index"]));
    if (!seen.insert(index).second)
      fail_at(file, n["index"], "light " + std::to_string(index) + " is listed twice");
    state.lights[index] = light_from(n, defaults[index], view);
  }
}

void apply_material_face(const YAML::Node& n, Material& m) {
  set_rgba(n, "ambient", m.ambient);
  set_rgba(n, "diffuse", m.diffuse);
  set_rgba(n, "specular", m.specular);
  set_rgba(n, "emission", m.emission);
  set_number(n, "shininess", m.shininess);
}

// glMaterial(GL_FRONT_AND_BACK, ...) for the face keys, then GL_FRONT / GL_BACK.
void apply_material(const YAML::Node& n, FixedFunctionState& state) {
  apply_material_face(n, state.front_material);
  apply_material_face(n, state.back_material);
  if (const YAML::Node front = n["front"]) apply_material_face(front, state.front_material);
  if (const YAML::Node back = n["back"]) apply_material_face(back, state.back_material);
}

void apply_light_model(const YAML::Node& n, LightModel& model) {
  set_rgba(n, "ambient", model.ambient);
  set_bool(n, "local_viewer", model.local_viewer);
  set_bool(n, "two_side", model.two_side);
  set_enum(n, "color_control", color_control_names(), model.color_control);
}

// The listed capabilities on, every other one off (GL's initial state is all off).
void apply_enables(const YAML::Node& list, Enables& enables) {
  enables = Enables{};
  for (const YAML::Node& n : list) enables.*(capability_names().at(n.Scalar())) = true;
}

}  // namespace

void apply_state_keys(const YAML::Node& node, const glm::dmat4& view, FixedFunctionState& state,
                      const std::string& file) {
  if (const YAML::Node n = node["light_model"]) apply_light_model(n, state.light_model);
  if (const YAML::Node n = node["lights"]) apply_lights(n, view, state, file);
  if (const YAML::Node n = node["material"]) apply_material(n, state);
  if (const YAML::Node n = node["enable"]) apply_enables(n, state.enable);
  set_enum(node, "shade_model", shade_model_names(), state.shade_model);
  set_enum(node, "front_face", front_face_names(), state.front_face);
  set_enum(node, "cull_face", face_names(), state.cull_face);
  if (const YAML::Node n = node["color_material"]) {
    set_enum(n, "face", face_names(), state.color_material.face);
    set_enum(n, "mode", color_material_mode_names(), state.color_material.mode);
  }
}

void apply_specular_model(const YAML::Node& node, SpecularModel& model) {
  set_enum(node, "specular_model", specular_model_names(), model);
}

}  // namespace glc
