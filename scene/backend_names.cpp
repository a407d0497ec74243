#include "scene/backend_names.h"

#include <algorithm>

namespace glc {

std::optional<UserShaderPair> parse_user_shader_name(std::string_view name) {
  if (!name.starts_with(kUserShaderPrefix)) return std::nullopt;
  const std::string_view pair = name.substr(kUserShaderPrefix.size());
  const std::size_t comma = pair.find(',');
  if (comma == std::string_view::npos || comma == 0 || comma + 1 == pair.size() ||
      pair.find(',', comma + 1) != std::string_view::npos)
    return std::nullopt;
  return UserShaderPair{std::string(pair.substr(0, comma)), std::string(pair.substr(comma + 1))};
}

std::string user_shader_name(const UserShaderPair& pair) {
  return std::string(kUserShaderPrefix) + pair.vertex + "," + pair.fragment;
}

bool BackendVocabulary::knows(std::string_view name) const {
  return std::find(names.begin(), names.end(), name) != names.end() ||
         parse_user_shader_name(name).has_value();
}

bool BackendVocabulary::renders_reflection(std::string_view name) const {
  if (parse_user_shader_name(name)) return user_shaders_render_reflection;
  return std::find(renders_reflection_names.begin(), renders_reflection_names.end(), name) !=
         renders_reflection_names.end();
}

}  // namespace glc
