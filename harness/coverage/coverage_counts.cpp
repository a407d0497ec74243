#include "harness/coverage/coverage_counts.h"

#include <algorithm>
#include <set>

#include "harness/case/enum_names.h"
#include "harness/case/gl_floats.h"
#include "harness/case/yaml_reader.h"
#include "harness/coverage/boundaries.h"
#include "harness/coverage/coverage_items.h"

namespace glc {
namespace {

template <typename Enum>
std::string name_of(const std::map<std::string, Enum>& names, Enum value) {
  for (const auto& [name, v] : names)
    if (v == value) return name;
  return "?";
}

bool spot(const Light& l) {
  return l.spot_cutoff != 180;
}

// The GL defaults as a loaded Scene holds them: rounded to float like every value the loader
// reads (gl_floats.h), so that a default 0.2 is the loader's 0.2.
const FixedFunctionState& gl_defaults() {
  static const FixedFunctionState state = [] {
    Scene s;
    s.draws.emplace_back();
    round_to_gl_floats(s);
    return s.draws[0].state;
  }();
  return state;
}

// glLight parameters (spec 2.14.1, table 2.10) by their case key, and when each is set where it
// takes effect: the spot direction and exponent only on a spot light, attenuation only on a
// positional one (att_i = 1 for w = 0).
struct LightPname {
  const char* key;
  bool (*exercised)(const Light& l, const Light& gl_default);
};
constexpr LightPname kLightPnames[] = {
    {"ambient", [](const Light& l, const Light& d) { return l.ambient != d.ambient; }},
    {"diffuse", [](const Light& l, const Light& d) { return l.diffuse != d.diffuse; }},
    {"specular", [](const Light& l, const Light& d) { return l.specular != d.specular; }},
    {"position", [](const Light& l, const Light& d) { return l.position != d.position; }},
    {"spot_direction",
     [](const Light& l, const Light& d) {
       return spot(l) && l.spot_direction != d.spot_direction;
     }},
    {"spot_exponent",
     [](const Light& l, const Light& d) { return spot(l) && l.spot_exponent != d.spot_exponent; }},
    {"spot_cutoff", [](const Light& l, const Light& d) { return l.spot_cutoff != d.spot_cutoff; }},
    {"constant_attenuation",
     [](const Light& l, const Light& d) {
       return l.positional() && l.constant_attenuation != d.constant_attenuation;
     }},
    {"linear_attenuation",
     [](const Light& l, const Light& d) {
       return l.positional() && l.linear_attenuation != d.linear_attenuation;
     }},
    {"quadratic_attenuation",
     [](const Light& l, const Light& d) {
       return l.positional() && l.quadratic_attenuation != d.quadratic_attenuation;
     }},
};

// glMaterial parameters (spec 2.14.1, table 2.9) and the colour-material mode that replaces
// each (2.14.3), if any.
struct MaterialPname {
  const char* key;
  bool (*differs)(const Material& m, const Material& gl_default);
  bool (*tracked_by)(ColorMaterialMode mode);
};
constexpr MaterialPname kMaterialPnames[] = {
    {"ambient", [](const Material& m, const Material& d) { return m.ambient != d.ambient; },
     [](ColorMaterialMode c) {
       return c == ColorMaterialMode::ambient || c == ColorMaterialMode::ambient_and_diffuse;
     }},
    {"diffuse", [](const Material& m, const Material& d) { return m.diffuse != d.diffuse; },
     [](ColorMaterialMode c) {
       return c == ColorMaterialMode::diffuse || c == ColorMaterialMode::ambient_and_diffuse;
     }},
    {"specular", [](const Material& m, const Material& d) { return m.specular != d.specular; },
     [](ColorMaterialMode c) { return c == ColorMaterialMode::specular; }},
    {"emission", [](const Material& m, const Material& d) { return m.emission != d.emission; },
     [](ColorMaterialMode c) { return c == ColorMaterialMode::emission; }},
    {"shininess", [](const Material& m, const Material& d) { return m.shininess != d.shininess; },
     [](ColorMaterialMode) { return false; }},
};

void material_rows(const FixedFunctionState& s, Face face, std::set<std::string>& hit) {
  const Material& m = face == Face::front ? s.front_material : s.back_material;
  const Material& gl_default =
      face == Face::front ? gl_defaults().front_material : gl_defaults().back_material;
  const bool tracking = s.enable.color_material && (s.color_material.face == face ||
                                                    s.color_material.face == Face::front_and_back);
  const std::string prefix = "material." + name_of(face_names(), face) + ".";
  for (const MaterialPname& p : kMaterialPnames)
    if (p.differs(m, gl_default) && !(tracking && p.tracked_by(s.color_material.mode)))
      hit.insert(prefix + p.key);
  const bool ambient_and_diffuse_tracked =
      tracking && (kMaterialPnames[0].tracked_by(s.color_material.mode) ||
                   kMaterialPnames[1].tracked_by(s.color_material.mode));
  if (m.ambient == m.diffuse && m.ambient != gl_default.ambient &&
      m.diffuse != gl_default.diffuse && !ambient_and_diffuse_tracked)
    hit.insert(prefix + "ambient_and_diffuse");
}

std::set<std::string> draw_rows(const Draw& draw) {
  const FixedFunctionState& s = draw.state;
  std::set<std::string> hit = boundaries_reached(draw);
  if (!draw.vertices.empty()) hit.insert("primitive." + primitive_name(draw.primitive));
  for (const auto& [name, member] : capability_names())
    if (s.enable.*member) hit.insert("enable." + name);
  if (s.shade_model != ShadeModel::smooth)
    hit.insert("shade_model." + name_of(shade_model_names(), s.shade_model));
  if (s.front_face != FrontFace::ccw)
    hit.insert("front_face." + name_of(front_face_names(), s.front_face));
  if (s.enable.cull_face) hit.insert("cull_face." + name_of(face_names(), s.cull_face));
  if (!s.enable.lighting) return hit;

  hit.insert("specular_model." + name_of(specular_model_names(), draw.specular_model));
  const auto& gl_default = gl_defaults().lights;
  for (int i = 0; i < kMaxLights; ++i) {
    const Light& l = s.lights[i];
    if (!l.enabled) continue;
    const std::string index = std::to_string(i);
    hit.insert("enable.light" + index);
    for (const LightPname& p : kLightPnames)
      if (p.exercised(l, gl_default[i])) hit.insert("light." + index + "." + p.key);
  }
  material_rows(s, Face::front, hit);
  if (s.light_model.two_side) material_rows(s, Face::back, hit);
  const LightModel& model = gl_defaults().light_model;
  if (s.light_model.ambient != model.ambient) hit.insert("light_model.ambient");
  if (s.light_model.local_viewer) hit.insert("light_model.local_viewer");
  if (s.light_model.two_side) hit.insert("light_model.two_side");
  if (s.light_model.color_control != model.color_control) hit.insert("light_model.color_control");
  // Colour material on the back face alone changes nothing a one-sided draw shows.
  if (s.enable.color_material && (s.color_material.face != Face::back || s.light_model.two_side))
    hit.insert("color_material." + name_of(face_names(), s.color_material.face) + "." +
               name_of(color_material_mode_names(), s.color_material.mode));
  return hit;
}

// The rows coverage_items derives from the key table's one-of forms, walked in the tree the
// same way: "PATH.BRANCH" for a branch used, "PATH=VALUE" for a choice inside one (a choice's
// documented default counts when its key is absent).
void syntax_rows(const YAML::Node& node, const Spec& s, const std::string& path, bool inside_one_of,
                 CoverageCounts& counts) {
  const auto child = [&](const std::string& name) {
    return path.empty() ? name : path + "." + name;
  };
  switch (s.kind) {
    case Kind::object:
      if (!node.IsMap()) return;
      for (const Field& f : s.fields) {
        if (path.empty() && f.name == "expect") continue;
        const bool branch = std::find(s.exactly_one_of.begin(), s.exactly_one_of.end(), f.name) !=
                            s.exactly_one_of.end();
        const YAML::Node value = node[f.name];
        if (!value) {
          const std::string gl_default = documented_default(f.spec);
          if (inside_one_of && f.spec.kind == Kind::enumeration && !gl_default.empty())
            ++counts.hits[child(f.name) + "=" + gl_default];
          continue;
        }
        if (branch) ++counts.hits[child(f.name)];
        syntax_rows(value, f.spec, child(f.name), inside_one_of || branch, counts);
      }
      break;
    case Kind::list:
      if (!node.IsSequence()) return;
      for (const YAML::Node& item : node)
        syntax_rows(item, s.element.at(0), path + "[]", inside_one_of, counts);
      break;
    case Kind::shape:
      syntax_rows(node, s.element.at(node.IsSequence() ? 1 : 0), path, inside_one_of, counts);
      break;
    case Kind::enumeration:
      if (inside_one_of && node.IsScalar()) ++counts.hits[path + "=" + node.Scalar()];
      break;
    default:
      break;
  }
}

}  // namespace

bool CoverageCounts::reached(const std::string& id) const {
  const auto it = hits.find(id);
  return it != hits.end() && it->second > 0;
}

CoverageCounts count_coverage(const Scene& scene) {
  CoverageCounts counts;
  for (const Draw& d : scene.draws)
    for (const std::string& id : draw_rows(d)) ++counts.hits[id];
  return counts;
}

CoverageCounts count_syntax(const YAML::Node& case_root) {
  CoverageCounts counts;
  syntax_rows(case_root, case_spec(), "", false, counts);
  return counts;
}

CoverageCounts count_case(const LoadedCase& loaded) {
  CoverageCounts counts = count_coverage(loaded.scene);
  merge(counts, count_syntax(read_case_yaml(loaded.path)));
  return counts;
}

void merge(CoverageCounts& into, const CoverageCounts& other) {
  for (const auto& [id, n] : other.hits) into.hits[id] += n;
}

}  // namespace glc
