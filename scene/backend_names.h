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

// How a fixed-function GL backend submits a draw's geometry. Mesa implements each with code of
// its own (immediate mode, vertex arrays, buffer objects, display-list save and replay), so each
// is a backend variant, named "BACKEND@PATH" ("osmesa@vbo"). Immediate mode is the plain name.
enum class SubmitPath { immediate, arrays, vbo, display_list };

struct SubmitPathInfo {
  SubmitPath path = SubmitPath::immediate;
  std::string_view name{};  // as written after '@'
  std::string_view what{};  // the GL calls, in a few words
};
inline constexpr SubmitPathInfo kSubmitPaths[] = {
    {SubmitPath::immediate, "immediate", "glBegin, glColor, glNormal, glVertex per vertex, glEnd"},
    {SubmitPath::arrays, "arrays",
     "client vertex, normal and colour arrays (glVertexPointer...), glDrawArrays"},
    {SubmitPath::vbo, "vbo",
     "one interleaved buffer object (glBindBuffer, glBufferData), the same pointers, an element "
     "buffer, glDrawElements"},
    {SubmitPath::display_list, "display_list",
     "the draw's state calls (glLight, glMaterial, ...) and its glBegin/glEnd compiled into a "
     "display list (glNewList), then glCallList"},
};

inline constexpr char kSubmitSeparator = '@';

std::string_view submit_path_name(SubmitPath path);

// A backend name with its submit path.
struct SubmitName {
  std::string backend{};  // the name before '@'
  SubmitPath path = SubmitPath::immediate;
  bool operator==(const SubmitName&) const = default;
};

// "osmesa@vbo" -> {osmesa, vbo}; "osmesa" -> {osmesa, immediate}. nullopt for a glsl: name, an
// empty side of '@', a second '@', a path kSubmitPaths lacks, and "B@immediate" (immediate mode
// is the plain name, so that one render has one name). Which backends take a path is the
// catalog's (harness/backends/catalog.h).
std::optional<SubmitName> parse_submit_name(std::string_view name);
// The inverse: "osmesa" for {osmesa, immediate}, "osmesa@vbo" for {osmesa, vbo}.
std::string submit_name(const SubmitName& name);

// Why `name`, which holds '@', is no well-formed "BACKEND@PATH" (for messages), or "".
std::string submit_name_problem(std::string_view name);

// The specular model of spec 2.14.1 is the half vector; a scene lit with the reflection vector
// (scene/state.h SpecularModel) can be rendered only where the vocabulary says so.
inline constexpr const char* kReflectionNotSupported =
    "cannot render specular_model: reflection (GL uses the half vector, spec 2.14.1)";

struct BackendVocabulary {
  std::vector<std::string> names{};  // every fixed name, in catalog order, then each BACKEND@PATH
  std::vector<std::string>
      renders_reflection_names{};               // those that model SpecularModel::reflection
  bool user_shaders_render_reflection = false;  // glsl:VERT,FRAG
  std::vector<std::string> capabilities{};      // what `expect.require` may name (catalog.h)

  bool knows(std::string_view name) const;  // a fixed name or a well-formed glsl:VERT,FRAG
  bool renders_reflection(std::string_view name) const;
};

}  // namespace glc
