#include "harness/case/build_draws.h"

#include <functional>

#include "harness/case/build_state.h"
#include "harness/case/enum_names.h"
#include "harness/case/meshes.h"
#include "harness/case/reading.h"
#include "harness/case/transforms.h"
#include "harness/case/validate.h"
#include "harness/case/work_limits.h"

namespace glc {
namespace {

Primitive mesh_primitive(const YAML::Node& params, Primitive fallback) {
  const YAML::Node p = params["primitive"];
  return p ? primitive_names().at(p.Scalar()) : fallback;
}

int count_of(const YAML::Node& params, const char* key, int fallback) {
  return value_or(params, key, fallback, number_of);
}

// A mesh's parameters read once: its size, to check against the work limits before it is
// built, and how to build it.
struct MeshCall {
  MeshSize size;
  std::function<std::vector<MeshPart>()> build;
};

MeshCall mesh_call(const YAML::Node& mesh) {
  if (const YAML::Node s = mesh["sphere"]) {
    const double radius = value_or(s, "radius", 1.0, number_of);
    const int slices = count_of(s, "slices", 32), stacks = count_of(s, "stacks", 16);
    const Primitive p = mesh_primitive(s, Primitive::triangle_strip);
    return {sphere_mesh_size(slices, stacks, p),
            [=] { return sphere_mesh(radius, slices, stacks, p); }};
  }
  if (const YAML::Node c = mesh["cube"]) {
    const double size = value_or(c, "size", 2.0, number_of);
    const Primitive p = mesh_primitive(c, Primitive::quads);
    return {cube_mesh_size(p), [=] { return cube_mesh(size, p); }};
  }
  if (const YAML::Node t = mesh["torus"]) {
    const double major = value_or(t, "major_radius", 1.0, number_of);
    const double minor = value_or(t, "minor_radius", 0.3, number_of);
    const int sides = count_of(t, "sides", 16), rings = count_of(t, "rings", 32);
    const Primitive p = mesh_primitive(t, Primitive::quad_strip);
    return {torus_mesh_size(sides, rings, p),
            [=] { return torus_mesh(major, minor, sides, rings, p); }};
  }
  const YAML::Node g = mesh["grid"];
  const int n = count_of(g, "n", 16);
  const double size = value_or(g, "size", 2.0, number_of);
  const Primitive p = mesh_primitive(g, Primitive::triangles);
  return {grid_mesh_size(n, p), [=] { return grid_mesh(n, size, p); }};
}

// GL draws nothing from too few vertices and ignores leftovers (spec 2.6.1); a case that has
// either is probably mistaken, but GL accepts it, so the loader warns instead of failing.
struct VertexRule {
  int minimum;  // fewer draw nothing
  int group;    // vertices beyond a multiple of this (after the first minimum - group) are unused
};

VertexRule rule_for(Primitive p) {
  switch (p) {
    case Primitive::triangles:
      return {3, 3};
    case Primitive::quads:
      return {4, 4};
    case Primitive::quad_strip:
      return {4, 2};
    case Primitive::triangle_strip:
    case Primitive::triangle_fan:
    case Primitive::polygon:
      return {3, 1};
  }
  return {3, 1};
}

void warn_unused_vertices(const YAML::Node& vertices, Primitive p, const DrawContext& c) {
  const int n = static_cast<int>(vertices.size());
  const VertexRule rule = rule_for(p);
  const Location l = location_of(vertices);
  const std::string head = std::to_string(n) + " vertices for " + primitive_name(p);
  if (n < rule.minimum) {
    c.warnings.push_back(
        {c.file, l.line, l.column,
         head + " draw nothing (it needs at least " + std::to_string(rule.minimum) + ")"});
    return;
  }
  const int unused = (n - rule.minimum) % rule.group;
  if (unused == 0) return;
  c.warnings.push_back({c.file, l.line, l.column,
                        head + ": GL ignores the last " + std::to_string(unused) + " (" +
                            primitive_name(p) + " take " + std::to_string(rule.group) +
                            " at a time)"});
}

// glColor/glNormal before glVertex: values not given carry over from the previous vertex, from
// the draw's `color` and from GL's initial normal (0, 0, 1) (spec 2.7, table 6.5).
std::vector<Vertex> vertex_list(const YAML::Node& vertices, const Rgba& start_color) {
  std::vector<Vertex> out;
  Vertex current;
  current.color = start_color;
  for (const YAML::Node& v : vertices) {
    if (v["normal"]) current.normal = vec3_of(v["normal"]);
    if (v["color"]) current.color = vec4_of(v["color"]);
    current.position = vec4_of(v["position"]);
    out.push_back(current);
  }
  return out;
}

}  // namespace

void append_draws(const YAML::Node& node, const DrawContext& c, std::vector<Draw>& out) {
  Draw base;
  base.projection = c.projection;
  base.modelview = node["transform"] ? apply_transforms(c.view, node["transform"], c.file) : c.view;
  base.state = c.state;
  apply_state_keys(node, c.view, base.state, c.file);
  base.specular_model = c.specular_model;
  apply_specular_model(node, base.specular_model);
  const Rgba color = value_or(node, "color", Rgba{1, 1, 1, 1}, vec4_of);
  if (const YAML::Node vertices = node["vertices"]) {
    base.primitive = value_or(node, "primitive", Primitive::triangles,
                              [](const YAML::Node& p) { return primitive_names().at(p.Scalar()); });
    c.work.add(vertices.size(), triangle_count(base.primitive, vertices.size()), node);
    warn_unused_vertices(vertices, base.primitive, c);
    base.vertices = vertex_list(vertices, color);
    out.push_back(std::move(base));
    return;
  }
  if (node["primitive"])
    fail_at(c.file, node["primitive"],
            "primitive applies to a vertex list; a mesh takes it inside, e.g. "
            "mesh: {sphere: {primitive: triangles}}");
  const MeshCall mesh = mesh_call(node["mesh"]);
  c.work.add(mesh.size.vertices, mesh.size.triangles, node);
  for (MeshPart& part : mesh.build()) {
    Draw d = base;
    d.primitive = part.primitive;
    for (Vertex& v : part.vertices) v.color = color;
    d.vertices = std::move(part.vertices);
    out.push_back(std::move(d));
  }
}

}  // namespace glc
