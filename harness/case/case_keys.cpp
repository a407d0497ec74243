// The table of every key a case may contain (docs/case-format.md, plus the extensions documented in
// cases/README.md). Ranges GL itself enforces carry the GL error it raises (spec 2.14.1: glLight
// and glMaterial raise INVALID_VALUE for shininess, spot exponent or cutoff out of range and for
// negative attenuation; an unknown light name is INVALID_ENUM; glFrustum's near/far must be > 0).
#include "harness/case/key_spec.h"

#include <utility>

namespace glc {
namespace {

constexpr int kMaxMeshDivisions = 1024;  // keeps a mesh under a few million vertices
constexpr int kMaxFramebuffer = 8192;

Range between(double min, double max, std::string gl_error = "") {
  Range r;
  r.min = min;
  r.max = max;
  r.gl_error = std::move(gl_error);
  return r;
}
Range at_least(double min, std::string gl_error = "") {
  Range r;
  r.min = min;
  r.gl_error = std::move(gl_error);
  return r;
}
Range above(double min, std::string gl_error = "") {
  Range r = at_least(min, std::move(gl_error));
  r.exclusive_min = true;
  return r;
}
Range open_interval(double min, double max) {
  Range r = between(min, max);
  r.exclusive_min = r.exclusive_max = true;
  return r;
}
Range spot_cutoff_range() {
  Range r = between(0, 90, "GL_INVALID_VALUE");
  r.also = 180;
  return r;
}

Spec scalar(Kind kind, std::string doc, Range range = {}) {
  Spec s;
  s.kind = kind;
  s.doc = std::move(doc);
  s.range = std::move(range);
  return s;
}
Spec number(std::string doc, Range range = {}) {
  return scalar(Kind::number, std::move(doc), std::move(range));
}
Spec positive(std::string doc) {
  return number(std::move(doc), above(0));
}
Spec integer(std::string doc, Range range) {
  return scalar(Kind::integer, std::move(doc), std::move(range));
}
Spec flag(std::string doc) {
  return scalar(Kind::boolean, std::move(doc));
}
Spec text(std::string doc) {
  return scalar(Kind::string, std::move(doc));
}
Spec backend(std::string doc) {
  Spec s = text(std::move(doc));
  s.backend_name = true;
  return s;
}
Spec capability(std::string doc) {
  Spec s = text(std::move(doc));
  s.capability_name = true;
  return s;
}
Spec choice(std::string doc, std::vector<std::string> values) {
  Spec s = scalar(Kind::enumeration, std::move(doc));
  s.values = std::move(values);
  return s;
}
Spec numbers(std::string doc, int min_length, int max_length, Spec element = number("")) {
  Spec s = scalar(Kind::vector, std::move(doc));
  s.element = {std::move(element)};
  s.min_length = min_length;
  s.max_length = max_length;
  return s;
}
Spec numbers(std::string doc, int length) {
  return numbers(std::move(doc), length, length);
}
Spec list_of(std::string doc, Spec item, int min_items = 0) {
  Spec s = scalar(Kind::list, std::move(doc));
  s.element = {std::move(item)};
  s.min_length = min_items;
  return s;
}
Spec object(std::string doc, std::vector<Field> fields) {
  Spec s = scalar(Kind::object, std::move(doc));
  s.fields = std::move(fields);
  return s;
}
// A mapping that holds exactly one of its keys (a projection, a mesh, a transform step).
Spec one_of(std::string doc, std::vector<Field> fields) {
  Spec s = object(std::move(doc), std::move(fields));
  for (const Field& f : s.fields) s.exactly_one_of.push_back(f.name);
  return s;
}
Spec either(std::string doc, Spec mapping_form, Spec list_form) {
  Spec s = scalar(Kind::shape, std::move(doc));
  s.element = {std::move(mapping_form), std::move(list_form)};
  return s;
}
Spec labelled(Spec s, std::string label) {
  s.label = std::move(label);
  return s;
}

Field opt(std::string name, Spec spec) {
  return {std::move(name), std::move(spec), false};
}
Field req(std::string name, Spec spec) {
  return {std::move(name), std::move(spec), true};
}

Spec rgba(std::string doc) {
  return numbers(std::move(doc) + " (r, g, b, a)", 4);
}
Spec matrix16(std::string doc) {
  return numbers(std::move(doc) + ": 16 numbers, column-major, as glLoadMatrix takes them", 16);
}

Spec transform_list() {
  Spec step = one_of(
      "one transform step, applied like glTranslate/glRotate/glScale/glMultMatrix",
      {opt("translate", numbers("glTranslate(x, y, z)", 3)),
       opt("rotate", object("glRotate(angle, x, y, z)",
                            {req("angle", number("degrees, counter-clockwise about axis")),
                             req("axis", numbers("rotation axis (x, y, z), not zero", 3))})),
       opt("scale", numbers("glScale(x, y, z)", 3)), opt("matrix", matrix16("glMultMatrix"))});
  return list_of("transform steps, post-multiplied in order", std::move(step));
}

Spec projection() {
  const auto plane = [](const char* doc) { return number(doc); };
  const auto depth = [](const char* doc) { return number(doc, above(0, "GL_INVALID_VALUE")); };
  return one_of(
      "the projection matrix; exactly one form (GL's default is the identity)",
      {opt("perspective",
           object("gluPerspective(fovy, aspect, near, far)",
                  {req("fovy", number("vertical field of view in degrees", open_interval(0, 180))),
                   opt("aspect", positive("width / height; default: size's width / height")),
                   req("near", positive("distance to the near plane, > 0")),
                   req("far", positive("distance to the far plane, > near"))})),
       opt("ortho", object("glOrtho(left, right, bottom, top, near, far)",
                           {req("left", plane("left")), req("right", plane("right")),
                            req("bottom", plane("bottom")), req("top", plane("top")),
                            req("near", plane("near")), req("far", plane("far"))})),
       opt("frustum", object("glFrustum(left, right, bottom, top, near, far)",
                             {req("left", plane("left")), req("right", plane("right")),
                              req("bottom", plane("bottom")), req("top", plane("top")),
                              req("near", depth("near, > 0")), req("far", depth("far, > 0"))})),
       opt("matrix", matrix16("glLoadMatrix"))});
}

Spec view() {
  Spec mapping =
      one_of("gluLookAt or a matrix",
             {opt("look_at", object("gluLookAt(eye, center, up)",
                                    {req("eye", numbers("eye position", 3)),
                                     req("center", numbers("point looked at", 3)),
                                     opt("up", numbers("up direction; default [0, 1, 0]", 3))})),
              opt("matrix", matrix16("glLoadMatrix"))});
  return either("the modelview current when lights are specified; default identity",
                std::move(mapping), transform_list());
}

Spec light() {
  const Range attenuation = at_least(0, "GL_INVALID_VALUE");
  return object(
      "one light source (glLight)",
      {req("index",
           labelled(integer("0..7: GL_LIGHT0..GL_LIGHT7", between(0, 7, "GL_INVALID_ENUM")),
                    "light index")),
       opt("ambient", rgba("GL_AMBIENT; default [0, 0, 0, 1]")),
       opt("diffuse", rgba("GL_DIFFUSE; default [1, 1, 1, 1] for light 0, else [0, 0, 0, 1]")),
       opt("specular", rgba("GL_SPECULAR; default [1, 1, 1, 1] for light 0, else [0, 0, 0, 1]")),
       opt("position", numbers("GL_POSITION (x, y, z, w); w = 0: directional", 4)),
       opt("spot_direction", numbers("GL_SPOT_DIRECTION (x, y, z)", 3)),
       opt("spot_exponent",
           number("GL_SPOT_EXPONENT, [0, 128]", between(0, 128, "GL_INVALID_VALUE"))),
       opt("spot_cutoff", number("GL_SPOT_CUTOFF, [0, 90] or 180", spot_cutoff_range())),
       opt("constant_attenuation", number("GL_CONSTANT_ATTENUATION, >= 0", attenuation)),
       opt("linear_attenuation", number("GL_LINEAR_ATTENUATION, >= 0", attenuation)),
       opt("quadratic_attenuation", number("GL_QUADRATIC_ATTENUATION, >= 0", attenuation)),
       opt("space", choice("view: position and direction transformed by `view`; eye: by the "
                           "identity",
                           {"view", "eye"}))});
}

std::vector<Field> material_face_fields() {
  return {opt("ambient", rgba("GL_AMBIENT; default [0.2, 0.2, 0.2, 1]")),
          opt("diffuse", rgba("GL_DIFFUSE; default [0.8, 0.8, 0.8, 1]")),
          opt("specular", rgba("GL_SPECULAR; default [0, 0, 0, 1]")),
          opt("emission", rgba("GL_EMISSION; default [0, 0, 0, 1]")),
          opt("shininess", number("GL_SHININESS, [0, 128]", between(0, 128, "GL_INVALID_VALUE")))};
}

Spec material() {
  std::vector<Field> fields = material_face_fields();
  fields.push_back(opt("front", object("front face only", material_face_fields())));
  fields.push_back(opt("back", object("back face only", material_face_fields())));
  return object("glMaterial for both faces, then front/back for one", std::move(fields));
}

// Keys that form a draw's fixed-function state, at case level and as per-draw overrides.
std::vector<Field> state_fields() {
  const std::vector<std::string> faces = {"front", "back", "front_and_back"};
  return {
      opt("light_model",
          object("glLightModel",
                 {opt("ambient", rgba("GL_LIGHT_MODEL_AMBIENT; default [0.2, 0.2, 0.2, 1]")),
                  opt("local_viewer", flag("GL_LIGHT_MODEL_LOCAL_VIEWER; default false")),
                  opt("two_side", flag("GL_LIGHT_MODEL_TWO_SIDE; default false")),
                  opt("color_control", choice("GL_LIGHT_MODEL_COLOR_CONTROL",
                                              {"single_color", "separate_specular_color"}))})),
      opt("lights", list_of("the enabled lights; lights not listed are disabled", light())),
      opt("material", material()),
      opt("enable",
          list_of("capabilities glEnable turns on; everything else is off",
                  choice("a capability", {"lighting", "depth_test", "normalize", "rescale_normal",
                                          "cull_face", "color_material"}))),
      opt("shade_model", choice("glShadeModel; default smooth", {"smooth", "flat"})),
      opt("front_face", choice("glFrontFace; default ccw", {"ccw", "cw"})),
      opt("cull_face", choice("glCullFace; default back", faces)),
      opt("color_material", object("glColorMaterial (takes effect with enable: [color_material])",
                                   {opt("face", choice("default front_and_back", faces)),
                                    opt("mode", choice("default ambient_and_diffuse",
                                                       {"emission", "ambient", "diffuse",
                                                        "specular", "ambient_and_diffuse"}))})),
      opt("specular_model",
          choice("half_vector (GL) or reflection ((r . v)^s; reference backends only)",
                 {"half_vector", "reflection"})),
  };
}

Spec mesh() {
  const auto divisions = [](const char* doc, double min) {
    return integer(doc, between(min, kMaxMeshDivisions));
  };
  return one_of(
      "a built-in mesh with per-vertex normals, counter-clockwise seen from outside",
      {opt("sphere", object("centred at the origin, poles on z (like gluSphere)",
                            {opt("radius", positive("default 1")),
                             opt("slices", divisions("around z; default 32", 3)),
                             opt("stacks", divisions("pole to pole; default 16", 2)),
                             opt("primitive", choice("default triangle_strip (one per stack)",
                                                     {"triangle_strip", "triangles"}))})),
       opt("cube", object("axis-aligned, centred at the origin, 24 vertices, face normals",
                          {opt("size", positive("edge length; default 2")),
                           opt("primitive", choice("default quads", {"quads", "triangles"}))})),
       opt("torus", object("around z, centred at the origin",
                           {opt("major_radius", positive("centre to tube centre; default 1")),
                            opt("minor_radius", positive("tube radius; default 0.3")),
                            opt("sides", divisions("around the tube; default 16", 3)),
                            opt("rings", divisions("around z; default 32", 3)),
                            opt("primitive", choice("default quad_strip (one per ring)",
                                                    {"quad_strip", "triangles"}))})),
       opt("grid",
           object("an n x n tessellated square in z = 0, normal +z",
                  {opt("n", divisions("cells per side; default 16", 1)),
                   opt("size", positive("edge length; default 2")),
                   opt("primitive", choice("default triangles", {"triangles", "quads"}))}))});
}

Spec draw() {
  std::vector<Field> fields = {
      opt("mesh", mesh()),
      opt("primitive", choice("glBegin mode of `vertices`; default triangles",
                              {"triangles", "triangle_strip", "triangle_fan", "quads", "quad_strip",
                               "polygon"})),
      opt("vertices",
          list_of("glVertex calls; normal and color carry over as GL's current values",
                  object("one vertex", {req("position", numbers("glVertex (x, y, z[, w])", 3, 4)),
                                        opt("normal", numbers("glNormal (x, y, z)", 3)),
                                        opt("color", rgba("glColor"))}),
                  1)),
      opt("transform", transform_list()),
      opt("color", rgba("the current colour at glBegin; default [1, 1, 1, 1]")),
  };
  for (Field& f : state_fields()) fields.push_back(std::move(f));
  Spec s = object("one glBegin/glEnd: a mesh or a vertex list", std::move(fields));
  s.exactly_one_of = {"mesh", "vertices"};
  return s;
}

// expect.probes: values derived by hand, checked on every backend the case renders.
Spec probes() {
  const auto channel = integer("", between(0, 255));
  const auto coordinate = integer("", at_least(0));
  Spec probe =
      object("one probe: a colour derived from the spec at a pixel or over a rectangle",
             {opt("at", numbers("window pixel [x, y] (y up)", 2, 2, coordinate)),
              opt("region", numbers("window pixels [x0, y0, x1, y1], both corners included (y up)",
                                    4, 4, coordinate)),
              opt("rgba", numbers("expected [r, g, b, a], 0..255", 4, 4, channel)),
              opt("rgb", numbers("expected [r, g, b], 0..255; alpha not checked", 3, 3, channel)),
              opt("tolerance", integer("per-channel LSB; default 1", between(0, 255))),
              opt("shading", choice("the renders it holds for: any (default), vertex (GL's "
                                    "per-vertex lighting) or fragment (per-fragment lighting)",
                                    {"any", "vertex", "fragment"})),
              req("why", text("the one-line derivation from the spec, e.g. "
                              "\"0.04 + 0.6 * 1 = 0.64 -> 163\""))});
  probe.exactly_one_of = {"at", "region"};
  return list_of("pixels whose colour is derived by hand from the spec (like piglit's probes)",
                 probe, 1);
}

Spec expect() {
  return object(
      "what must agree with what; default: every backend that applies",
      {opt("compare",
           list_of("image comparisons",
                   object("one comparison",
                          {opt("expected", backend("default reference")),
                           req("actual", backend("the backend under test")),
                           opt("threshold", integer("per-channel LSB; default 1", between(0, 255))),
                           opt("edge", integer("edge excuse radius in pixels; default 1",
                                               between(0, 16)))}))),
       opt("known_deviations",
           list_of("where a backend deviates from the spec for real",
                   object("one known deviation",
                          {req("backend", backend("the deviating backend")),
                           req("reason", text("what differs and which side the spec supports")),
                           req("evidence", text("spec section, Mesa source file or a "
                                                "measurement"))}))),
       opt("require",
           list_of("capabilities a backend must have to be compared, e.g. glsl-120; a "
                   "comparison with a backend that lacks one is reported as not supported",
                   capability("a backend capability"))),
       opt("probes", probes())});
}

Spec build_case_spec() {
  const Range pixels = between(1, kMaxFramebuffer);
  std::vector<Field> fields = {
      opt("description", text("what this case proves")),
      opt("tags", list_of("labels besides the folder name", text(""))),
      opt("size", numbers("framebuffer width, height; default [128, 128]", 2, 2,
                          labelled(integer("", pixels), "size (width and height)"))),
      opt("clear", rgba("glClearColor; default [0, 0, 0, 0]")),
      opt("clear_depth", number("glClearDepth; default 1", between(0, 1))),
      opt("depth_range",
          numbers("glDepthRange(near, far); default [0, 1]", 2, 2, number("", between(0, 1)))),
      opt("projection", projection()),
      opt("view", view()),
  };
  for (Field& f : state_fields()) fields.push_back(std::move(f));
  fields.push_back(req("draws", list_of("the draw calls, in order", draw(), 1)));
  fields.push_back(opt("expect", expect()));
  return object("a glconform case (OpenGL 2.1 fixed-function lighting)", std::move(fields));
}

}  // namespace

const Spec& case_spec() {
  static const Spec spec = build_case_spec();
  return spec;
}

}  // namespace glc
