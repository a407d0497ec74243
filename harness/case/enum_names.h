// The names the case format uses for GL enums, mapped to the Scene's types. The key table
// (case_keys.cpp) lists the same names; enum_names_test.cpp checks that every one maps.
#pragma once

#include <map>
#include <string>

#include "scene/pixel_probe.h"
#include "scene/scene.h"

namespace glc {

const std::map<std::string, Face>& face_names();
const std::map<std::string, ShadeModel>& shade_model_names();
const std::map<std::string, FrontFace>& front_face_names();
const std::map<std::string, ColorMaterialMode>& color_material_mode_names();
const std::map<std::string, ColorControl>& color_control_names();
const std::map<std::string, SpecularModel>& specular_model_names();
const std::map<std::string, Primitive>& primitive_names();
const std::map<std::string, ProbeShading>& probe_shading_names();  // expect.probes[].shading
const std::map<std::string, bool Enables::*>& capability_names();

// The name of a primitive, for messages.
std::string primitive_name(Primitive p);

}  // namespace glc
