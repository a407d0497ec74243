// Every name the key table accepts for a GL enum maps to a Scene value, so a value that passes
// validation can never be unknown to the builders (which look names up with map::at).
#include <catch2/catch.hpp>

#include "harness/case/enum_names.h"
#include "harness/case/key_spec.h"

namespace {

std::vector<std::string> keys_of(const auto& names) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : names) keys.push_back(k);
  return keys;
}

// The names each enumeration key is read with.
std::vector<std::string> mapped_names(const std::string& key) {
  if (key == "shade_model") return keys_of(glc::shade_model_names());
  if (key == "front_face") return keys_of(glc::front_face_names());
  if (key == "cull_face" || key == "face") return keys_of(glc::face_names());
  if (key == "mode") return keys_of(glc::color_material_mode_names());
  if (key == "color_control") return keys_of(glc::color_control_names());
  if (key == "specular_model") return keys_of(glc::specular_model_names());
  if (key == "primitive") return keys_of(glc::primitive_names());
  if (key == "shading") return keys_of(glc::probe_shading_names());
  if (key == "enable") return keys_of(glc::capability_names());
  if (key == "space") return {"eye", "view"};  // compared as text by build_state.cpp
  return {};
}

// Visits every enumeration in the table with the key it sits under.
void each_enumeration(const glc::Spec& spec, const std::string& key, int& count) {
  if (spec.kind == glc::Kind::enumeration) {
    ++count;
    INFO("key '" << key << "'");
    const std::vector<std::string> mapped = mapped_names(key);
    REQUIRE_FALSE(mapped.empty());
    for (const std::string& v : spec.values)
      CHECK(std::find(mapped.begin(), mapped.end(), v) != mapped.end());
  }
  for (const glc::Spec& e : spec.element) each_enumeration(e, key, count);
  for (const glc::Field& f : spec.fields) each_enumeration(f.spec, f.name, count);
}

}  // namespace

TEST_CASE("every enumeration value in the key table maps to a Scene value") {
  int count = 0;
  each_enumeration(glc::case_spec(), "", count);
  CHECK(count >= 20);  // case level, per draw, and the meshes' primitives
}

TEST_CASE("primitive names round-trip") {
  for (const auto& [name, value] : glc::primitive_names())
    CHECK(glc::primitive_name(value) == name);
}
