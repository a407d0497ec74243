#include "harness/explore/signature.h"

#include <set>
#include <string_view>

namespace glc {
namespace {

const std::set<std::string>& state_key_names() {
  static const std::set<std::string> names = {"light_model", "lights",         "material",
                                              "enable",      "shade_model",    "front_face",
                                              "cull_face",   "color_material", "specular_model"};
  return names;
}

bool boundary_value(const std::string& key, const std::string& text) {
  if (key == "spot_cutoff") return text == "0" || text == "90" || text == "180";
  if (key == "spot_exponent" || key == "shininess") return text == "0" || text == "128";
  return false;
}

bool word_value(const CaseNode& n) {
  return n.is_scalar() && !n.quoted && !n.text.empty() &&
         n.text.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string::npos;
}

void add_keys(const CaseNode& n, const std::string& prefix, std::set<std::string>& out) {
  if (n.is_mapping()) {
    for (const auto& [key, value] : n.entries) {
      if (key == "index") continue;
      const std::string path = prefix.empty() ? key : prefix + "." + key;
      if (value.is_scalar()) {
        if (word_value(value) || boundary_value(key, value.text))
          out.insert(path + "=" + value.text);
        else
          out.insert(path);
      } else if (value.is_sequence() && key == "enable") {
        for (const CaseNode& item : value.items) out.insert("enable=" + item.text);
      } else if (value.is_sequence() && key != "lights") {
        out.insert(path);
      } else {
        add_keys(value, path, out);
      }
    }
  } else if (n.is_sequence()) {
    for (const CaseNode& item : n.items) add_keys(item, prefix, out);
  }
}

void add_state(const CaseNode& mapping, std::set<std::string>& out) {
  for (const auto& [key, value] : mapping.entries) {
    if (!state_key_names().count(key)) continue;
    CaseNode one = CaseNode::mapping();
    one.set(key, value);
    add_keys(one, "", out);
  }
}

// What of a draw's geometry a disagreement can need besides the state: its primitive type
// (the minimizer drops the key when triangles do), homogeneous vertices (w != 1), and vertex
// colours that differ (per-vertex colour, as flat shading and colour material see it).
void add_geometry(const CaseNode& draw, std::set<std::string>& out) {
  if (const CaseNode* p = draw.find("primitive")) out.insert("primitive=" + p->text);
  const CaseNode* vertices = draw.find("vertices");
  if (!vertices) return;
  std::set<std::string> colors;
  for (const CaseNode& v : vertices->items) {
    if (const CaseNode* pos = v.find("position");
        pos && pos->items.size() == 4 && pos->items[3].text != "1")
      out.insert("vertices.w!=1");
    if (const CaseNode* c = v.find("color"))
      colors.insert(write_case_yaml([&] {
        CaseNode m = CaseNode::mapping();
        m.set("c", *c);
        return m;
      }()));
  }
  if (colors.size() > 1) out.insert("vertices.color");
}

}  // namespace

std::set<std::string> state_keys(const CaseNode& doc) {
  std::set<std::string> out;
  add_state(doc, out);
  if (const CaseNode* draws = doc.find("draws"))
    for (const CaseNode& d : draws->items)
      if (d.is_mapping()) {
        add_state(d, out);
        add_geometry(d, out);
      }
  return out;
}

Signature family_of(const Signature& signature) {
  Signature family = signature;
  std::string pair;
  for (std::size_t i = 0; i < signature.pair.size(); ++i) {
    if (signature.pair[i] != '@') {
      pair += signature.pair[i];
      continue;
    }
    while (i + 1 < signature.pair.size() && signature.pair[i + 1] != ' ') ++i;  // the path
  }
  // The reference modelling a path splits quads as the path does ("reference[quads v1-v3]",
  // harness/isolation/render_case.h): the same reference, so the same family.
  for (const std::string_view split :
       {", quads v0-v2", ", quads v1-v3", "[quads v0-v2]", "[quads v1-v3]"})
    for (std::size_t at = pair.find(split); at != std::string::npos; at = pair.find(split))
      pair.erase(at, split.size());
  family.pair = pair;
  return family;
}

std::string Signature::text() const {
  std::string out = pair + ", " + kind + ":";
  bool first = true;
  for (const std::string& k : keys) {
    out += (first ? " " : ", ") + k;
    first = false;
  }
  if (keys.empty()) out += " (no state key)";
  return out;
}

}  // namespace glc
