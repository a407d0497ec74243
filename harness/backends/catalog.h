// Every backend glconform knows, one row each, in one table (catalog.cpp): the name users write,
// what renders, whether it runs in a child process and with which Mesa driver, what it can
// render, which reference variant models it, and how it is made. Adding a backend is one row
// plus its implementation (docs/architecture.md "backends/").
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "harness/backends/backend.h"
#include "reference_impl/coverage_profile.h"
#include "scene/backend_names.h"

namespace glc {

enum class BackendKind { reference, mesa_fixed_function, glsl };

// When a case that states no `expect.compare` compares a row with the reference that models it.
enum class DefaultComparison { never, every_case, reflection_cases };

// The diagonal along which a driver splits a smooth-shaded quad, per submit path (indexed by
// SubmitPath: immediate, arrays, vbo, display_list), measured in docs/mesa-notes.md "Submit
// paths": llvmpipe along v0-v2 from glBegin/glEnd and glDrawArrays, along v1-v3 from
// glDrawElements and display lists; softpipe along v1-v3 on every path.
using QuadDiagonalPerPath = std::array<QuadDiagonal, std::size(kSubmitPaths)>;
inline constexpr QuadDiagonalPerPath kLlvmpipeQuadDiagonals = {
    QuadDiagonal::v0_v2, QuadDiagonal::v0_v2, QuadDiagonal::v1_v3, QuadDiagonal::v1_v3};
inline constexpr QuadDiagonalPerPath kSoftpipeQuadDiagonals = {
    QuadDiagonal::v1_v3, QuadDiagonal::v1_v3, QuadDiagonal::v1_v3, QuadDiagonal::v1_v3};

// What a row's factory is given: the name as written (glsl:VERT,FRAG carries its files), the
// coverage profile for a reference, the EGL device for egl.
struct BackendRequest {
  BackendRequest(std::string backend) : name(std::move(backend)) {}  // NOLINT: a name converts
  BackendRequest(std::string backend, CoverageProfile profile)
      : name(std::move(backend)), coverage(profile) {}

  std::string name;
  CoverageProfile coverage = CoverageProfile::llvmpipe();
  std::optional<int> egl_device;
};

// What a case may require of a backend (`expect.require`), each with what it means. A
// comparison with a backend that lacks a required capability is not supported, with the reason.
struct Capability {
  std::string_view name;
  std::string_view meaning;
};
inline constexpr Capability kCapabilities[] = {
    {"fixed-function", "the GL's own fixed-function pipeline (spec 2.14) renders it"},
    {"glsl-120", "GLSL 1.20 programs render it, reading the GL state through built-ins"},
    {"per-fragment-lighting", "lighting is evaluated per fragment (Phong shading)"},
    {"double-precision", "the lighting and rasterization are computed in double"},
    {"reflection-specular",
     "it can light with (r . v)^s instead of GL's (n . h)^s (specular_model: reflection)"},
};

struct CatalogRow {
  std::string_view name{};  // the name users write; for glsl:VERT,FRAG, the prefix "glsl:"
  std::string_view what{};  // what renders, in a few words
  BackendKind kind = BackendKind::reference;
  bool user_shaders = false;  // the name carries a shader pair (glsl:VERT,FRAG)
  // Rendered in a child process (harness/isolation/) with GALLIUM_DRIVER set to this driver,
  // because a driver can crash and a shader can loop forever.
  bool isolated = false;
  std::string_view gallium_driver{};  // "llvmpipe", "softpipe"; empty for the reference
  bool software_egl = false;          // also LIBGL_ALWAYS_SOFTWARE=1 (EGL's default device)
  bool takes_egl_device = false;      // `render --egl-device N` applies
  // Also named NAME@PATH for every submit path but immediate, the plain name's
  // (scene/backend_names.h kSubmitPaths): the factory reads the path from the name.
  bool submit_paths = false;
  std::vector<std::string_view> capabilities{};  // of kCapabilities, what a case may require
  std::string_view modelled_by{};                // the reference variant it is compared with
  bool modelled_with_softpipe_coverage = false;  // that reference uses softpipe's coverage
  // The split of smooth quads that reference uses on each submit path (the row's driver's; the
  // rows that take no path use the immediate entry).
  QuadDiagonalPerPath modelled_quad_diagonals = kLlvmpipeQuadDiagonals;
  DefaultComparison default_comparison = DefaultComparison::never;
  int default_order = 0;  // its place among a case's default comparisons (report order)
  std::unique_ptr<Backend> (*make)(const BackendRequest&) = nullptr;
  // The row that lights the same way from the GL's primary state built-ins (gl_LightSource,
  // gl_FrontMaterial), where this one reads the derived ones (light products, halfVector,
  // spotCosCutoff; harness/shaders/README.md): where that row agrees with the reference and this
  // one does not, the difference is in the derived built-in state (harness/builtins/).
  std::string_view same_program_as{};
};

// The reference variant that models a backend (itself for a reference that models nothing
// else), whether with softpipe's coverage rules, and the split of smooth quads it uses: the one
// the backend's driver uses on the backend's submit path.
struct ModellingReference {
  std::string backend;
  bool softpipe_coverage = false;
  QuadDiagonal smooth_quad_diagonal = QuadDiagonal::v0_v2;
};

// A table of rows and everything decided from them. The program uses one, builtin_backends();
// tests build others (a toy backend is one more row).
class BackendCatalog {
 public:
  explicit BackendCatalog(std::vector<CatalogRow> rows);

  const std::vector<CatalogRow>& rows() const { return rows_; }  // in report order
  // An exact name, or the user row for a well-formed glsl:VERT,FRAG; nullptr when unknown.
  const CatalogRow* find(std::string_view name) const;
  const std::vector<std::string>& names() const { return names_; }  // fixed names, report order
  // Every NAME@PATH of the rows that take submit paths, in row order, then kSubmitPaths order.
  const std::vector<std::string>& submit_variant_names() const { return submit_variant_names_; }
  // "reference, ..., glsl:VERT,FRAG, osmesa@PATH, ... (PATH: arrays, vbo or display_list)",
  // for messages
  std::string name_list() const;
  // Why `name` is no backend of this catalog, for every command's message: the names it knows,
  // or, for a glsl: name that is no shader pair, the one-comma rule, or, for NAME@PATH, what is
  // wrong with the path or that NAME takes none.
  std::string unknown(std::string_view name) const;
  const BackendVocabulary& vocabulary() const { return vocabulary_; }  // for the case loader
  std::unique_ptr<Backend> make(const BackendRequest& request) const;  // nullptr when unknown
  // Why `backend` cannot render a case, or nullopt when it can; `reflection_case`: some draw
  // asks for SpecularModel::reflection (Expectations::reference_only).
  // `required`: the case's expect.require.
  std::optional<std::string> cannot_render(std::string_view backend, bool reflection_case,
                                           const std::vector<std::string>& required = {}) const;
  // The comparisons {expected, actual} a case gets when it states none, in report order.
  std::vector<std::pair<std::string, std::string>> default_comparisons(bool reflection_case) const;
  ModellingReference modelling_reference(std::string_view backend) const;

 private:
  std::vector<CatalogRow> rows_;
  std::vector<std::string> names_;
  std::vector<std::string> submit_variant_names_;
  BackendVocabulary vocabulary_;
};

// The backends of this program (catalog.cpp), and shorthands for its members.
const BackendCatalog& builtin_backends();

inline const CatalogRow* find_backend(std::string_view name) {
  return builtin_backends().find(name);
}
inline const std::vector<std::string>& known_backend_names() {
  return builtin_backends().names();
}
inline const std::vector<std::string>& submit_variant_names() {
  return builtin_backends().submit_variant_names();
}
inline std::string known_backend_list() {
  return builtin_backends().name_list();
}
inline std::string unknown_backend(std::string_view name) {
  return builtin_backends().unknown(name);
}
inline const BackendVocabulary& backend_vocabulary() {
  return builtin_backends().vocabulary();
}
// Mesa backends render in this process here; isolated_render.h runs them in a child.
inline std::unique_ptr<Backend> make_backend(const BackendRequest& request) {
  return builtin_backends().make(request);
}
inline std::unique_ptr<Backend> make_backend(const std::string& name) {
  return builtin_backends().make(BackendRequest{name});
}
inline std::optional<std::string> cannot_render(std::string_view backend, bool reflection_case,
                                                const std::vector<std::string>& required = {}) {
  return builtin_backends().cannot_render(backend, reflection_case, required);
}
inline std::vector<std::pair<std::string, std::string>> default_comparisons(bool reflection_case) {
  return builtin_backends().default_comparisons(reflection_case);
}
inline ModellingReference modelling_reference(std::string_view backend) {
  return builtin_backends().modelling_reference(backend);
}

}  // namespace glc
