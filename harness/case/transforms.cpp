#include "harness/case/transforms.h"

#include <glm/gtc/matrix_transform.hpp>

#include "harness/case/reading.h"

namespace glc {
namespace {

struct Planes {
  double left, right, bottom, top, near, far;
};

Planes planes_of(const YAML::Node& n) {
  return {number_of(n["left"]), number_of(n["right"]), number_of(n["bottom"]),
          number_of(n["top"]),  number_of(n["near"]),  number_of(n["far"])};
}

// glOrtho and glFrustum raise INVALID_VALUE when l = r, b = t or n = f (section 2.11.2).
void check_planes(const YAML::Node& n, const Planes& p, const char* call, const std::string& f) {
  if (p.left == p.right)
    fail_at(f, n["right"], std::string(call) + ": left and right must differ (GL_INVALID_VALUE)");
  if (p.bottom == p.top)
    fail_at(f, n["top"], std::string(call) + ": bottom and top must differ (GL_INVALID_VALUE)");
  if (p.near == p.far)
    fail_at(f, n["far"], std::string(call) + ": near and far must differ (GL_INVALID_VALUE)");
}

// gluPerspective (GLU 1.3, 4.2): f = cot(fovy / 2), the matrix of glFrustum's symmetric case.
glm::dmat4 perspective(const YAML::Node& n, double default_aspect, const std::string& file) {
  const double near = number_of(n["near"]);
  const double far = number_of(n["far"]);
  if (far == near) fail_at(file, n["far"], "perspective: far must differ from near");
  const double aspect = value_or(n, "aspect", default_aspect, number_of);
  return glm::perspective(glm::radians(number_of(n["fovy"])), aspect, near, far);
}

glm::dmat4 look_at(const YAML::Node& n, const std::string& file) {
  const glm::dvec3 eye = vec3_of(n["eye"]);
  const glm::dvec3 center = vec3_of(n["center"]);
  const glm::dvec3 up = value_or(n, "up", glm::dvec3{0, 1, 0}, vec3_of);
  if (eye == center) fail_at(file, n["center"], "look_at: center must differ from eye");
  if (glm::length(glm::cross(center - eye, up)) == 0.0)
    fail_at(file, n["up"] ? n["up"] : n["center"],
            "look_at: up must not be parallel to the line of sight (center - eye)");
  return glm::lookAt(eye, center, up);
}

// glRotate (section 2.11.2): angle in degrees about the normalized axis.
glm::dmat4 rotate(glm::dmat4 m, const YAML::Node& n, const std::string& file) {
  const glm::dvec3 axis = vec3_of(n["axis"]);
  if (axis == glm::dvec3{0, 0, 0}) fail_at(file, n["axis"], "rotate: axis must not be zero");
  return glm::rotate(m, glm::radians(number_of(n["angle"])), glm::normalize(axis));
}

glm::dmat4 apply_step(glm::dmat4 m, const YAML::Node& step, const std::string& file) {
  if (step["translate"]) return glm::translate(m, vec3_of(step["translate"]));
  if (step["scale"]) return glm::scale(m, vec3_of(step["scale"]));
  if (step["rotate"]) return rotate(m, step["rotate"], file);
  return m * matrix_of(step["matrix"]);
}

}  // namespace

glm::dmat4 projection_matrix(const YAML::Node& projection, double default_aspect,
                             const std::string& file) {
  if (const YAML::Node n = projection["perspective"]) return perspective(n, default_aspect, file);
  if (const YAML::Node n = projection["ortho"]) {
    const Planes p = planes_of(n);
    check_planes(n, p, "ortho", file);
    return glm::ortho(p.left, p.right, p.bottom, p.top, p.near, p.far);
  }
  if (const YAML::Node n = projection["frustum"]) {
    const Planes p = planes_of(n);
    check_planes(n, p, "frustum", file);
    return glm::frustum(p.left, p.right, p.bottom, p.top, p.near, p.far);
  }
  return matrix_of(projection["matrix"]);
}

glm::dmat4 view_matrix(const YAML::Node& view, const std::string& file) {
  if (view.IsSequence()) return apply_transforms(glm::dmat4{1.0}, view, file);
  if (const YAML::Node n = view["look_at"]) return look_at(n, file);
  return matrix_of(view["matrix"]);
}

glm::dmat4 apply_transforms(glm::dmat4 m, const YAML::Node& steps, const std::string& file) {
  for (const YAML::Node& step : steps) m = apply_step(m, step, file);
  return m;
}

}  // namespace glc
