// What a case may say about backends, as data: their names and what each can render. The
// backend catalog (harness/backends/catalog.h) fills a BackendVocabulary and hands it to the
// case loader, so a case names backends without depending on their code
// (docs/architecture.md "backends/").
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glc {

// A user's shader pair, named on the command line and in cases as "glsl:VERT,FRAG".
struct UserShaderPair {
  std::string vertex;
  std::string fragment;
};

inline constexpr std::string_view kUserShaderPrefix = "glsl:";

// "glsl:a.vert,b.frag" -> {a.vert, b.frag}; nullopt unless the name has the prefix, exactly one
// comma and a file on either side of it.
std::optional<UserShaderPair> parse_user_shader_name(std::string_view name);
std::string user_shader_name(const UserShaderPair& pair);

// The specular model of spec 2.14.1 is the half vector; a scene lit with the reflection vector
// (scene/state.h SpecularModel) can be rendered only where the vocabulary says so.
inline constexpr const char* kReflectionNotSupported =
    "cannot render specular_model: reflection (GL uses the half vector, spec 2.14.1)";

struct BackendVocabulary {
  std::vector<std::string> names{};  // every fixed name, in catalog order
  std::vector<std::string>
      renders_reflection_names{};               // those that model SpecularModel::reflection
  bool user_shaders_render_reflection = false;  // glsl:VERT,FRAG
  std::vector<std::string> capabilities{};      // what `expect.require` may name (catalog.h)

  bool knows(std::string_view name) const;  // a fixed name or a well-formed glsl:VERT,FRAG
  bool renders_reflection(std::string_view name) const;
};

}  // namespace glc
