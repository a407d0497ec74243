// The vertex stage of OpenGL 2.1 (spec 2.11 and 2.11.3): object coordinates to eye and clip
// coordinates, and the normal to eye coordinates with GL_RESCALE_NORMAL and GL_NORMALIZE.
#pragma once

#include "reference_impl/geometry.h"
#include "reference_impl/shading_interface.h"
#include "scene/scene.h"

namespace glc {

// Per-draw part of the vertex stage, computed once.
template <typename Real>
struct VertexTransform {
  Transform<Real> eye_from_object;
  RMat4<Real> clip_from_eye{Real(1)};
  bool rescale_normal = false;
  bool normalize = false;
  // Spec 2.11.3: f = 1 / sqrt(m31^2 + m32^2 + m33^2), m3j the third row of M^-1, M the
  // modelview's upper-left 3x3. The third row of M^-1 is the third column of (M^-1)^T.
  Real rescale_factor = Real(1);
  // The deliberate modelview_normal mistake (deliberate_mistakes.h): not GL.
  bool modelview_normal = false;
};

template <typename Real>
VertexTransform<Real> make_vertex_transform(const glm::dmat4& modelview,
                                            const glm::dmat4& projection, const Enables& enable);

// Spec 2.11.3: n' = n M^-1, then n' scaled by f under GL_RESCALE_NORMAL, then divided by its
// length under GL_NORMALIZE; with neither, a non-unit normal is left as it is. The spec leaves
// normalizing a zero-length normal undefined; the defined value here is the zero normal (no
// diffuse, no specular), and the result is flagged.
template <typename Real>
RVec3<Real> eye_normal(const VertexTransform<Real>& vt, const RVec3<Real>& object_normal,
                       bool& undefined);

template <typename Real>
EyeVertex<Real> transform_vertex(const VertexTransform<Real>& vt, const Vertex& vertex);

}  // namespace glc
