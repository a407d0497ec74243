// The whole reference pipeline on hand-made scenes, each checked against a value derived by
// hand: provoking vertices, clipping at the near plane, perspective-correct interpolation,
// depth order, culling, two-sided lighting, Gouraud vs Phong at a highlight, float vs double.
#include "reference_impl/render.h"

#include <cmath>
#include <set>

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace glc {
namespace {

Scene empty_scene(int w, int h) {
  Scene s;
  s.width = w;
  s.height = h;
  return s;
}

Vertex vtx(double x, double y, double z, Rgba color = {1, 1, 1, 1}, glm::dvec3 normal = {0, 0, 1}) {
  Vertex v;
  v.position = {x, y, z, 1};
  v.color = color;
  v.normal = normal;
  return v;
}

Draw draw_of(Primitive p, std::vector<Vertex> vertices) {
  Draw d;
  d.primitive = p;
  d.vertices = std::move(vertices);
  return d;
}

const std::uint8_t* px(const Image& im, int x, int y) {
  return im.pixel(x, y);
}
// The red of pixel (x, y) before conversion to 8 bits.
double red_before_rounding(const Scene& s, const RenderOptions& o, int x, int y) {
  return render_colors(s, o)[static_cast<std::size_t>(y) * s.width + x].r;
}

// Vertex i's colour: red = 20 (i + 1) / 255, so an 8-bit red names the vertex.
Rgba numbered(int i) {
  return {20.0 * (i + 1) / 255, 0, 0, 1};
}

std::set<int> reds_in(const Image& im) {
  std::set<int> reds;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (px(im, x, y)[0] != 0) reds.insert(px(im, x, y)[0]);
  return reds;
}

TEST_CASE("flat shading takes the provoking vertex's colour for each primitive type", "[render]") {
  struct Case {
    Primitive primitive;
    std::vector<glm::dvec2> xy;
    std::set<int> provoking;
  };
  const std::vector<Case> cases = {
      {Primitive::triangles,
       {{-0.9, -0.9}, {-0.1, -0.9}, {-0.5, 0.5}, {0.1, -0.9}, {0.9, -0.9}, {0.5, 0.5}},
       {2, 5}},
      {Primitive::triangle_strip,
       {{-0.9, -0.5}, {-0.9, 0.5}, {-0.3, -0.5}, {-0.3, 0.5}, {0.3, -0.5}, {0.3, 0.5}},
       {2, 3, 4, 5}},
      {Primitive::triangle_fan,
       {{0, -0.9}, {0.9, 0}, {0.6, 0.6}, {0, 0.9}, {-0.6, 0.6}, {-0.9, 0}},
       {2, 3, 4, 5}},
      {Primitive::quads,
       {{-0.9, -0.5},
        {-0.1, -0.5},
        {-0.1, 0.5},
        {-0.9, 0.5},
        {0.1, -0.5},
        {0.9, -0.5},
        {0.9, 0.5},
        {0.1, 0.5}},
       {3, 7}},
      {Primitive::quad_strip,
       {{-0.9, -0.5},
        {-0.9, 0.5},
        {-0.3, -0.5},
        {-0.3, 0.5},
        {0.3, -0.5},
        {0.3, 0.5},
        {0.9, -0.5},
        {0.9, 0.5}},
       {3, 5, 7}},
      {Primitive::polygon, {{0, -0.9}, {0.9, -0.2}, {0.5, 0.8}, {-0.5, 0.8}, {-0.9, -0.2}}, {0}},
  };
  for (const Case& c : cases) {
    Scene s = empty_scene(64, 64);
    std::vector<Vertex> v;
    for (std::size_t i = 0; i < c.xy.size(); ++i)
      v.push_back(vtx(c.xy[i].x, c.xy[i].y, 0, numbered(int(i))));
    s.draws.push_back(draw_of(c.primitive, v));
    s.draws.back().state.shade_model = ShadeModel::flat;
    std::set<int> expected;
    for (int i : c.provoking) expected.insert(20 * (i + 1));
    INFO("primitive " << int(c.primitive));
    CHECK(reds_in(render(s)) == expected);
  }
}

// A camera at the origin looking down -z: fovy 90 degrees, aspect 1, near 1, far 30.
glm::dmat4 camera() {
  return glm::perspective(M_PI / 2, 1.0, 1.0, 30.0);
}

bool inside_convex(glm::dvec2 p, const std::vector<glm::dvec2>& poly, double margin) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    if (cross / glm::length(b - a) < margin) return false;
  }
  return true;
}

TEST_CASE("a triangle crossing the near plane covers the analytic clipped region", "[render]") {
  // A floor triangle at y = -1/2 with one vertex behind the eye (z = +2). Its visible part is
  // cut by the near plane z = -1 at t = 0.4 along both edges to C: A' = (-0.6, -0.5, -1),
  // B' = (0.6, -0.5, -1). With f = 1, x_w = 32 (x / -z + 1): A (21.333, 26.667),
  // B (42.667, 26.667), B' (51.2, 16), A' (12.8, 16): a trapezoid of area 318.58 pixels.
  Scene s = empty_scene(64, 64);
  Draw d = draw_of(Primitive::triangles, {vtx(-1, -0.5, -3), vtx(1, -0.5, -3), vtx(0, -0.5, 2)});
  d.projection = camera();
  s.draws.push_back(d);
  const std::vector<glm::dvec2> trapezoid = {
      {12.8, 16}, {51.2, 16}, {128.0 / 3, 80.0 / 3}, {64.0 / 3, 80.0 / 3}};
  const Image im = render(s);
  int drawn = 0, checked = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const glm::dvec2 c{x + 0.5, y + 0.5};
      const bool on = px(im, x, y)[0] == 255;
      drawn += on;
      // Centres within 0.01 px of an edge depend on snapping; all others must agree.
      if (inside_convex(c, trapezoid, 0.01)) {
        ++checked;
        CHECK(on);
      } else if (!inside_convex(c, trapezoid, -0.01)) {
        ++checked;
        CHECK_FALSE(on);
      }
    }
  CHECK(checked > 4000);
  CHECK(std::abs(drawn - 318.58) < 20);  // the perimeter's worth of pixels at most
}

TEST_CASE("a triangle entirely behind the eye draws nothing", "[render]") {
  Scene s = empty_scene(32, 32);
  s.clear_color = {0, 0, 1, 1};
  Draw d = draw_of(Primitive::triangles, {vtx(-1, -1, 2), vtx(1, -1, 2), vtx(0, 1, 3)});
  d.projection = camera();
  s.draws.push_back(d);
  d.vertices = {vtx(-1, -1, 2), vtx(0, 1, 3), vtx(1, -1, 2)};  // either winding
  s.draws.push_back(d);
  const Image im = render(s);
  for (int i = 0; i < 32 * 32; ++i) REQUIRE(im.rgba8[i * 4 + 2] == 255);
}

TEST_CASE("smooth shading is perspective-correct", "[render]") {
  // A floor quad at y = -1 from z = -2 (red 1) to z = -20 (red 0): red is affine in eye space,
  // red = (z_e + 20) / 18. Pixel (32, 20)'s centre has y_d = 20.5 / 32 - 1 = -0.359375, its
  // ray meets the floor at z_e = 1 / y_d = -2.78261, so red = 0.956522. Interpolating in
  // window space instead would give 1 - (20.5 - 16) / 14.4 = 0.6875.
  Scene s = empty_scene(64, 64);
  Draw d =
      draw_of(Primitive::quads, {vtx(-10, -1, -2, {1, 0, 0, 1}), vtx(10, -1, -2, {1, 0, 0, 1}),
                                 vtx(10, -1, -20, {0, 0, 0, 1}), vtx(-10, -1, -20, {0, 0, 0, 1})});
  d.projection = camera();
  s.draws.push_back(d);
  const double expected = (1 / -0.359375 + 20) / 18;
  for (Precision p : {Precision::double_precision, Precision::single_precision}) {
    RenderOptions o;
    o.precision = p;
    const Image im = render(s, o);
    CHECK(red_before_rounding(s, o, 32, 20) == Approx(expected).epsilon(1e-5));
    CHECK(px(im, 32, 20)[0] == std::lround(expected * 255));
  }
}

Draw flat_triangle(double z, Rgba color) {
  Draw d = draw_of(Primitive::triangles,
                   {vtx(-0.8, -0.8, z, color), vtx(0.8, -0.8, z, color), vtx(0, 0.8, z, color)});
  d.state.enable.depth_test = true;
  return d;
}

TEST_CASE("depth test LESS keeps the nearer of two overlapping triangles", "[render]") {
  const Draw red_far = flat_triangle(0.5, {1, 0, 0, 1});
  const Draw green_near = flat_triangle(-0.5, {0, 1, 0, 1});
  for (bool near_first : {false, true}) {
    Scene s = empty_scene(32, 32);
    s.draws = near_first ? std::vector{green_near, red_far} : std::vector{red_far, green_near};
    const Image im = render(s);
    CHECK(px(im, 16, 12)[1] == 255);
    CHECK(px(im, 16, 12)[0] == 0);
    // Without the depth test the last draw wins.
    for (Draw& d : s.draws) d.state.enable.depth_test = false;
    const Image last = render(s);
    CHECK(px(last, 16, 12)[0] == (near_first ? 255 : 0));
  }
}

TEST_CASE("depth is stored with the profile's rounding", "[render]") {
  // Window z of the first triangle is (k + 0.6) / (2^24 - 1), of the second (k + 0.4) / (2^24 -
  // 1), k = 2^23. llvmpipe rounds: k + 1 stored, then k < k + 1 passes and green is drawn.
  // softpipe truncates: k stored, then k < k fails and red stays.
  const double k = 8388608, scale = 16777215;
  auto ndc = [&](double fraction) { return 2 * (k + fraction) / scale - 1; };
  Scene s = empty_scene(16, 16);
  s.draws = {flat_triangle(ndc(0.6), {1, 0, 0, 1}), flat_triangle(ndc(0.4), {0, 1, 0, 1})};
  RenderOptions o;
  CHECK(px(render(s, o), 8, 6)[1] == 255);
  o.coverage = CoverageProfile::softpipe();
  CHECK(px(render(s, o), 8, 6)[0] == 255);
}

TEST_CASE("a depth test between depths within kDepthTieUnits leaves the pixel undefined",
          "[render]") {
  // Two coplanar triangles: equal depths, so which one a GL keeps is not determined (the test
  // passes or fails on the implementation's interpolation); a third clearly nearer one decides
  // the pixel again. The same on both paths.
  for (const RenderPath path : {RenderPath::fast, RenderPath::straightforward}) {
    Scene s = empty_scene(32, 32);
    s.draws = {flat_triangle(0.2, {1, 0, 0, 1}), flat_triangle(0.2, {0, 1, 0, 1})};
    RenderOptions o;
    o.path = path;
    const Image tie = render(s, o);
    REQUIRE(!tie.undefined_mask.empty());
    CHECK(tie.undefined_mask[tie.index(16, 12)] == 1);
    CHECK(px(tie, 16, 12)[0] == 255);                  // the reference's exact LESS keeps the first
    CHECK(tie.undefined_mask[tie.index(1, 30)] == 0);  // outside both: only the clear value
    s.draws.push_back(flat_triangle(-0.5, {0, 0, 1, 1}));
    const Image decided = render(s, o);
    CHECK(decided.undefined_mask[decided.index(16, 12)] == 0);
    CHECK(px(decided, 16, 12)[2] == 255);
  }
}

// A counter-clockwise triangle on the left half, a clockwise one on the right half.
Scene two_windings(bool two_side) {
  Scene s = empty_scene(64, 32);
  Draw d = draw_of(Primitive::triangles, {vtx(-0.9, -0.8, 0), vtx(-0.1, -0.8, 0), vtx(-0.5, 0.8, 0),
                                          vtx(0.1, -0.8, 0, {1, 1, 1, 1}, {0, 0, -1}),
                                          vtx(0.5, 0.8, 0, {1, 1, 1, 1}, {0, 0, -1}),
                                          vtx(0.9, -0.8, 0, {1, 1, 1, 1}, {0, 0, -1})});
  FixedFunctionState& st = d.state;
  st.enable.lighting = true;
  st.lights[0].enabled = true;
  st.lights[0].specular = {0, 0, 0, 1};
  st.light_model.ambient = {0, 0, 0, 1};
  st.light_model.two_side = two_side;
  st.front_material.ambient = st.back_material.ambient = {0, 0, 0, 1};
  st.front_material.diffuse = {1, 0, 0, 1};
  st.back_material.diffuse = {0, 1, 0, 1};
  s.draws.push_back(d);
  return s;
}

TEST_CASE("culling front, back, both", "[render]") {
  const int left = 16, right = 48, y = 12;
  auto visible = [&](Face cull, bool enabled) {
    Scene s = two_windings(false);
    s.draws[0].state.enable.lighting = false;
    s.draws[0].state.enable.cull_face = enabled;
    s.draws[0].state.cull_face = cull;
    const Image im = render(s);
    return std::pair{px(im, left, y)[0] == 255, px(im, right, y)[0] == 255};
  };
  CHECK(visible(Face::back, false) == std::pair{true, true});
  CHECK(visible(Face::back, true) == std::pair{true, false});
  CHECK(visible(Face::front, true) == std::pair{false, true});
  CHECK(visible(Face::front_and_back, true) == std::pair{false, false});
}

TEST_CASE("two-sided lighting gives back-facing polygons the back colour", "[render]") {
  const int left = 16, right = 48, y = 12;
  // Light 0 shines along -z onto the viewer's side (direction (0, 0, 1)).
  // CCW, n = +z: front material, n . L = 1: red. CW, n = -z: back-facing; the back colour
  // uses the back material and -n = +z (spec 2.14.1): green. Per vertex and per fragment alike.
  for (Shading shading : {Shading::fixed_function, Shading::phong}) {
    RenderOptions o;
    o.shading = shading;
    const Image both = render(two_windings(true), o);
    INFO("shading " << int(shading));
    CHECK(std::vector<int>(px(both, left, y), px(both, left, y) + 3) == std::vector{255, 0, 0});
    CHECK(std::vector<int>(px(both, right, y), px(both, right, y) + 3) == std::vector{0, 255, 0});
  }
  // Without two-sided lighting every polygon takes the front colour: n . L = -1 on the right.
  Image im = render(two_windings(false));
  CHECK(std::vector<int>(px(im, right, y), px(im, right, y) + 3) == std::vector{0, 0, 0});
  // front_face cw swaps the roles: the right triangle is front-facing, lit with n = -z: black;
  // the left one is back-facing, lit with the back material and -n = -z: black too.
  Scene cw = two_windings(true);
  cw.draws[0].state.front_face = FrontFace::cw;
  im = render(cw);
  CHECK(px(im, left, y)[0] == 0);
  CHECK(px(im, right, y)[1] == 0);
}

// A unit sphere as independent triangles, normals equal to positions (counter-clockwise seen
// from outside).
Draw sphere(int slices, int stacks) {
  Draw d;
  d.primitive = Primitive::triangles;
  auto at = [&](int i, int j) {
    const double theta = M_PI * j / stacks, phi = 2 * M_PI * i / slices;
    const glm::dvec3 p(std::sin(theta) * std::sin(phi), std::cos(theta),
                       std::sin(theta) * std::cos(phi));
    return vtx(p.x, p.y, p.z, {1, 1, 1, 1}, p);
  };
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const Vertex a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), e = at(i + 1, j);
      for (const Vertex& v : {a, b, c, a, c, e}) d.vertices.push_back(v);
    }
  return d;
}

// The lighting equation of spec 2.14.1 for one directional light of unit colour, diffuse d and
// specular s with exponent 64, no ambient or emission, viewer at infinity (v = +z).
double lit(glm::dvec3 n, glm::dvec3 L, glm::dvec3 h, double d, double s) {
  const double nl = glm::dot(n, L);
  if (nl <= 0) return 0;
  return d * nl + s * std::pow(std::max(glm::dot(n, h), 0.0), 64);
}

TEST_CASE("Gouraud misses a mid-triangle highlight that Phong shows", "[render]") {
  // Orthographic view of a 12 x 6 sphere on 128 x 128: object (x, y) = pixel centre * 2.5 / 128
  // - 1.25. Pick the front triangle nearest the direction (0.3, 0.25), the pixel at its centroid,
  // and put the highlight exactly there: h = the interpolated normal n* at that pixel, light
  // direction L = 2 (h . v) h - v, so that GL's half vector normalize(L + v) is h.
  Draw d = sphere(12, 6);
  d.projection = glm::ortho(-1.25, 1.25, -1.25, 1.25, -5.0, 5.0);
  std::array<glm::dvec3, 3> tri{};
  double best = 1e9;
  for (std::size_t i = 0; i < d.vertices.size(); i += 3) {
    std::array<glm::dvec3, 3> t;
    for (int k = 0; k < 3; ++k) t[k] = glm::dvec3(d.vertices[i + k].position);
    const glm::dvec3 centroid = (t[0] + t[1] + t[2]) / 3.0;
    const double distance = glm::length(glm::dvec2(centroid) - glm::dvec2(0.3, 0.25));
    if (centroid.z > 0 && distance < best) best = distance, tri = t;
  }
  const glm::dvec3 centroid = (tri[0] + tri[1] + tri[2]) / 3.0;
  const int x = int((centroid.x + 1.25) / 2.5 * 128), y = int((centroid.y + 1.25) / 2.5 * 128);
  const glm::dvec2 p((x + 0.5) * 2.5 / 128 - 1.25, (y + 0.5) * 2.5 / 128 - 1.25);
  auto cross2 = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  };
  const glm::dvec2 a(tri[0]), b(tri[1]), c(tri[2]);
  const double whole = cross2(a, b, c);
  const std::array<double, 3> bary = {cross2(p, b, c) / whole, cross2(a, p, c) / whole,
                                      cross2(a, b, p) / whole};
  REQUIRE(*std::min_element(bary.begin(), bary.end()) > 0.05);  // well inside the triangle
  const glm::dvec3 h = glm::normalize(bary[0] * tri[0] + bary[1] * tri[1] + bary[2] * tri[2]);
  const glm::dvec3 v(0, 0, 1);
  const glm::dvec3 L = 2 * glm::dot(h, v) * h - v;

  FixedFunctionState& st = d.state;
  st.enable.lighting = true;
  st.enable.depth_test = true;
  st.lights[0].enabled = true;
  st.lights[0].position = glm::dvec4(L, 0);
  st.light_model.ambient = {0, 0, 0, 1};
  st.front_material = {{0, 0, 0, 1}, {0.2, 0.2, 0.2, 1}, {0.7, 0.7, 0.7, 1}, {0, 0, 0, 1}, 64};
  Scene s = empty_scene(128, 128);
  s.draws.push_back(d);

  // Phong: n* = h, so n . L = h . v and n . h = 1.
  const double phong_expected = 0.2 * h.z + 0.7;
  double gouraud_expected = 0;
  for (int k = 0; k < 3; ++k) gouraud_expected += bary[k] * lit(tri[k], L, h, 0.2, 0.7);
  RenderOptions o;
  const double gouraud = red_before_rounding(s, o, x, y);
  o.shading = Shading::phong;
  const double phong = red_before_rounding(s, o, x, y);
  INFO("pixel " << x << "," << y << " Gouraud " << gouraud << " (expected " << gouraud_expected
                << "), Phong " << phong << " (expected " << phong_expected << ")");
  CHECK(gouraud == Approx(gouraud_expected).epsilon(1e-6));
  CHECK(phong == Approx(phong_expected).epsilon(1e-6));
  CHECK(phong - gouraud > 0.5);  // the highlight the vertices never see
}

// Max per-channel difference of two RGBA8 images and the number of channels that differ.
std::pair<int, int> difference(const Image& a, const Image& b) {
  int max = 0, count = 0;
  for (std::size_t i = 0; i < a.rgba8.size(); ++i) {
    const int d = std::abs(int(a.rgba8[i]) - int(b.rgba8[i]));
    max = std::max(max, d);
    count += d != 0;
  }
  return {max, count};
}

Scene lit_sphere(int size, int lights) {
  Draw d = sphere(32, 16);
  d.modelview = glm::translate(glm::dmat4(1), glm::dvec3(0, 0, -3));
  d.projection = glm::perspective(M_PI / 4, 1.0, 1.0, 10.0);
  d.state.enable.lighting = true;
  d.state.enable.depth_test = true;
  for (int i = 0; i < lights; ++i) {
    Light& l = d.state.lights[i];
    l.enabled = true;
    l.diffuse = {0.6, 0.6, 0.6, 1};
    l.specular = {0.5, 0.5, 0.5, 1};
    l.position = {std::cos(i), std::sin(i), 1, i % 2};  // directional and positional
  }
  d.state.front_material.specular = {1, 1, 1, 1};
  d.state.front_material.shininess = 32;
  Scene s = empty_scene(size, size);
  s.draws.push_back(d);
  return s;
}

TEST_CASE("float and double images agree within 1 LSB on ordinary scenes", "[render]") {
  // Measured on these scenes: at most 1 LSB, on at most 9 of 262,144 channels (0.004%). The
  // bound stated: 1 LSB, on at most 0.1% of the channels.
  for (int lights : {1, 8})
    for (Shading shading : {Shading::fixed_function, Shading::phong}) {
      const Scene s = lit_sphere(256, lights);
      RenderOptions o;
      o.shading = shading;
      const Image dbl = render(s, o);
      o.precision = Precision::single_precision;
      const Image flt = render(s, o);
      const auto [max, count] = difference(dbl, flt);
      INFO("lights " << lights << " shading " << int(shading) << ": max " << max << ", channels "
                     << count);
      CHECK(max <= 1);
      CHECK(count <= int(dbl.rgba8.size() / 1000));
    }
}

TEST_CASE("the same scene renders bit-identically twice", "[render]") {
  const Scene s = lit_sphere(128, 3);
  for (Shading shading : {Shading::fixed_function, Shading::phong}) {
    RenderOptions o;
    o.shading = shading;
    const Image a = render(s, o), b = render(s, o);
    CHECK(a.rgba8 == b.rgba8);
    CHECK(render_colors(s, o) == render_colors(s, o));
    CHECK(a.edge_mask == b.edge_mask);
  }
}

int marked(const Image& im) {
  int n = 0;
  for (std::uint8_t e : im.edge_mask) n += e;
  return n;
}

TEST_CASE("the edge mask marks the drawn surface's outline, not its shared edges", "[render]") {
  // A quad from window (4, 4) to (28, 28) on 32 x 32: centres within one pixel of its outline
  // are columns and rows 3 and 4, 27 and 28 over rows and columns 3..28: 26^2 - 22^2 = 192
  // pixels. The diagonal the quad is split along is an edge of two triangles of the same draw,
  // so pixels on it stay unmarked.
  Scene s = empty_scene(32, 32);
  s.draws.push_back(draw_of(Primitive::quads, {vtx(-0.75, -0.75, 0), vtx(0.75, -0.75, 0),
                                               vtx(0.75, 0.75, 0), vtx(-0.75, 0.75, 0)}));
  const Image im = render(s);
  CHECK(marked(im) == 192);
  CHECK(im.edge_mask[im.index(3, 3)] == 1);
  CHECK(im.edge_mask[im.index(4, 16)] == 1);
  CHECK(im.edge_mask[im.index(5, 16)] == 0);
  CHECK(im.edge_mask[im.index(2, 16)] == 0);
  CHECK(im.edge_mask[im.index(16, 16)] == 0);
  CHECK(im.edge_mask[im.index(15, 16)] == 0);
}

TEST_CASE("the edge mask marks shared edges across which the colour jumps", "[render]") {
  // The quad of the test above as a two-triangle strip: the diagonal v1-v2 from window (4, 4)
  // to (28, 28) is shared. Pixel (16, 15) has its centre 0.71 px from it.
  const std::vector<Vertex> strip = {
      vtx(-0.75, 0.75, 0, numbered(0)), vtx(-0.75, -0.75, 0, numbered(1)),
      vtx(0.75, 0.75, 0, numbered(2)), vtx(0.75, -0.75, 0, numbered(3))};
  Scene smooth = empty_scene(32, 32);
  smooth.draws.push_back(draw_of(Primitive::triangle_strip, strip));
  const Image sm = render(smooth);
  CHECK(sm.edge_mask[sm.index(16, 15)] == 0);

  // Flat shading: the two triangles take vertices 2 and 3's colours, so the diagonal is a jump.
  Scene flat = smooth;
  flat.draws[0].state.shade_model = ShadeModel::flat;
  const Image f = render(flat);
  CHECK(f.edge_mask[f.index(16, 15)] == 1);
  CHECK(marked(f) > 192);

  // Smooth, but the second triangle does not share the first's vertices (as a cube's faces do
  // not): other colours along the same edge make it a jump too.
  Scene split = empty_scene(32, 32);
  split.draws.push_back(draw_of(
      Primitive::triangles, {strip[0], strip[1], strip[2], vtx(-0.75, -0.75, 0, numbered(5)),
                             vtx(0.75, -0.75, 0, numbered(6)), vtx(0.75, 0.75, 0, numbered(7))}));
  const Image sp = render(split);
  CHECK(sp.edge_mask[sp.index(16, 15)] == 1);
}

TEST_CASE("the framebuffer's border is no edge, even where a primitive is clipped", "[render]") {
  // A quad exactly over the viewport and one reaching far outside it: neither outline can
  // cover differently inside the framebuffer.
  for (double r : {1.0, 3.0}) {
    Scene s = empty_scene(32, 32);
    s.draws.push_back(
        draw_of(Primitive::quads, {vtx(-r, -r, 0), vtx(r, -r, 0), vtx(r, r, 0), vtx(-r, r, 0)}));
    INFO("half size " << r);
    CHECK(marked(render(s)) == 0);
  }
}

TEST_CASE("pixels lit from an undefined vertex are marked undefined", "[render]") {
  // A zero normal under GL_NORMALIZE is undefined (spec 2.11.3); the triangle on the right has
  // a good normal.
  Scene s = empty_scene(64, 32);
  Draw d = draw_of(Primitive::triangles, {vtx(-0.9, -0.8, 0, {1, 1, 1, 1}, {0, 0, 0}),
                                          vtx(-0.1, -0.8, 0, {1, 1, 1, 1}, {0, 0, 0}),
                                          vtx(-0.5, 0.8, 0, {1, 1, 1, 1}, {0, 0, 0}),
                                          vtx(0.1, -0.8, 0), vtx(0.9, -0.8, 0), vtx(0.5, 0.8, 0)});
  d.state.enable.lighting = true;
  d.state.enable.normalize = true;
  d.state.lights[0].enabled = true;
  s.draws.push_back(d);
  for (Shading shading : {Shading::fixed_function, Shading::phong}) {
    RenderOptions o;
    o.shading = shading;
    const Image im = render(s, o);
    CHECK(im.undefined_mask[im.index(16, 12)] == 1);
    CHECK(im.undefined_mask[im.index(48, 12)] == 0);
    CHECK(im.undefined_mask[im.index(32, 30)] == 0);  // not covered
  }
}

TEST_CASE("without snapping, a pixel centre on a draw's outline is undefined", "[render]") {
  // Window (13.4, 33.4) to (11.6, 7.6) on 40 x 40 passes through the centre (12.5, 20.5) of
  // pixel (12, 20) in decimal arithmetic and within rounding of it in binary: spec 3.5.1 lets
  // an outline tie fall either way, and an unsnapped float rasterizer (softpipe) decides it by
  // rounding. On llvmpipe's 1/256 grid the tie is exact and the fill rule decides it.
  Scene s = empty_scene(40, 40);
  s.draws.push_back(
      draw_of(Primitive::triangles, {vtx(-0.33, 0.67, 0), vtx(-0.42, -0.62, 0), vtx(1, 0, 0)}));
  for (RenderPath path : {RenderPath::fast, RenderPath::straightforward}) {
    INFO("path " << int(path));
    RenderOptions o;
    o.path = path;
    o.coverage = CoverageProfile::softpipe();
    const Image soft = render(s, o);
    CHECK(soft.undefined_mask[soft.index(12, 20)] == 1);
    CHECK(soft.undefined_mask[soft.index(13, 20)] == 0);  // 0.5 px inside
    CHECK(soft.undefined_mask[soft.index(11, 20)] == 0);  // 0.5 px outside
    o.coverage = CoverageProfile::llvmpipe();
    const Image snapped = render(s, o);
    CHECK(snapped.undefined_mask[snapped.index(12, 20)] == 0);
  }
}

TEST_CASE("a centre on a shared, continuously shaded edge stays defined without snapping",
          "[render]") {
  // cases/rasterization/shared_edge_center.yaml: the fan's triangles share the edge from window
  // (17.28, 55.68) to (46.72, 8.32) on 64 x 64, through the centre of pixel (20, 50). Exactly one
  // triangle produces it (spec 3.5.1) and both are white, so the pixel is defined; only the
  // modelled softpipe crack leaves it open.
  Scene s = empty_scene(64, 64);
  s.draws.push_back(draw_of(Primitive::triangle_fan, {vtx(-0.46, 0.74, 0), vtx(-1, 0, 0),
                                                      vtx(0.46, -0.74, 0), vtx(1, 0.46, 0)}));
  RenderOptions o;
  o.coverage = CoverageProfile::softpipe();
  const Image plain = render(s, o);
  CHECK(plain.undefined_mask[plain.index(20, 50)] == 0);
  CHECK(px(plain, 20, 50)[0] == 255);
  o.deviations.unsnapped_shared_edge_crack = true;
  const Image crack = render(s, o);
  CHECK(crack.undefined_mask[crack.index(20, 50)] == 1);
  CHECK(crack.undefined_mask[crack.index(21, 50)] == 0);
}

TEST_CASE("previous_draw_material lights a per-vertex draw with the previous draw's material",
          "[render]") {
  // cases/builtins/material_second_draw.yaml: two quads, the second with a specular material.
  // Under the model (GLSL programs on Mesa, a draw that takes the material per vertex) the
  // second is lit as if its material were the first's; on draws Mesa holds as uniforms, and
  // without the model, the picture is the spec's.
  Scene s = empty_scene(32, 16);
  for (double x0 : {-0.9, 0.1}) {
    Draw d = draw_of(Primitive::quads, {vtx(x0, -0.8, 0), vtx(x0 + 0.8, -0.8, 0),
                                        vtx(x0 + 0.8, 0.8, 0), vtx(x0, 0.8, 0)});
    d.state.enable.lighting = true;
    d.state.lights[0].enabled = true;
    s.draws.push_back(d);
  }
  s.draws[1].state.front_material.specular = {1, 1, 0, 1};
  Scene lagging = s;
  lagging.draws[1].state.front_material = s.draws[0].state.front_material;
  RenderOptions o;
  o.deviations.previous_draw_material = true;
  o.deviations.uniform_material_draws = 1;  // draw 0 uniform, draw 1 per vertex
  const Image modelled = render(s, o);
  CHECK(modelled.rgba8 == render(lagging).rgba8);
  CHECK(modelled.rgba8 != render(s).rgba8);
  CHECK(px(modelled, 24, 8)[0] == 214);
  o.deviations.uniform_material_draws = ~0ull;
  CHECK(render(s, o).rgba8 == render(s).rgba8);
  // A third draw with the second's material (a mesh's next part) lags behind the whole run:
  // lit with the first draw's material too.
  Draw third = s.draws[1];
  for (Vertex& v : third.vertices) v.position.y -= 0.05;
  s.draws.push_back(third);
  lagging.draws.push_back(third);
  lagging.draws[2].state.front_material = s.draws[0].state.front_material;
  o.deviations.uniform_material_draws = 1;
  CHECK(render(s, o).rgba8 == render(lagging).rgba8);
}

TEST_CASE("a vertex a GL may snap either way leaves the pixels it moves across undefined",
          "[render]") {
  // On 32 x 32, a vertical left edge at window x = 10.5 + 1/512: (x - 1/2) 256 = 2560.5, a half
  // step of llvmpipe's grid, which a float GL may round to 2560 (the edge through pixel 10's
  // centre) or 2561. The pixels of column 10 along the edge are undefined, column 11 is not;
  // with the edge 0.3/256 off the half step the rounding is clear and nothing is.
  for (const double offset : {1.0 / 512, 0.3 / 256}) {
    const double x = (10.5 + offset) / 16 - 1;
    Scene s = empty_scene(32, 32);
    s.draws.push_back(
        draw_of(Primitive::triangles, {vtx(x, -0.75, 0), vtx(0.75, 0, 0), vtx(x, 0.75, 0)}));
    for (RenderPath path : {RenderPath::fast, RenderPath::straightforward}) {
      RenderOptions o;
      o.path = path;
      const Image im = render(s, o);
      INFO("offset " << offset << " path " << int(path));
      const bool half_step = offset == 1.0 / 512;
      CHECK(im.undefined_mask[im.index(10, 16)] == (half_step ? 1 : 0));
      CHECK(im.undefined_mask[im.index(11, 16)] == 0);
      CHECK(im.undefined_mask[im.index(9, 16)] == 0);
    }
  }
}

TEST_CASE("an edge-on polygon whose facing matters leaves the centres on its line undefined",
          "[render]") {
  // A triangle with vertices on the line x = y of window space (32 x 32): zero area, so spec
  // 2.14.1's facing is the sign of a rounding. With glCullFace(GL_FRONT) a float GL may keep it
  // as a sliver through the centres on the line, which softpipe, rasterizing unsnapped, then
  // produces; without culling (or two-sided lighting) its facing changes nothing.
  Scene s = empty_scene(32, 32);
  s.draws.push_back(
      draw_of(Primitive::triangles, {vtx(-0.75, -0.75, 0), vtx(0.5, 0.5, 0), vtx(0.25, 0.25, 0)}));
  RenderOptions o;
  o.coverage = CoverageProfile::softpipe();
  CHECK(render(s, o).undefined_mask[16 * 32 + 16] == 0);
  s.draws[0].state.enable.cull_face = true;
  s.draws[0].state.cull_face = Face::front;
  for (RenderPath path : {RenderPath::fast, RenderPath::straightforward}) {
    o.path = path;
    const Image im = render(s, o);
    CHECK(im.undefined_mask[im.index(16, 16)] == 1);  // centre (16.5, 16.5) on the line
    CHECK(im.undefined_mask[im.index(17, 16)] == 0);
  }
}

TEST_CASE("a depth test against a fragment that may not exist is undefined", "[render]") {
  // The edge-on triangle of the test above, under glCullFace(GL_FRONT) and the depth test, in
  // front of a quad drawn after it: where a float GL may have kept the sliver, it also wrote its
  // depth and hid the quad, so the quad's fragments there are undefined too; elsewhere the quad
  // is drawn and defined.
  Scene s = empty_scene(32, 32);
  Draw sliver = draw_of(Primitive::triangles,
                        {vtx(-0.75, -0.75, -0.5), vtx(0.5, 0.5, -0.5), vtx(0.25, 0.25, -0.5)});
  Draw quad = draw_of(Primitive::quads, {vtx(-0.9, -0.9, 0.5), vtx(0.9, -0.9, 0.5),
                                         vtx(0.9, 0.9, 0.5), vtx(-0.9, 0.9, 0.5)});
  for (Draw* d : {&sliver, &quad}) {
    d->state.enable.cull_face = true;
    d->state.cull_face = Face::front;
    d->state.front_face = FrontFace::cw;  // the quad, counter-clockwise, is back-facing: kept
    d->state.enable.depth_test = true;
  }
  s.draws = {sliver, quad};
  RenderOptions o;
  o.coverage = CoverageProfile::softpipe();
  for (RenderPath path : {RenderPath::fast, RenderPath::straightforward}) {
    o.path = path;
    const Image im = render(s, o);
    INFO("path " << int(path));
    CHECK(px(im, 17, 16)[0] == 255);  // the quad
    CHECK(im.undefined_mask[im.index(17, 16)] == 0);
    CHECK(im.undefined_mask[im.index(16, 16)] == 1);  // on the sliver's line
  }
}

}  // namespace
}  // namespace glc
