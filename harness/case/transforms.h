// The matrices of `projection`, `view` and `transform` (OpenGL 2.1 section 2.11.2, GLU 1.3
// sections 4.1-4.2). Values GL rejects are reported at the offending key.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>
#include <glm/glm.hpp>

namespace glc {

// clip_from_eye. default_aspect is used when a perspective omits `aspect`.
glm::dmat4 projection_matrix(const YAML::Node& projection, double default_aspect,
                             const std::string& file);

// The modelview current when lights are specified: look_at, a matrix, or a transform list.
glm::dmat4 view_matrix(const YAML::Node& view, const std::string& file);

// m post-multiplied by each step in order, as glTranslate/glRotate/glScale/glMultMatrix do.
glm::dmat4 apply_transforms(glm::dmat4 m, const YAML::Node& steps, const std::string& file);

}  // namespace glc
