#include "harness/coverage/coverage_items.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "harness/coverage/boundaries.h"

namespace glc {
namespace {

const Field& field_of(const Spec& object, const std::string& name) {
  for (const Field& f : object.fields)
    if (f.name == name) return f;
  throw std::logic_error("the case key table has no key '" + name + "'");
}

}  // namespace

std::string documented_default(const Spec& s) {
  const std::size_t at = s.doc.find("default ");
  if (at == std::string::npos) return "";
  std::string word;
  for (std::size_t i = at + 8;
       i < s.doc.size() && (std::isalnum(static_cast<unsigned char>(s.doc[i])) || s.doc[i] == '_');
       ++i)
    word += s.doc[i];
  return word;
}

namespace {

void add(std::vector<CoverageItem>& items, std::string id, std::string group, std::string label,
         std::string spec) {
  items.push_back({std::move(id), std::move(group), std::move(label), std::move(spec)});
}

// Keys of a light that are not glLight parameters.
bool is_light_pname(const std::string& key) {
  return key != "index" && key != "space";
}

void light_items(const Spec& light, std::vector<CoverageItem>& items) {
  const Range& index = field_of(light, "index").spec.range;
  const int first = static_cast<int>(index.min.value_or(0));
  const int last = static_cast<int>(index.max.value_or(0));
  for (const Field& pname : light.fields) {
    if (!is_light_pname(pname.name)) continue;
    for (int i = first; i <= last; ++i)
      add(items, "light." + std::to_string(i) + "." + pname.name, "glLight",
          "GL_LIGHT" + std::to_string(i) + " " + pname.name, "2.14.1 table 2.10");
  }
}

void material_items(const Spec& material, std::vector<CoverageItem>& items) {
  for (const Field& face : material.fields) {
    if (face.spec.kind != Kind::object) continue;  // front, back: the per-face forms
    for (const Field& pname : face.spec.fields)
      add(items, "material." + face.name + "." + pname.name, "glMaterial",
          face.name + " " + pname.name, "2.14.1 table 2.9");
    // GL_AMBIENT_AND_DIFFUSE sets both to one value (2.14.2); the state it leaves is counted.
    add(items, "material." + face.name + ".ambient_and_diffuse", "glMaterial",
        face.name + " ambient_and_diffuse (ambient = diffuse, both set)", "2.14.2");
  }
}

// A choice's values as rows ID_PREFIX.value, the documented default left out when
// `skip_default` (a default value is never exercised).
void choice_items(const Spec& choice, const std::string& id_prefix, const std::string& group,
                  const std::string& spec, bool skip_default, std::vector<CoverageItem>& items) {
  const std::string gl_default = skip_default ? documented_default(choice) : "";
  for (const std::string& v : choice.values)
    if (v != gl_default) add(items, id_prefix + "." + v, group, v, spec);
}

// Every branch of every one-of form (projection, view, transform step, mesh) outside `expect`,
// and every value of a choice inside one, as "PATH.BRANCH" and "PATH=VALUE".
void syntax_items(const Spec& s, const std::string& path, bool inside_one_of,
                  std::vector<CoverageItem>& items) {
  const auto child = [&](const std::string& name) {
    return path.empty() ? name : path + "." + name;
  };
  switch (s.kind) {
    case Kind::object:
      for (const Field& f : s.fields) {
        if (path.empty() && f.name == "expect") continue;
        const bool branch = std::find(s.exactly_one_of.begin(), s.exactly_one_of.end(), f.name) !=
                            s.exactly_one_of.end();
        if (branch) add(items, child(f.name), "syntax", child(f.name), "");
        syntax_items(f.spec, child(f.name), inside_one_of || branch, items);
      }
      break;
    case Kind::list:
      syntax_items(s.element.at(0), path + "[]", inside_one_of, items);
      break;
    case Kind::shape:
      for (const Spec& form : s.element) syntax_items(form, path, inside_one_of, items);
      break;
    case Kind::enumeration:
      if (inside_one_of)
        for (const std::string& v : s.values)
          add(items, path + "=" + v, "syntax", path + "=" + v, "");
      break;
    default:
      break;
  }
}

}  // namespace

std::vector<CoverageItem> coverage_items_of(const Spec& spec) {
  std::vector<CoverageItem> items;
  const Spec& light = field_of(spec, "lights").spec.element.at(0);
  light_items(light, items);
  material_items(field_of(spec, "material").spec, items);
  for (const Field& pname : field_of(spec, "light_model").spec.fields)
    add(items, "light_model." + pname.name, "glLightModel", pname.name, "2.14.1 table 2.11");
  const Spec& color_material = field_of(spec, "color_material").spec;
  for (const std::string& face : field_of(color_material, "face").spec.values)
    for (const std::string& mode : field_of(color_material, "mode").spec.values)
      add(items, "color_material." + face + "." + mode, "glColorMaterial",
          "face " + face + ", mode " + mode, "2.14.3");
  choice_items(field_of(spec, "enable").spec.element.at(0), "enable", "glEnable", "2.14.1", false,
               items);
  const Range& index = field_of(light, "index").spec.range;
  for (int i = static_cast<int>(index.min.value_or(0)); i <= index.max.value_or(0); ++i)
    add(items, "enable.light" + std::to_string(i), "glEnable", "light" + std::to_string(i),
        "2.14.1");
  choice_items(field_of(spec, "shade_model").spec, "shade_model", "glShadeModel", "2.14.7", true,
               items);
  choice_items(field_of(spec, "front_face").spec, "front_face", "glFrontFace", "2.14.1", true,
               items);
  // Every cull face counts (with culling on), the default included.
  choice_items(field_of(spec, "cull_face").spec, "cull_face", "glCullFace", "3.5.1", false, items);
  choice_items(field_of(spec, "specular_model").spec, "specular_model", "specular_model", "2.14.1",
               false, items);
  const Spec& draw = field_of(spec, "draws").spec.element.at(0);
  choice_items(field_of(draw, "primitive").spec, "primitive", "glBegin", "2.6.1", false, items);
  syntax_items(spec, "", false, items);
  for (const CoverageItem& b : boundary_items()) items.push_back(b);
  return items;
}

const std::vector<CoverageItem>& coverage_items() {
  static const std::vector<CoverageItem> items = coverage_items_of(case_spec());
  return items;
}

}  // namespace glc
