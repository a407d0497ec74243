// The vertex stage (spec 2.11, 2.11.3) against hand-derived positions and normals.
#include <cmath>

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "reference_impl/lighting_test_scene.h"
#include "reference_impl/vertex_stage.h"

namespace glc {
namespace {

using test::kExact;

EyeVertex<double> transformed(const glm::dmat4& modelview, const Enables& enable, glm::dvec3 normal,
                              glm::dvec4 position = {0, 0, 0, 1},
                              const glm::dmat4& projection = glm::dmat4(1.0)) {
  Vertex v;
  v.position = position;
  v.normal = normal;
  return transform_vertex(make_vertex_transform<double>(modelview, projection, enable), v);
}

TEST_CASE("positions go through the modelview, then the projection", "[vertex]") {
  const glm::dmat4 modelview = glm::translate(glm::dmat4(1.0), {1, 2, 3});
  const glm::dmat4 projection = glm::scale(glm::dmat4(1.0), {2, 2, 2});
  const EyeVertex<double> v = transformed(modelview, {}, {0, 0, 1}, {1, 1, 1, 1}, projection);
  // Spec 2.11: eye = M p = (2, 3, 4, 1); clip = P eye = (4, 6, 8, 1).
  GLC_CHECK_COLOR(v.eye_position, glm::dvec4(2, 3, 4, 1), kExact, "2.11");
  GLC_CHECK_COLOR(v.clip_position, glm::dvec4(4, 6, 8, 1), kExact, "2.11");
}

TEST_CASE("the normal matrix is the inverse transpose under non-uniform scale", "[vertex]") {
  // The plane x + y = 0 has normal (1, 1, 0)/sqrt 2. Scaled by (2, 1, 1) its points (t, -t, z)
  // become (2t, -t, z), a plane with normal along (1, 2, 0). Spec 2.11.3: n' = n M^-1 with
  // M^-1 = diag(1/2, 1, 1) gives (1/2, 1, 0)/sqrt 2, along (1, 2, 0); M n would give (2, 1, 0).
  const glm::dmat4 modelview = glm::scale(glm::dmat4(1.0), {2, 1, 1});
  const double r = 1 / std::sqrt(2.0);
  const EyeVertex<double> plain = transformed(modelview, {}, {r, r, 0});
  GLC_CHECK_COLOR(glm::dvec4(plain.eye_normal, 0), glm::dvec4(0.5 * r, r, 0, 0), kExact,
                  "2.11.3 (no normalize: length left as it is)");
  Enables normalize;
  normalize.normalize = true;
  const EyeVertex<double> unit = transformed(modelview, normalize, {r, r, 0});
  const double s = 1 / std::sqrt(5.0);
  GLC_CHECK_COLOR(glm::dvec4(unit.eye_normal, 0), glm::dvec4(s, 2 * s, 0, 0), kExact,
                  "2.11.3 (normalize)");
  // Still perpendicular to the transformed tangent M (1, -1, 0) = (2, -1, 0).
  GLC_CHECK_VALUE(glm::dot(unit.eye_normal, glm::dvec3(2, -1, 0)), 0.0, kExact, "2.11.3");
}

TEST_CASE("NORMALIZE and RESCALE_NORMAL under uniform scale 10 and 0.01", "[vertex]") {
  for (double scale : {10.0, 0.01}) {
    INFO("uniform scale " << scale);
    const glm::dmat4 modelview = glm::scale(glm::dmat4(1.0), {scale, scale, scale});
    const glm::dvec3 n(0, 0.6, 0.8);
    // Neither: n M^-1 = n / scale, length 1/scale (spec 2.11.3 leaves it alone).
    const EyeVertex<double> neither = transformed(modelview, {}, n);
    GLC_CHECK_VALUE(glm::length(neither.eye_normal), 1 / scale, kExact / scale, "2.11.3");
    // Rescale: f = 1/sqrt(m31^2 + m32^2 + m33^2) = 1/(1/scale) = scale, so n comes back unit.
    Enables rescale;
    rescale.rescale_normal = true;
    const EyeVertex<double> rescaled = transformed(modelview, rescale, n);
    GLC_CHECK_COLOR(glm::dvec4(rescaled.eye_normal, 0), glm::dvec4(n, 0), kExact,
                    "2.11.3 RESCALE_NORMAL");
    Enables normalize;
    normalize.normalize = true;
    const EyeVertex<double> normalized = transformed(modelview, normalize, n);
    GLC_CHECK_COLOR(glm::dvec4(normalized.eye_normal, 0), glm::dvec4(n, 0), kExact,
                    "2.11.3 NORMALIZE");
    // A non-unit normal: rescaling keeps its length (2), normalizing makes it 1.
    const glm::dvec3 long_normal(0, 0, 2);
    GLC_CHECK_VALUE(glm::length(transformed(modelview, rescale, long_normal).eye_normal), 2.0,
                    kExact, "2.11.3 RESCALE_NORMAL keeps the specified length");
    GLC_CHECK_VALUE(glm::length(transformed(modelview, normalize, long_normal).eye_normal), 1.0,
                    kExact, "2.11.3 NORMALIZE");
  }
}

TEST_CASE("RESCALE_NORMAL's factor reads the third row of the inverse", "[vertex]") {
  // M = diag(2, 4, 5): M^-1 = diag(1/2, 1/4, 1/5), third row (0, 0, 1/5), f = 5. A normal
  // (1, 0, 0) becomes (1/2, 0, 0) * 5 = (2.5, 0, 0): rescaling is exact only for uniform scale.
  const glm::dmat4 modelview = glm::scale(glm::dmat4(1.0), {2, 4, 5});
  Enables rescale;
  rescale.rescale_normal = true;
  GLC_CHECK_COLOR(glm::dvec4(transformed(modelview, rescale, {1, 0, 0}).eye_normal, 0),
                  glm::dvec4(2.5, 0, 0, 0), kExact, "2.11.3");
  GLC_CHECK_COLOR(glm::dvec4(transformed(modelview, rescale, {0, 0, 1}).eye_normal, 0),
                  glm::dvec4(0, 0, 1, 0), kExact, "2.11.3");
}

TEST_CASE("a rotation moves the normal with the surface", "[vertex]") {
  const glm::dmat4 modelview = glm::rotate(glm::dmat4(1.0), glm::radians(90.0), {0, 1, 0});
  // Rotating +z by 90 degrees about +y gives +x.
  GLC_CHECK_COLOR(glm::dvec4(transformed(modelview, {}, {0, 0, 1}).eye_normal, 0),
                  glm::dvec4(1, 0, 0, 0), kExact, "2.11.3");
}

TEST_CASE("a zero-length normal under NORMALIZE is flagged and stays finite", "[vertex]") {
  Enables normalize;
  normalize.normalize = true;
  const EyeVertex<double> v = transformed(glm::dmat4(1.0), normalize, {0, 0, 0});
  CHECK(v.undefined);
  GLC_CHECK_COLOR(glm::dvec4(v.eye_normal, 0), glm::dvec4(0), 0.0,
                  "2.11.3 (undefined; the zero normal is chosen)");
  // Without NORMALIZE a zero normal is simply zero, a defined value.
  CHECK_FALSE(transformed(glm::dmat4(1.0), {}, {0, 0, 0}).undefined);
}

TEST_CASE("a singular modelview is flagged and gives finite normals", "[vertex]") {
  const glm::dmat4 flatten = glm::scale(glm::dmat4(1.0), {1, 1, 0});
  Enables normalize;
  normalize.normalize = true;
  const EyeVertex<double> v = transformed(flatten, normalize, {0, 0, 1});
  CHECK(v.undefined);
  // The cofactor matrix maps (0, 0, 1) to (0, 0, 1) here: the flattened surface faces +z.
  GLC_CHECK_COLOR(glm::dvec4(v.eye_normal, 0), glm::dvec4(0, 0, 1, 0), kExact, "2.11.3");
}

TEST_CASE("the float vertex stage agrees with the double one", "[vertex]") {
  const glm::dmat4 modelview =
      glm::rotate(glm::scale(glm::dmat4(1.0), {3, 0.5, 2}), 0.7, glm::dvec3(1, 2, 3));
  Enables normalize;
  normalize.normalize = true;
  Vertex v;
  v.position = {0.3, -1.2, 2.5, 1};
  v.normal = {0.2, 0.9, -0.4};
  const glm::dmat4 identity(1.0);
  const auto d = transform_vertex(make_vertex_transform<double>(modelview, identity, normalize), v);
  const auto f = transform_vertex(make_vertex_transform<float>(modelview, identity, normalize), v);
  // Float carries 24 bits: a few ulp of values of order 1 is about 1e-6.
  GLC_CHECK_COLOR(glm::dvec4(f.eye_normal, 0), glm::dvec4(d.eye_normal, 0), 1e-6, "2.11.3");
  GLC_CHECK_COLOR(glm::dvec4(f.eye_position), d.eye_position, 1e-5, "2.11");
}

}  // namespace
}  // namespace glc
