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

std::string_view submit_path_name(SubmitPath path) {
  for (const SubmitPathInfo& info : kSubmitPaths)
    if (info.path == path) return info.name;
  return "immediate";
}

std::optional<SubmitName> parse_submit_name(std::string_view name) {
  if (name.empty() || name.starts_with(kUserShaderPrefix)) return std::nullopt;
  const std::size_t at = name.find(kSubmitSeparator);
  if (at == std::string_view::npos) return SubmitName{std::string(name), SubmitPath::immediate};
  if (!submit_name_problem(name).empty()) return std::nullopt;
  const std::string_view path = name.substr(at + 1);
  for (const SubmitPathInfo& info : kSubmitPaths)
    if (info.name == path) return SubmitName{std::string(name.substr(0, at)), info.path};
  return std::nullopt;
}

std::string submit_name(const SubmitName& name) {
  if (name.path == SubmitPath::immediate) return name.backend;
  return name.backend + kSubmitSeparator + std::string(submit_path_name(name.path));
}

std::string submit_name_problem(std::string_view name) {
  const std::size_t at = name.find(kSubmitSeparator);
  if (at == std::string_view::npos) return "";
  const std::string quoted = "'" + std::string(name) + "'";
  const std::string_view backend = name.substr(0, at);
  const std::string_view path = name.substr(at + 1);
  std::string known;
  for (const SubmitPathInfo& info : kSubmitPaths)
    if (info.path != SubmitPath::immediate)
      known += (known.empty() ? "" : ", ") + std::string(info.name);
  if (backend.empty()) return quoted + " names no backend before '@'";
  if (path.find(kSubmitSeparator) != std::string_view::npos)
    return quoted + " has more than one '@'";
  if (path == submit_path_name(SubmitPath::immediate))
    return quoted + ": immediate mode is the plain name '" + std::string(backend) + "'";
  for (const SubmitPathInfo& info : kSubmitPaths)
    if (info.name == path) return "";
  return quoted + ": unknown submit path '" + std::string(path) + "' (known: " + known +
         "; the plain name '" + std::string(backend) + "' is immediate mode)";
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
