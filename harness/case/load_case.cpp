#include "harness/case/load_case.h"

#include <algorithm>
#include <filesystem>
#include <unordered_set>

#include "harness/case/build_draws.h"
#include "harness/case/build_expectations.h"
#include "harness/case/build_state.h"
#include "harness/case/gl_floats.h"
#include "harness/case/key_spec.h"
#include "harness/case/reading.h"
#include "harness/case/transforms.h"
#include "harness/case/validate.h"
#include "harness/case/work_limits.h"
#include "harness/case/yaml_reader.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

// The path under cases_root without its extension; a file outside the root is named by its stem.
std::string case_name(const std::string& path, const std::string& cases_root) {
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(path, ec);
  const fs::path root = fs::weakly_canonical(cases_root, ec);
  const fs::path relative = file.lexically_relative(root);
  const bool inside = !relative.empty() && *relative.begin() != "..";
  const fs::path name = inside ? relative : fs::path(path).filename();
  return name.parent_path().empty() ? name.stem().string()
                                    : (name.parent_path() / name.stem()).generic_string();
}

std::vector<std::string> case_tags(const std::string& name, const YAML::Node& tags) {
  // In order of first appearance, each once; the set keeps that linear in the tag count (a
  // search of the list made 200,000 tags take 38 s).
  std::vector<std::string> out;
  std::unordered_set<std::string> seen;
  const auto add = [&](const std::string& tag) {
    if (seen.insert(tag).second) out.push_back(tag);
  };
  const fs::path folder = fs::path(name).parent_path();
  if (!folder.empty()) add(folder.generic_string());
  for (const YAML::Node& t : tags) add(t.Scalar());
  return out;
}

void read_framebuffer(const YAML::Node& root, Scene& scene) {
  if (const YAML::Node size = root["size"]) {
    scene.width = static_cast<int>(number_of(size[0]));
    scene.height = static_cast<int>(number_of(size[1]));
  }
  scene.clear_color = value_or(root, "clear", scene.clear_color, vec4_of);
  scene.clear_depth = value_or(root, "clear_depth", scene.clear_depth, number_of);
  if (const YAML::Node range = root["depth_range"]) {
    scene.depth_range_near = number_of(range[0]);
    scene.depth_range_far = number_of(range[1]);
  }
}

bool any_reflection_specular(const Scene& scene) {
  return std::any_of(scene.draws.begin(), scene.draws.end(),
                     [](const Draw& d) { return d.specular_model == SpecularModel::reflection; });
}

// Lights without lighting are legal GL and are ignored (spec 2.14.1); in a case they are almost
// always a forgotten `enable: [lighting]`.
void warn_unlit_lights(const YAML::Node& root, const Scene& scene, const std::string& file,
                       std::vector<CaseWarning>& warnings) {
  const YAML::Node lights = root["lights"];
  const bool lit = std::any_of(scene.draws.begin(), scene.draws.end(),
                               [](const Draw& d) { return d.state.enable.lighting; });
  if (!lights || lights.size() == 0 || lit) return;
  const Location l = location_of(lights);
  warnings.push_back({file, l.line, l.column,
                      "lights are listed but no draw enables lighting, so GL ignores them "
                      "(add lighting to enable)"});
}

Scene build_scene(const YAML::Node& root, const std::string& file,
                  std::vector<CaseWarning>& warnings) {
  Scene scene;
  read_framebuffer(root, scene);
  const double aspect = static_cast<double>(scene.width) / scene.height;
  WorkTally work(file);
  DrawContext context{file,
                      glm::dmat4{1.0},
                      glm::dmat4{1.0},
                      FixedFunctionState{},
                      SpecularModel::half_vector,
                      warnings,
                      work};
  if (const YAML::Node v = root["view"]) context.view = view_matrix(v, file);
  if (const YAML::Node p = root["projection"])
    context.projection = projection_matrix(p, aspect, file);
  apply_state_keys(root, context.view, context.state, file);
  apply_specular_model(root, context.specular_model);
  check_pixel_draws(scene.width, scene.height, root["draws"], file);
  for (const YAML::Node& draw : root["draws"]) append_draws(draw, context, scene.draws);
  warn_unlit_lights(root, scene, file, warnings);
  return scene;
}

}  // namespace

LoadedCase load_case(const std::string& path, const std::string& cases_root,
                     const BackendVocabulary& backends) {
  const YAML::Node root = read_case_yaml(path);
  check_yaml_size(root, path);
  validate_node(root, case_spec(), path, backends);
  LoadedCase c;
  c.path = path;
  c.name = case_name(path, cases_root);
  c.description = root["description"] ? root["description"].Scalar() : "";
  c.tags = case_tags(c.name, root["tags"]);
  c.scene = build_scene(root, path, c.warnings);
  round_to_gl_floats(c.scene);
  c.scene.name = c.name;
  c.expect = build_expectations(root["expect"], any_reflection_specular(c.scene), path, backends,
                                c.scene.width, c.scene.height);
  return c;
}

}  // namespace glc
