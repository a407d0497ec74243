#include "harness/explore/generator.h"

#include <array>
#include <cmath>
#include <set>

#include "harness/explore/rng.h"

namespace glc {
namespace {

using Vec3 = std::array<double, 3>;

constexpr std::array<const char*, 10> kLightPnames = {"ambient",
                                                      "diffuse",
                                                      "specular",
                                                      "position",
                                                      "spot_direction",
                                                      "spot_exponent",
                                                      "spot_cutoff",
                                                      "constant_attenuation",
                                                      "linear_attenuation",
                                                      "quadratic_attenuation"};
constexpr std::array<const char*, 5> kMaterialPnames = {"ambient", "diffuse", "specular",
                                                        "emission", "shininess"};
constexpr std::array<const char*, 5> kColorMaterialModes = {"emission", "ambient", "diffuse",
                                                            "specular", "ambient_and_diffuse"};
constexpr std::array<const char*, 3> kFaces = {"front", "back", "front_and_back"};
constexpr std::array<const char*, 6> kPrimitives = {"triangles", "triangle_strip", "triangle_fan",
                                                    "quads",     "quad_strip",     "polygon"};
constexpr std::array<const char*, 6> kEnables = {"lighting",       "depth_test", "normalize",
                                                 "rescale_normal", "cull_face",  "color_material"};
constexpr std::array<const char*, 17> kBoundaries = {"spot_cutoff=0",
                                                     "spot_cutoff=90",
                                                     "spot_cutoff=180",
                                                     "spot_exponent=0",
                                                     "spot_exponent=128",
                                                     "shininess=0",
                                                     "shininess=128",
                                                     "vertex on the spot axis",
                                                     "n.VP=0",
                                                     "default light position",
                                                     "light at a vertex",
                                                     "directional light",
                                                     "positional light w=1",
                                                     "positional light w!=1",
                                                     "huge scale",
                                                     "tiny scale",
                                                     "non-uniform scale"};

std::vector<std::string> build_coverage_items() {
  std::vector<std::string> out;
  for (int i = 0; i < 8; ++i)
    for (const char* p : kLightPnames)
      out.push_back("glLight light " + std::to_string(i) + " " + p);
  for (const char* face : {"front", "back"})
    for (const char* p : kMaterialPnames)
      out.push_back(std::string("glMaterial ") + face + " " + p);
  for (const char* p : {"ambient", "local_viewer", "two_side", "color_control"})
    out.push_back(std::string("glLightModel ") + p);
  for (const char* mode : kColorMaterialModes)
    for (const char* face : kFaces)
      out.push_back(std::string("color_material ") + mode + " " + face);
  for (const char* e : kEnables) out.push_back(std::string("enable ") + e);
  out.push_back("shade_model flat");
  out.push_back("front_face cw");
  for (const char* face : kFaces) out.push_back(std::string("cull_face ") + face);
  for (const char* p : kPrimitives) out.push_back(std::string("primitive ") + p);
  for (const char* m : {"sphere", "cube", "torus", "grid"}) out.push_back(std::string("mesh ") + m);
  for (const char* p : {"identity", "perspective", "ortho", "frustum"})
    out.push_back(std::string("projection ") + p);
  for (const char* b : kBoundaries) out.push_back(std::string("boundary ") + b);
  return out;
}

// The double nearest to a multiple of `step` (a power of ten, or 0.5): 0.47, not
// 0.47000000000000003 as round(x / 0.01) * 0.01 gives.
double round_to(double value, double step) {
  const double per_unit = std::round(1 / step);
  const double r =
      per_unit >= 1 ? std::round(value * per_unit) / per_unit : std::round(value / step) * step;
  return r == 0 ? 0 : r;
}

Vec3 normalized(Vec3 v) {
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / len, v[1] / len, v[2] / len};
}

CaseNode vec(const std::vector<double>& values) {
  return CaseNode::numbers(values);
}

// A vertex-list draw's object-space positions, kept for boundary relations (a light at a
// vertex, a spot axis through one) when its modelview is the view alone.
struct PlainDraw {
  std::vector<Vec3> positions{};
  bool untransformed = false;
};

class SceneBuilder {
 public:
  explicit SceneBuilder(std::uint64_t seed) : rng_(seed) {}

  GeneratedScene build() {
    CaseNode& doc = out_.doc = CaseNode::mapping();
    doc.set("description", CaseNode::string("generated by glconform explore"));
    const int sizes[] = {32, 40, 48, 64};
    const int w = sizes[rng_.below(4)];
    const int h = rng_.chance(0.7) ? w : sizes[rng_.below(4)];
    doc.set("size", vec({double(w), double(h)}));
    if (rng_.chance(0.15)) doc.set("clear", color(false));
    projection(doc);
    // The draws come first so lights may be aimed at their vertices; the keys are written in
    // the format's usual order below.
    CaseNode draws = CaseNode::sequence();
    const int n_draws = rng_.between(1, 3);
    for (int i = 0; i < n_draws; ++i) draws.push(draw());
    state(doc, true);
    drop_unlit_lights(doc, draws);
    doc.set("draws", std::move(draws));
    reorder(doc);
    out_.coverage.assign(covered_.begin(), covered_.end());
    return std::move(out_);
  }

 private:
  void cover(const std::string& item) { covered_.insert(item); }

  static bool enables_lighting(const CaseNode& at) {
    const CaseNode* e = at.find("enable");
    if (!e) return false;
    for (const CaseNode& item : e->items)
      if (item.text == "lighting") return true;
    return false;
  }

  // Lights where no draw lights anything are ignored by GL, and the loader warns: a scene
  // without lighting lists none.
  void drop_unlit_lights(CaseNode& doc, CaseNode& draws) {
    bool lit = false;
    for (const CaseNode& d : draws.items)
      lit = lit || (d.find("enable") ? enables_lighting(d) : enables_lighting(doc));
    if (lit) return;
    doc.erase("lights");
    for (CaseNode& d : draws.items) d.erase("lights");
    std::erase_if(covered_, [](const std::string& item) { return item.starts_with("glLight "); });
  }

  double unit_round(double low, double high, double step) {
    return round_to(rng_.uniform(low, high), step);
  }

  CaseNode color(bool allow_wild) {
    std::vector<double> c(4);
    const double r = rng_.unit();
    for (int i = 0; i < 3; ++i) {
      if (r < 0.7 || !allow_wild)
        c[i] = unit_round(0, 1, 0.01);
      else if (r < 0.85)
        c[i] = rng_.chance(0.5) ? 0 : 1;
      else
        c[i] = unit_round(-0.5, 2, 0.01);
    }
    c[3] = rng_.chance(0.8) ? 1 : unit_round(0, 1, 0.01);
    return vec(c);
  }

  Vec3 direction() {
    Vec3 d{};
    do {
      d = {rng_.uniform(-1, 1), rng_.uniform(-1, 1), rng_.uniform(-1, 1)};
    } while (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < 0.05);
    return {round_to(d[0], 0.001), round_to(d[1], 0.001), round_to(d[2], 0.001)};
  }

  void projection(CaseNode& doc) {
    const double r = rng_.unit();
    CaseNode p = CaseNode::mapping();
    bool needs_eye_distance = true;
    if (r < 0.2) {
      cover("projection identity");
      needs_eye_distance = false;
    } else if (r < 0.55) {
      cover("projection perspective");
      CaseNode m = CaseNode::mapping(true);
      m.set("fovy", CaseNode::number(unit_round(30, 70, 1)));
      m.set("near", CaseNode::number(unit_round(0.5, 2, 0.1)));
      m.set("far", CaseNode::number(unit_round(8, 50, 1)));
      p.set("perspective", std::move(m));
    } else if (r < 0.8) {
      cover("projection ortho");
      const double half = unit_round(1, 2.5, 0.1);
      CaseNode m = CaseNode::mapping(true);
      m.set("left", CaseNode::number(-half));
      m.set("right", CaseNode::number(half * (rng_.chance(0.8) ? 1 : 1.5)));
      m.set("bottom", CaseNode::number(-half));
      m.set("top", CaseNode::number(half));
      m.set("near", CaseNode::number(unit_round(-2, 1, 0.5)));
      m.set("far", CaseNode::number(unit_round(8, 30, 1)));
      p.set("ortho", std::move(m));
    } else {
      cover("projection frustum");
      const double near = unit_round(1, 2, 0.1);
      const double half = round_to(near * rng_.uniform(0.3, 0.6), 0.01);
      CaseNode m = CaseNode::mapping(true);
      m.set("left", CaseNode::number(-half));
      m.set("right", CaseNode::number(half));
      m.set("bottom", CaseNode::number(-half * (rng_.chance(0.8) ? 1 : 0.7)));
      m.set("top", CaseNode::number(half));
      m.set("near", CaseNode::number(near));
      m.set("far", CaseNode::number(unit_round(10, 40, 1)));
      p.set("frustum", std::move(m));
    }
    if (!p.entries.empty()) doc.set("projection", std::move(p));
    // The view: a look-at from a distance when the projection needs one, else none (eye space
    // is object space, which keeps boundary relations exact) or a small rotation.
    if (needs_eye_distance) {
      const double dist = unit_round(3.5, 6, 0.5);
      Vec3 eye = {unit_round(-1.5, 1.5, 0.5), unit_round(-1.5, 1.5, 0.5), dist};
      if (rng_.chance(0.35)) eye = {0, 0, dist};
      CaseNode la = CaseNode::mapping(true);
      la.set("eye", vec({eye[0], eye[1], eye[2]}));
      la.set("center", vec({0, 0, 0}));
      CaseNode view = CaseNode::mapping();
      view.set("look_at", std::move(la));
      doc.set("view", std::move(view));
    } else if (rng_.chance(0.3)) {
      CaseNode steps = CaseNode::sequence();
      CaseNode step = CaseNode::mapping();
      CaseNode rot = CaseNode::mapping(true);
      rot.set("angle", CaseNode::number(unit_round(-40, 40, 1)));
      const Vec3 axis = direction();
      rot.set("axis", vec({axis[0], axis[1], axis[2]}));
      step.set("rotate", std::move(rot));
      steps.push(std::move(step));
      doc.set("view", std::move(steps));
    }
    view_is_identity_ = !doc.find("view");
  }

  // A transform list; sets `untransformed` when it is empty.
  CaseNode transform(bool& untransformed, double& extent) {
    CaseNode steps = CaseNode::sequence();
    extent = 1;
    untransformed = rng_.chance(0.35);
    if (untransformed) return steps;
    if (rng_.chance(0.5)) {
      CaseNode s = CaseNode::mapping();
      s.set("translate", vec({unit_round(-0.4, 0.4, 0.05), unit_round(-0.4, 0.4, 0.05),
                              unit_round(-0.4, 0.4, 0.05)}));
      steps.push(std::move(s));
    }
    if (rng_.chance(0.7)) {
      CaseNode s = CaseNode::mapping();
      CaseNode rot = CaseNode::mapping(true);
      rot.set("angle", CaseNode::number(rng_.chance(0.15) ? 180 : unit_round(-180, 180, 1)));
      const Vec3 axis = direction();
      rot.set("axis", vec({axis[0], axis[1], axis[2]}));
      s.set("rotate", std::move(rot));
      steps.push(std::move(s));
    }
    if (rng_.chance(0.5)) {
      CaseNode s = CaseNode::mapping();
      const double r = rng_.unit();
      if (r < 0.15) {
        // Huge or tiny: the vertices are scaled the other way, so the object keeps its size
        // and only the normal matrix (and what GL_NORMALIZE / GL_RESCALE_NORMAL do) changes.
        const bool huge = rng_.chance(0.5);
        cover(huge ? "boundary huge scale" : "boundary tiny scale");
        const double k = huge ? 1000 : 0.001;
        s.set("scale", vec({k, k, k}));
        extent = 1 / k;
      } else if (r < 0.6) {
        cover("boundary non-uniform scale");
        s.set("scale", vec({unit_round(0.3, 1.5, 0.05), unit_round(0.3, 1.5, 0.05),
                            unit_round(0.3, 1.5, 0.05)}));
      } else {
        const double k = unit_round(0.5, 1.2, 0.05);
        s.set("scale", vec({k, k, k}));
      }
      steps.push(std::move(s));
    }
    untransformed = steps.items.empty();
    return steps;
  }

  CaseNode mesh() {
    CaseNode m = CaseNode::mapping();
    CaseNode p = CaseNode::mapping(true);
    switch (rng_.below(4)) {
      case 0:
        cover("mesh sphere");
        p.set("radius", CaseNode::number(unit_round(0.5, 1, 0.1)));
        p.set("slices", CaseNode::integer(rng_.between(3, 12)));
        p.set("stacks", CaseNode::integer(rng_.between(2, 8)));
        if (rng_.chance(0.3)) p.set("primitive", CaseNode::word("triangles"));
        cover(p.find("primitive") ? "primitive triangles" : "primitive triangle_strip");
        m.set("sphere", std::move(p));
        break;
      case 1:
        cover("mesh cube");
        p.set("size", CaseNode::number(unit_round(0.8, 1.6, 0.1)));
        if (rng_.chance(0.3)) p.set("primitive", CaseNode::word("triangles"));
        cover(p.find("primitive") ? "primitive triangles" : "primitive quads");
        m.set("cube", std::move(p));
        break;
      case 2:
        cover("mesh torus");
        p.set("major_radius", CaseNode::number(unit_round(0.5, 0.8, 0.1)));
        p.set("minor_radius", CaseNode::number(unit_round(0.15, 0.3, 0.05)));
        p.set("sides", CaseNode::integer(rng_.between(3, 8)));
        p.set("rings", CaseNode::integer(rng_.between(3, 12)));
        if (rng_.chance(0.3)) p.set("primitive", CaseNode::word("triangles"));
        cover(p.find("primitive") ? "primitive triangles" : "primitive quad_strip");
        m.set("torus", std::move(p));
        break;
      default:
        cover("mesh grid");
        p.set("n", CaseNode::integer(rng_.chance(0.3) ? 16 : rng_.between(1, 8)));
        p.set("size", CaseNode::number(unit_round(1, 2, 0.1)));
        if (rng_.chance(0.3)) p.set("primitive", CaseNode::word("quads"));
        cover(p.find("primitive") ? "primitive quads" : "primitive triangles");
        m.set("grid", std::move(p));
        break;
    }
    return m;
  }

  int vertex_count(const std::string& primitive) {
    if (primitive == "triangles") return 3 * rng_.between(1, 3);
    if (primitive == "quads") return 4 * rng_.between(1, 2);
    if (primitive == "quad_strip") return 2 * rng_.between(2, 4);
    return rng_.between(3, 7);
  }

  Vec3 normal_for(const Vec3& position) {
    const double r = rng_.unit();
    if (r < 0.3) return {0, 0, 1};
    if (r < 0.6) {
      const Vec3 n = normalized({position[0], position[1], position[2] + 1});
      return {round_to(n[0], 0.001), round_to(n[1], 0.001), round_to(n[2], 0.001)};
    }
    if (r < 0.75) {  // not unit length: what GL_NORMALIZE and GL_RESCALE_NORMAL are for
      const Vec3 d = direction();
      const double k = unit_round(0.2, 3, 0.1);
      return {round_to(d[0] * k, 0.001), round_to(d[1] * k, 0.001), round_to(d[2] * k, 0.001)};
    }
    return direction();
  }

  CaseNode vertices_draw(CaseNode& d, double extent) {
    const std::string primitive = kPrimitives[rng_.below(kPrimitives.size())];
    cover("primitive " + primitive);
    d.set("primitive", CaseNode::word(primitive));
    const int n = vertex_count(primitive);
    // Points on a circle in order, so strips, fans and polygons are mostly well formed, with a
    // random z; sometimes fully random points.
    // Quads, quad strips and polygons are convex (spec 2.6.1 guarantees nothing else); the
    // others may take random points.
    const bool convex_only =
        primitive == "quads" || primitive == "quad_strip" || primitive == "polygon";
    const bool ordered = convex_only || rng_.chance(0.75);
    const double radius = rng_.uniform(0.5, 0.95);
    const double phase = rng_.uniform(0, 6.283185307179586);
    const bool per_vertex_color = rng_.chance(0.5);
    const bool per_vertex_normal = rng_.chance(0.8);
    CaseNode list = CaseNode::sequence();
    PlainDraw plain;
    for (int i = 0; i < n; ++i) {
      Vec3 p{};
      if (ordered) {
        // Around a circle, four points a quad; a strip alternates sides of a band, so its
        // cells are convex and do not fold over.
        const int corners = primitive == "quads" ? 4 : n;
        const double a = phase + 6.283185307179586 * (i % corners) / corners +
                         (primitive == "quads" ? 0.3 * (i / 4) : 0);
        const double r = primitive == "quads" ? radius * (1 - 0.3 * (i / 4)) : radius;
        p = {r * std::cos(a), r * std::sin(a), rng_.uniform(-0.3, 0.3)};
        if (primitive == "triangle_strip" || primitive == "quad_strip") {
          const double x = -radius + 2 * radius * (i / 2) / std::max(1, (n - 1) / 2);
          p = {x, i % 2 ? -radius * 0.8 : radius * 0.8, rng_.uniform(-0.2, 0.2)};
        }
      } else {
        p = {rng_.uniform(-0.9, 0.9), rng_.uniform(-0.9, 0.9), rng_.uniform(-0.5, 0.5)};
      }
      p = {round_to(p[0], 0.01), round_to(p[1], 0.01), round_to(p[2], 0.01)};
      if (rng_.chance(0.08) && i == 0) p = {0, 0, 0};
      CaseNode v = CaseNode::mapping(true);
      const std::vector<double> pos = {p[0] * extent, p[1] * extent, p[2] * extent};
      if (rng_.chance(0.05)) {  // w != 1: the same point in homogeneous form
        const double w = rng_.chance(0.5) ? 2 : 0.5;
        v.set("position", vec({pos[0] * w, pos[1] * w, pos[2] * w, w}));
      } else {
        v.set("position", vec(pos));
      }
      if (per_vertex_normal || i == 0) {
        const Vec3 nn = normal_for(p);
        v.set("normal", vec({nn[0], nn[1], nn[2]}));
      }
      if (per_vertex_color || (i == 0 && rng_.chance(0.5))) v.set("color", color(true));
      list.push(std::move(v));
      plain.positions.push_back(p);
    }
    d.set("vertices", std::move(list));
    plain.untransformed = true;
    return d;
  }

  CaseNode draw() {
    CaseNode d = CaseNode::mapping();
    bool untransformed = false;
    double extent = 1;
    CaseNode steps = transform(untransformed, extent);
    const bool use_mesh = rng_.chance(0.45) && extent == 1;
    if (use_mesh) {
      d.set("mesh", mesh());
      if (rng_.chance(0.5)) d.set("color", color(true));
    } else {
      vertices_draw(d, extent);
      if (untransformed && view_is_identity_) {
        PlainDraw plain;
        for (const CaseNode& v : d.find("vertices")->items) {
          const CaseNode& p = *v.find("position");
          if (p.items.size() == 4) continue;
          plain.positions.push_back(
              {std::stod(p.items[0].text), std::stod(p.items[1].text), std::stod(p.items[2].text)});
        }
        plain.untransformed = true;
        if (!plain.positions.empty()) plain_draws_.push_back(plain);
        if (rng_.chance(0.3)) {
          // A normal in the xy plane: n . VP = 0 for a light along z (the default direction).
          const double a = unit_round(0, 6.28, 0.01);
          d.find("vertices")
              ->items.front()
              .set("normal", vec({round_to(std::cos(a), 0.001), round_to(std::sin(a), 0.001), 0}));
          has_xy_normal_ = true;
        }
      }
    }
    if (!steps.items.empty()) d.set("transform", std::move(steps));
    if (rng_.chance(0.15)) state(d, false);
    return d;
  }

  // The state keys, at the top level (top = true) or as a draw's overrides.
  void state(CaseNode& at, bool top) {
    const double p = top ? 1.0 : 0.35;  // a draw overrides few keys
    if (top || rng_.chance(0.3)) light_model(at, p);
    if (top || rng_.chance(0.2)) lights(at);
    if (top || rng_.chance(0.4)) material(at, p);
    enables(at, top);
    if (rng_.chance(0.3 * p)) {
      at.set("shade_model", CaseNode::word("flat"));
      cover("shade_model flat");
    } else if (!top && rng_.chance(0.1)) {
      at.set("shade_model", CaseNode::word("smooth"));
    }
    if (rng_.chance(0.25 * p)) {
      at.set("front_face", CaseNode::word("cw"));
      cover("front_face cw");
    }
    if (rng_.chance(0.3 * p)) {
      const char* face = kFaces[rng_.below(3)];
      at.set("cull_face", CaseNode::word(face));
      cull_face_ = face;
    }
    if (rng_.chance(0.6 * p)) {
      CaseNode cm = CaseNode::mapping(true);
      const char* face = kFaces[rng_.below(3)];
      const char* mode = kColorMaterialModes[rng_.below(5)];
      if (rng_.chance(0.85)) cm.set("face", CaseNode::word(face));
      if (rng_.chance(0.85)) cm.set("mode", CaseNode::word(mode));
      at.set("color_material", std::move(cm));
      cm_face_ = face;
      cm_mode_ = mode;
    }
  }

  void light_model(CaseNode& at, double p) {
    CaseNode lm = CaseNode::mapping(true);
    if (rng_.chance(0.5 * p)) {
      lm.set("ambient", color(true));
      cover("glLightModel ambient");
    }
    if (rng_.chance(0.3 * p)) {
      lm.set("local_viewer", CaseNode::boolean(rng_.chance(0.85)));
      cover("glLightModel local_viewer");
    }
    if (rng_.chance(0.4 * p)) {
      lm.set("two_side", CaseNode::boolean(rng_.chance(0.9)));
      cover("glLightModel two_side");
    }
    if (rng_.chance(0.3 * p)) {
      lm.set("color_control",
             CaseNode::word(rng_.chance(0.85) ? "separate_specular_color" : "single_color"));
      cover("glLightModel color_control");
    }
    if (!lm.entries.empty()) at.set("light_model", std::move(lm));
  }

  void lights(CaseNode& at) {
    const double r = rng_.unit();
    const int count = r < 0.08 ? 0 : r < 0.4 ? 1 : r < 0.7 ? 2 : r < 0.9 ? 3 : rng_.between(4, 8);
    std::vector<int> indices = {0, 1, 2, 3, 4, 5, 6, 7};
    for (int i = 7; i > 0; --i) std::swap(indices[i], indices[rng_.below(i + 1)]);
    CaseNode list = CaseNode::sequence();
    for (int i = 0; i < count; ++i) list.push(light(indices[i]));
    at.set("lights", std::move(list));
  }

  void light_set(CaseNode& l, int index, const char* pname, CaseNode value) {
    cover("glLight light " + std::to_string(index) + " " + pname);
    l.set(pname, std::move(value));
  }

  CaseNode light(int index) {
    CaseNode l = CaseNode::mapping();
    l.set("index", CaseNode::integer(index));
    const auto want = [&](double p) { return rng_.chance(p); };
    if (want(0.4)) light_set(l, index, "ambient", color(true));
    if (index != 0 || want(0.6)) light_set(l, index, "diffuse", color(true));
    if (want(0.5)) light_set(l, index, "specular", color(true));
    // Where the light is: directional, positional (w = 1 or not), at a vertex, above a vertex
    // on an axis-aligned spot axis, or the default (0, 0, 1, 0).
    const double r = rng_.unit();
    bool spot_aimed = false;
    Vec3 light_dir{0, 0, 1};
    if (r < 0.1) {
      cover("boundary default light position");
      cover("boundary directional light");
      if (has_xy_normal_) cover("boundary n.VP=0");
    } else if (r < 0.4) {
      cover("boundary directional light");
      light_dir = direction();
      if (has_xy_normal_ && rng_.chance(0.4)) {
        light_dir = {0, 0, rng_.chance(0.5) ? 1.0 : 3.0};
        cover("boundary n.VP=0");
      }
      light_set(l, index, "position", vec({light_dir[0], light_dir[1], light_dir[2], 0}));
    } else if (r < 0.55 && !plain_draws_.empty()) {
      const PlainDraw& d = plain_draws_[rng_.below(plain_draws_.size())];
      const Vec3& v = d.positions[rng_.below(d.positions.size())];
      if (rng_.chance(0.4)) {
        cover("boundary light at a vertex");
        light_set(l, index, "position", vec({v[0], v[1], v[2], 1}));
      } else {
        // Straight along an axis from a vertex, the spot axis through it: n . VP and
        // PV . s are exact in any precision.
        cover("boundary vertex on the spot axis");
        const int axis = static_cast<int>(rng_.below(3));
        const double dist = rng_.chance(0.5) ? 1 : 2;
        const double sign = axis == 2 ? 1 : (rng_.chance(0.5) ? 1 : -1);
        std::vector<double> pos = {v[0], v[1], v[2], 1};
        std::vector<double> dir = {0, 0, 0};
        pos[axis] += sign * dist;
        dir[axis] = -sign * (rng_.chance(0.5) ? 1 : 2);
        light_set(l, index, "position", vec(pos));
        light_set(l, index, "spot_direction", vec(dir));
        spot_aimed = true;
      }
      cover("boundary positional light w=1");
    } else if (r < 0.65) {
      // Above the centre: with a grid of even n a vertex lies exactly on this spot axis.
      cover("boundary positional light w=1");
      light_set(l, index, "position", vec({0, 0, unit_round(0.5, 3, 0.5), 1}));
      if (rng_.chance(0.6)) {
        cover("boundary vertex on the spot axis");
        light_set(l, index, "spot_direction", vec({0, 0, -1}));
        spot_aimed = true;
      }
    } else {
      const Vec3 d = direction();
      const double dist = unit_round(1, 4, 0.1);
      double w = 1;
      if (rng_.chance(0.2)) {
        cover("boundary positional light w!=1");
        w = rng_.chance(0.5) ? 2 : 0.5;
      } else {
        cover("boundary positional light w=1");
      }
      light_set(l, index, "position",
                vec({round_to(d[0] * dist * w, 0.001), round_to(d[1] * dist * w, 0.001),
                     round_to(d[2] * dist * w + (w == 1 ? 1 : 0), 0.001), w}));
    }
    if (!spot_aimed && want(0.3)) {
      const Vec3 d = direction();
      light_set(l, index, "spot_direction", vec({d[0], d[1], d[2]}));
    }
    if (want(spot_aimed ? 0.9 : 0.4)) {
      const double b = rng_.unit();
      double cutoff = unit_round(0, 90, 0.5);
      if (b < 0.35) {
        const double values[] = {0, 90, 180};
        cutoff = values[rng_.below(3)];
        cover("boundary spot_cutoff=" + format_case_number(cutoff));
      }
      light_set(l, index, "spot_cutoff", CaseNode::number(cutoff));
    }
    if (want(0.3)) {
      double e = unit_round(0, 128, 0.5);
      if (rng_.chance(0.4)) {
        e = rng_.chance(0.5) ? 0 : 128;
        cover("boundary spot_exponent=" + format_case_number(e));
      }
      light_set(l, index, "spot_exponent", CaseNode::number(e));
    }
    const bool linear = want(0.25), quadratic = want(0.2);
    if (want(0.3) || !(linear || quadratic))
      if (want(0.5))
        light_set(l, index, "constant_attenuation", CaseNode::number(unit_round(0.2, 2, 0.05)));
    if (linear) light_set(l, index, "linear_attenuation", CaseNode::number(unit_round(0, 1, 0.05)));
    if (quadratic)
      light_set(l, index, "quadratic_attenuation", CaseNode::number(unit_round(0, 1, 0.05)));
    if (want(0.25)) l.set("space", CaseNode::word(rng_.chance(0.7) ? "eye" : "view"));
    (void)light_dir;
    return l;
  }

  void material_face(CaseNode& m, const char* face, double p) {
    for (const char* pname : kMaterialPnames) {
      if (!rng_.chance(0.45 * p)) continue;
      if (std::string(face) == "both") {
        cover(std::string("glMaterial front ") + pname);
        cover(std::string("glMaterial back ") + pname);
      } else {
        cover(std::string("glMaterial ") + face + " " + pname);
      }
      if (std::string(pname) == "shininess") {
        double s = unit_round(0, 128, 0.5);
        if (rng_.chance(0.35)) {
          s = rng_.chance(0.5) ? 0 : 128;
          cover("boundary shininess=" + format_case_number(s));
        }
        m.set(pname, CaseNode::number(s));
      } else {
        m.set(pname, color(true));
      }
    }
  }

  void material(CaseNode& at, double p) {
    CaseNode m = CaseNode::mapping();
    material_face(m, "both", p);
    for (const char* face : {"front", "back"}) {
      if (!rng_.chance(0.35 * p)) continue;
      CaseNode f = CaseNode::mapping(true);
      material_face(f, face, 1);
      if (!f.entries.empty()) m.set(face, std::move(f));
    }
    if (!m.entries.empty()) at.set("material", std::move(m));
  }

  void enables(CaseNode& at, bool top) {
    if (!top && !rng_.chance(0.3)) return;
    CaseNode list = CaseNode::sequence(true);
    const double probability[] = {0.92, 0.5, 0.3, 0.2, 0.3, 0.45};
    for (std::size_t i = 0; i < kEnables.size(); ++i)
      if (rng_.chance(probability[i])) {
        list.push(CaseNode::word(kEnables[i]));
        cover(std::string("enable ") + kEnables[i]);
        if (std::string(kEnables[i]) == "color_material") cm_enabled_ = true;
        if (std::string(kEnables[i]) == "cull_face") cull_enabled_ = true;
      }
    at.set("enable", std::move(list));
  }

  // The format's usual key order, and the coverage that depends on several keys.
  void reorder(CaseNode& doc) {
    static const char* const kOrder[] = {
        "description", "size",      "clear",          "projection", "view",
        "light_model", "lights",    "material",       "enable",     "shade_model",
        "front_face",  "cull_face", "color_material", "draws"};
    CaseNode sorted = CaseNode::mapping();
    for (const char* key : kOrder)
      if (CaseNode* v = doc.find(key)) sorted.set(key, std::move(*v));
    doc = std::move(sorted);
    if (cm_enabled_) cover(std::string("color_material ") + cm_mode_ + " " + cm_face_);
    if (cull_enabled_) cover(std::string("cull_face ") + cull_face_);
  }

  ExploreRng rng_;
  GeneratedScene out_;
  std::set<std::string> covered_;
  std::vector<PlainDraw> plain_draws_;
  bool view_is_identity_ = true;
  bool has_xy_normal_ = false;
  bool cm_enabled_ = false, cull_enabled_ = false;
  std::string cm_face_ = "front_and_back", cm_mode_ = "ambient_and_diffuse";
  std::string cull_face_ = "back";
};

}  // namespace

GeneratedScene generate_scene(std::uint64_t seed) {
  return SceneBuilder(seed).build();
}

const std::vector<std::string>& coverage_items() {
  static const std::vector<std::string> items = build_coverage_items();
  return items;
}

}  // namespace glc
