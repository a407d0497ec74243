#include "harness/backends/catalog.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "harness/backends/mesa_backends.h"
#include "harness/backends/reference_backend.h"

namespace glc {
namespace {

std::unique_ptr<Backend> make_reference(const BackendRequest& r) {
  return make_reference_backend(r.name, r.coverage);
}
// The submit path a fixed-function row's name carries ("osmesa@vbo"); find() has accepted it.
SubmitPath submit_path_of(const BackendRequest& r) {
  const std::optional<SubmitName> n = parse_submit_name(r.name);
  return n ? n->path : SubmitPath::immediate;
}
std::unique_ptr<Backend> make_osmesa(const BackendRequest& r) {
  return make_osmesa_backend(GalliumDriver::llvmpipe, submit_path_of(r));
}
std::unique_ptr<Backend> make_osmesa_softpipe(const BackendRequest& r) {
  return make_osmesa_backend(GalliumDriver::softpipe, submit_path_of(r));
}
std::unique_ptr<Backend> make_egl(const BackendRequest& r) {
  return make_egl_backend(r.egl_device, submit_path_of(r));
}
std::unique_ptr<Backend> make_glsl_gouraud(const BackendRequest&) {
  return make_glsl_backend(BuiltinProgram::gouraud);
}
std::unique_ptr<Backend> make_glsl_phong(const BackendRequest&) {
  return make_glsl_backend(BuiltinProgram::phong);
}
std::unique_ptr<Backend> make_glsl_phong_builtins(const BackendRequest&) {
  return make_glsl_backend(BuiltinProgram::phong_builtins);
}
std::unique_ptr<Backend> make_user_glsl(const BackendRequest& r) {
  const std::optional<UserShaderPair> pair = parse_user_shader_name(r.name);
  return pair ? make_user_glsl_backend(pair->vertex, pair->fragment) : nullptr;
}

using K = BackendKind;
using D = DefaultComparison;

// Every backend, in report order (the order of `known_backend_names()`, of the view's keys and
// of the schema's list).
const std::vector<CatalogRow> kRows = {
    {.name = "reference",
     .what = "CPU reference, double, per-vertex lighting and shade_model",
     .capabilities = {"double-precision", "reflection-specular"},
     .make = make_reference},
    {.name = "reference-phong",
     .what = "CPU reference, double, per-fragment lighting",
     .capabilities = {"double-precision", "per-fragment-lighting", "reflection-specular"},
     .make = make_reference},
    {.name = "reference-float",
     .what = "CPU reference, float, per-vertex lighting",
     .capabilities = {"reflection-specular"},
     .modelled_by = "reference",
     .default_comparison = D::reflection_cases,
     .default_order = 1,
     .make = make_reference},
    {.name = "reference-phong-float",
     .what = "CPU reference, float, per-fragment lighting",
     .capabilities = {"per-fragment-lighting", "reflection-specular"},
     .modelled_by = "reference-phong",
     .default_comparison = D::reflection_cases,
     .default_order = 2,
     .make = make_reference},
    {.name = "osmesa",
     .what = "Mesa fixed function through OSMesa, llvmpipe",
     .kind = K::mesa_fixed_function,
     .isolated = true,
     .gallium_driver = "llvmpipe",
     .submit_paths = true,
     .capabilities = {"fixed-function"},
     .modelled_by = "reference",
     .default_comparison = D::every_case,
     .default_order = 1,
     .make = make_osmesa},
    {.name = "osmesa-softpipe",
     .what = "Mesa fixed function through OSMesa, softpipe",
     .kind = K::mesa_fixed_function,
     .isolated = true,
     .gallium_driver = "softpipe",
     .submit_paths = true,
     .capabilities = {"fixed-function"},
     .modelled_by = "reference",
     .modelled_with_softpipe_coverage = true,
     .modelled_quad_diagonals = kSoftpipeQuadDiagonals,
     .default_comparison = D::every_case,
     .default_order = 4,
     .make = make_osmesa_softpipe},
    {.name = "egl",
     .what = "Mesa fixed function through EGL without a surface, llvmpipe",
     .kind = K::mesa_fixed_function,
     .isolated = true,
     .gallium_driver = "llvmpipe",
     .software_egl = true,
     .takes_egl_device = true,
     .submit_paths = true,
     .capabilities = {"fixed-function"},
     .modelled_by = "reference",
     .default_comparison = D::every_case,
     .default_order = 2,
     .make = make_egl},
    {.name = "glsl-gouraud",
     .what = "harness/shaders/ per-vertex program on OSMesa llvmpipe",
     .kind = K::glsl,
     .isolated = true,
     .gallium_driver = "llvmpipe",
     .capabilities = {"glsl-120"},
     .modelled_by = "reference",
     .default_comparison = D::every_case,
     .default_order = 3,
     .make = make_glsl_gouraud},
    {.name = "glsl-phong",
     .what = "harness/shaders/ per-fragment program on OSMesa llvmpipe",
     .kind = K::glsl,
     .isolated = true,
     .gallium_driver = "llvmpipe",
     .capabilities = {"glsl-120", "per-fragment-lighting"},
     .modelled_by = "reference-phong",
     .default_comparison = D::every_case,
     .default_order = 5,
     .make = make_glsl_phong},
    {.name = "glsl-phong-builtins",
     .what = "harness/shaders/ per-fragment program on GLSL's built-in uniforms, OSMesa llvmpipe",
     .kind = K::glsl,
     .isolated = true,
     .gallium_driver = "llvmpipe",
     .capabilities = {"glsl-120", "per-fragment-lighting"},
     .modelled_by = "reference-phong",
     .default_comparison = D::every_case,
     .default_order = 6,
     .make = make_glsl_phong_builtins,
     .same_program_as = "glsl-phong"},
    {.name = kUserShaderPrefix,
     .what = "a user's shader pair glsl:VERT,FRAG on OSMesa llvmpipe",
     .kind = K::glsl,
     .user_shaders = true,
     .isolated = true,
     .gallium_driver = "llvmpipe",
     .capabilities = {"glsl-120", "reflection-specular"},
     .modelled_by = "reference",
     .make = make_user_glsl},
};

// modelled_quad_diagonals is indexed by SubmitPath.
static_assert(kSubmitPaths[0].path == SubmitPath::immediate &&
              kSubmitPaths[1].path == SubmitPath::arrays &&
              kSubmitPaths[2].path == SubmitPath::vbo &&
              kSubmitPaths[3].path == SubmitPath::display_list);

bool has(const CatalogRow& row, std::string_view capability) {
  return std::find(row.capabilities.begin(), row.capabilities.end(), capability) !=
         row.capabilities.end();
}

constexpr std::string_view kReflection = "reflection-specular";

}  // namespace

BackendCatalog::BackendCatalog(std::vector<CatalogRow> rows) : rows_(std::move(rows)) {
  std::set<std::pair<DefaultComparison, int>> places;
  for (const CatalogRow& row : rows_) {
    if (!row.make || row.name.empty())
      throw std::logic_error("a catalog row needs a name and a factory");
    if (row.default_comparison != D::never &&
        !places.emplace(row.default_comparison, row.default_order).second)
      throw std::logic_error("catalog rows " + std::string(row.name) +
                             " and another share a default comparison's place " +
                             std::to_string(row.default_order));
    if (row.user_shaders) {
      vocabulary_.user_shaders_render_reflection = has(row, kReflection);
      continue;
    }
    names_.emplace_back(row.name);
    if (has(row, kReflection)) vocabulary_.renders_reflection_names.emplace_back(row.name);
    if (!row.submit_paths) continue;
    if (row.name.find(kSubmitSeparator) != std::string_view::npos)
      throw std::logic_error("catalog row " + std::string(row.name) +
                             " takes submit paths and so may not hold '@'");
    for (const SubmitPathInfo& info : kSubmitPaths)
      if (info.path != SubmitPath::immediate)
        submit_variant_names_.push_back(submit_name({std::string(row.name), info.path}));
  }
  vocabulary_.names = names_;
  vocabulary_.names.insert(vocabulary_.names.end(), submit_variant_names_.begin(),
                           submit_variant_names_.end());
  for (const Capability& c : kCapabilities) vocabulary_.capabilities.emplace_back(c.name);
}

const CatalogRow* BackendCatalog::find(std::string_view name) const {
  for (const CatalogRow& row : rows_)
    if (row.user_shaders ? parse_user_shader_name(name).has_value() : row.name == name) return &row;
  // NAME@PATH: the row NAME, when it takes submit paths.
  const std::optional<SubmitName> variant = parse_submit_name(name);
  if (!variant || variant->path == SubmitPath::immediate) return nullptr;
  for (const CatalogRow& row : rows_)
    if (row.submit_paths && row.name == variant->backend) return &row;
  return nullptr;
}

std::string BackendCatalog::name_list() const {
  std::string list;
  for (const std::string& n : names_) list += (list.empty() ? "" : ", ") + n;
  list += ", glsl:VERT,FRAG";
  std::string bases;
  for (const CatalogRow& row : rows_)
    if (row.submit_paths) bases += ", " + std::string(row.name) + kSubmitSeparator + "PATH";
  if (bases.empty()) return list;
  std::string paths;
  for (const SubmitPathInfo& info : kSubmitPaths)
    if (info.path != SubmitPath::immediate)
      paths += (paths.empty() ? "" : ", ") + std::string(info.name);
  return list + bases + " (PATH: " + paths + ")";
}

std::string BackendCatalog::unknown(std::string_view name) const {
  if (name.starts_with(kUserShaderPrefix))
    return "'" + std::string(name) +
           "' is no shader pair: write glsl:VERTEX_FILE,FRAGMENT_FILE with exactly one comma "
           "(copy shaders whose path holds a comma to one that does not)";
  if (name.find(kSubmitSeparator) != std::string_view::npos) {
    if (std::string problem = submit_name_problem(name); !problem.empty()) return problem;
    const std::string backend(name.substr(0, name.find(kSubmitSeparator)));
    std::string takers;
    for (const CatalogRow& row : rows_)
      if (row.submit_paths) takers += (takers.empty() ? "" : ", ") + std::string(row.name);
    const bool exists = std::find(names_.begin(), names_.end(), backend) != names_.end();
    return "'" + std::string(name) + "': " +
           (exists ? backend + " takes no submit path" : "unknown backend '" + backend + "'") +
           " (the backends that do: " + (takers.empty() ? "none" : takers) + ")";
  }
  return "unknown backend '" + std::string(name) + "' (known: " + name_list() + ")";
}

std::unique_ptr<Backend> BackendCatalog::make(const BackendRequest& request) const {
  const CatalogRow* row = find(request.name);
  return row ? row->make(request) : nullptr;
}

std::optional<std::string> BackendCatalog::cannot_render(
    std::string_view backend, bool reflection_case,
    const std::vector<std::string>& required) const {
  const CatalogRow* row = find(backend);
  if (!row) return unknown(backend);
  if (reflection_case && !has(*row, kReflection))
    return std::string(backend) + " " + kReflectionNotSupported;
  for (const std::string& capability : required)
    if (!has(*row, capability))
      return std::string(backend) + " lacks " + capability + ", which the case requires";
  return std::nullopt;
}

std::vector<std::pair<std::string, std::string>> BackendCatalog::default_comparisons(
    bool reflection_case) const {
  const DefaultComparison wanted = reflection_case ? D::reflection_cases : D::every_case;
  std::map<int, const CatalogRow*> ordered;
  for (const CatalogRow& row : rows_)
    if (row.default_comparison == wanted) ordered.emplace(row.default_order, &row);
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [order, row] : ordered)
    out.emplace_back(std::string(row->modelled_by), std::string(row->name));
  return out;
}

ModellingReference BackendCatalog::modelling_reference(std::string_view backend) const {
  const CatalogRow* row = find(backend);
  if (!row || row->modelled_by.empty()) return {std::string(backend), false, QuadDiagonal::v0_v2};
  const std::optional<SubmitName> n = parse_submit_name(backend);
  const SubmitPath path = n && row->submit_paths ? n->path : SubmitPath::immediate;
  return {std::string(row->modelled_by), row->modelled_with_softpipe_coverage,
          row->modelled_quad_diagonals[static_cast<std::size_t>(path)]};
}

const BackendCatalog& builtin_backends() {
  static const BackendCatalog catalog(kRows);
  return catalog;
}

}  // namespace glc
