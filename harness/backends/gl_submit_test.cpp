// The submit paths (gl_submit.h) in this process on llvmpipe, through OSMesa and EGL: every path
// renders what immediate mode renders, on every primitive type, with per-vertex colours under
// colour material, smooth and flat; a GL error is named on every path. softpipe cannot share a
// process with llvmpipe (docs/mesa-notes.md), so its paths are compared by the cases of
// cases/submit/, each in a worker.
#include <algorithm>
#include <cmath>
#include <functional>

#include <catch2/catch.hpp>

#include "harness/backends/mesa_backends.h"
#include "harness/backends/reference_backend.h"
#include "harness/backends/test_images.h"
#include "harness/backends/test_scenes.h"

namespace glc {
namespace {

using testing::lit_sphere_scene;
using testing::quad_scene;

using testing::difference;
using testing::Difference;
using testing::rendered;

// One draw per primitive type (spec 2.6.1) in a 3 x 2 grid, each vertex with its own colour and
// a tilted normal, lit by one directional light with colour material on the ambient and
// diffuse terms of both faces, so that any path that lost or shifted a per-vertex attribute
// shows.
Scene primitives_scene(ShadeModel shade) {
  Scene s;
  s.width = 48;
  s.height = 32;
  const Primitive kinds[] = {Primitive::triangles,    Primitive::triangle_strip,
                             Primitive::triangle_fan, Primitive::quads,
                             Primitive::quad_strip,   Primitive::polygon};
  for (int k = 0; k < 6; ++k) {
    Draw d;
    d.primitive = kinds[k];
    const glm::dvec2 centre(-2.0 / 3 + (2.0 / 3) * (k % 3), k < 3 ? -0.5 : 0.5);
    std::vector<glm::dvec2> at;  // in the cell, [-1, 1]^2
    switch (kinds[k]) {
      case Primitive::triangles:
        at = {{-1, -1}, {1, -1}, {0, 1}, {-1, 0.2}, {0.2, 0.9}, {-0.9, 1}};
        break;
      case Primitive::triangle_strip:
      case Primitive::quad_strip:
        at = {{-1, -1}, {-1, 1}, {0, -0.8}, {0, 0.8}, {1, -1}, {1, 1}};
        break;
      case Primitive::triangle_fan:
        at = {{0, 0}, {1, 0}, {0.5, 0.9}, {-0.5, 0.9}, {-1, 0}, {-0.5, -0.9}};
        break;
      case Primitive::quads:
        at = {{-1, -1}, {0, -1}, {0, 1}, {-1, 1}, {0.1, -1}, {1, -0.6}, {1, 0.6}, {0.1, 1}};
        break;
      case Primitive::polygon:
        for (int i = 0; i < 6; ++i)
          at.emplace_back(std::cos(i * std::numbers::pi / 3), std::sin(i * std::numbers::pi / 3));
        break;
    }
    for (std::size_t i = 0; i < at.size(); ++i) {
      const double t = static_cast<double>(i) / static_cast<double>(at.size());
      Vertex v;
      v.position = {centre.x + 0.3 * at[i].x, centre.y + 0.45 * at[i].y, 0, 1};
      v.normal = glm::dvec3(at[i].x * 0.6, at[i].y * 0.4, 1);
      v.color = {0.2 + 0.8 * t, 0.9 - 0.7 * t, 0.3 + 0.5 * ((i * 3) % 5) / 4.0, 1};
      d.vertices.push_back(v);
    }
    FixedFunctionState& st = d.state;
    st.enable.lighting = st.enable.normalize = st.enable.color_material = true;
    st.color_material = {Face::front_and_back, ColorMaterialMode::ambient_and_diffuse};
    st.shade_model = shade;
    st.lights[0].enabled = true;
    st.lights[0].position = {1, 1, 2, 0};
    st.front_material.specular = {0.5, 0.5, 0.5, 1};
    st.front_material.shininess = 16;
    s.draws.push_back(d);
  }
  return s;
}

// color_material/back_only as a Scene: two-sided lighting, colour material on the back face's
// diffuse only, c = (1, 0.6, 0.2) at every vertex, the left quad facing the viewer, the right one
// turned away. Spec 2.14.3: the back quad is 0.2*0.2 + c = (255, 163, 61).
Scene back_only_scene() {
  Scene s;
  s.width = 32;
  s.height = 16;
  for (const bool back : {false, true}) {
    Draw d;
    d.primitive = Primitive::quads;
    const double x0 = back ? 0.2 : -0.8, x1 = back ? 0.8 : -0.2;
    const double xs[4] = {x0, x1, x1, x0}, ys[4] = {-0.8, -0.8, 0.8, 0.8};
    for (int i = 0; i < 4; ++i) {
      const int k = back ? 3 - i : i;  // wound clockwise: facing away
      d.vertices.push_back(
          Vertex{{xs[k], ys[k], 0, 1}, {0, 0, back ? -1.0 : 1.0}, {1, 0.6, 0.2, 1}});
    }
    FixedFunctionState& st = d.state;
    st.enable.lighting = st.enable.depth_test = st.enable.color_material = true;
    st.color_material = {Face::back, ColorMaterialMode::diffuse};
    st.light_model.two_side = true;
    st.lights[0].enabled = true;
    s.draws.push_back(d);
  }
  return s;
}

// Smooth shading for all but the quads, whose split is left to the implementation (spec
// 3.5.1) and differs between the paths (below).
Scene smooth_but_quads_flat() {
  Scene s = primitives_scene(ShadeModel::smooth);
  for (Draw& d : s.draws)
    if (d.primitive == Primitive::quads) d.state.shade_model = ShadeModel::flat;
  return s;
}

using BackendMaker = std::function<std::unique_ptr<Backend>(SubmitPath)>;

std::vector<std::pair<std::string, BackendMaker>> llvmpipe_fixed_function() {
  return {{"osmesa", [](SubmitPath p) { return make_osmesa_backend(GalliumDriver::llvmpipe, p); }},
          {"egl", [](SubmitPath p) { return make_egl_backend(std::nullopt, p); }}};
}

TEST_CASE("every submit path renders what immediate mode renders on llvmpipe") {
  const std::vector<std::pair<std::string, Scene>> scenes = {
      {"lit sphere (8 lights, triangles)", lit_sphere_scene()},
      {"quad (triangle strip)", quad_scene({1, 1, 1}, {0.8, 0.5, 0.2, 1})},
      {"every primitive, smooth (quads flat)", smooth_but_quads_flat()},
      {"every primitive, flat", primitives_scene(ShadeModel::flat)}};
  for (const auto& [backend_name, make] : llvmpipe_fixed_function())
    for (const auto& [scene_name, scene] : scenes) {
      const Image immediate = rendered(*make(SubmitPath::immediate), scene);
      int drawn = 0;
      for (std::size_t p = 0; p < immediate.rgba8.size(); p += 4) drawn += immediate.rgba8[p + 3];
      CHECK(drawn > 0);
      for (const SubmitPathInfo& info : kSubmitPaths) {
        const auto backend = make(info.path);
        CHECK(backend->name() == submit_name({backend_name, info.path}));
        const Difference d = difference(immediate, rendered(*backend, scene));
        INFO(backend->name() << ", " << scene_name << ": " << d.pixels << " pixels differ, max "
                             << d.max << " LSB");
        CHECK(d.max == 0);
      }
    }
}

TEST_CASE("smooth quads: llvmpipe splits them along v0-v2 from glBegin and glDrawArrays only") {
  // Spec 3.5.1 lets a polygon of more than three vertices take any convex combination of its
  // vertices' colours. Mesa 22.3.6 llvmpipe splits a smooth quad along v0-v2 in immediate mode
  // and with glDrawArrays (as CoverageProfile::llvmpipe() models), but along v1-v3 with
  // glDrawElements and when it replays a display list. Measured on this scene: 166 pixels
  // differ by up to 66 LSB between the two splits.
  Scene scene = primitives_scene(ShadeModel::smooth);
  scene.draws = {scene.draws[3]};
  REQUIRE(scene.draws[0].primitive == Primitive::quads);
  const auto reference = [&](QuadDiagonal diagonal) {
    CoverageProfile profile = CoverageProfile::llvmpipe();
    profile.smooth_quad_diagonal = diagonal;
    return rendered(*make_reference_backend("reference", profile), scene);
  };
  const Image v0_v2 = reference(QuadDiagonal::v0_v2), v1_v3 = reference(QuadDiagonal::v1_v3);
  for (const auto& [backend_name, make] : llvmpipe_fixed_function())
    for (const SubmitPathInfo& info : kSubmitPaths) {
      const Image image = rendered(*make(info.path), scene);
      const bool along_v0_v2 =
          info.path == SubmitPath::immediate || info.path == SubmitPath::arrays;
      const Difference same = difference(along_v0_v2 ? v0_v2 : v1_v3, image);
      const Difference other = difference(along_v0_v2 ? v1_v3 : v0_v2, image);
      INFO(backend_name << "@" << info.name << ": " << same.pixels << " pixels differ, max "
                        << same.max << " LSB from the reference split along "
                        << (along_v0_v2 ? "v0-v2" : "v1-v3") << "; " << other.pixels
                        << " pixels, max " << other.max << " LSB from the other split");
      CHECK(same.max <= 1);
      CHECK(other.max > 32);
    }
}

TEST_CASE("back-only colour material: what each submit path gives on llvmpipe") {
  // The recorded deviation color_material/back_only (docs/mesa-notes.md "Known deviations"):
  // with a colour per vertex llvmpipe gets the back-only colour material wrong on every path,
  // immediate mode, arrays, buffer objects and display lists alike: the back quad comes out
  // (255, 255, 255) where spec 2.14.3 gives (255, 163, 61). The front quad is right (214).
  // This test fails when Mesa stops deviating on some path.
  const Scene scene = back_only_scene();
  for (const auto& [backend_name, make] : llvmpipe_fixed_function())
    for (const SubmitPathInfo& info : kSubmitPaths) {
      const Image image = rendered(*make(info.path), scene);
      const std::uint8_t* front = image.pixel(8, 8);
      const std::uint8_t* back = image.pixel(24, 8);
      INFO(backend_name << "@" << info.name << ": front (" << int(front[0]) << ", " << int(front[1])
                        << ", " << int(front[2]) << "), back (" << int(back[0]) << ", "
                        << int(back[1]) << ", " << int(back[2]) << ")");
      CHECK(std::vector<int>(front, front + 3) == std::vector<int>{214, 214, 214});
      CHECK(std::vector<int>(back, back + 3) == std::vector<int>{255, 255, 255});
    }
}

TEST_CASE("a value GL rejects is named on every submit path") {
  Scene scene = quad_scene({0, 0, 1}, {0.8, 0.8, 0.8, 1});
  scene.draws[0].state.front_material.shininess = 200;  // spec 2.14.1: [0, 128]
  for (const auto& [backend_name, make] : llvmpipe_fixed_function())
    for (const SubmitPathInfo& info : kSubmitPaths) {
      const auto backend = make(info.path);
      const RenderResult r = backend->render(scene);
      INFO(backend->name() << ": " << (r.failure ? r.failure->message : std::string("rendered")));
      REQUIRE(r.failure.has_value());
      CHECK(r.failure->kind == RenderFailure::Kind::gl_error);
      // Compiled into a display list, the call raises its error when glCallList executes it
      // (spec 5.4), so that path names the draw's glCallList.
      CHECK(r.failure->message == (info.path == SubmitPath::display_list
                                       ? "draw 0 glCallList: GL_INVALID_VALUE"
                                       : "glMaterialfv/glMaterialf(GL_FRONT): GL_INVALID_VALUE"));
      CHECK_FALSE(r.image.has_value());
    }
}

}  // namespace
}  // namespace glc
