#include "reference_impl/vertex_stage.h"

namespace glc {

template <typename Real>
VertexTransform<Real> make_vertex_transform(const glm::dmat4& modelview,
                                            const glm::dmat4& projection, const Enables& enable) {
  VertexTransform<Real> vt;
  // Converted to Real before inverting, so the float instantiation computes in float throughout
  // as a float pipeline would.
  vt.eye_from_object = Transform<Real>(RMat4<Real>(modelview));
  vt.clip_from_eye = RMat4<Real>(projection);
  vt.rescale_normal = enable.rescale_normal;
  vt.normalize = enable.normalize;
  const Real third_row_length = glm::length(vt.eye_from_object.normal_matrix.inverse_transpose[2]);
  if (third_row_length > Real(0)) vt.rescale_factor = Real(1) / third_row_length;
  return vt;
}

template <typename Real>
RVec3<Real> eye_normal(const VertexTransform<Real>& vt, const RVec3<Real>& object_normal,
                       bool& undefined) {
  if (vt.eye_from_object.normal_matrix.singular) undefined = true;
  // The deliberate modelview_normal mistake applies M itself, as a student's shader may.
  RVec3<Real> n = vt.modelview_normal ? RMat3<Real>(vt.eye_from_object.m) * object_normal
                                      : vt.eye_from_object(Normal<Real>{object_normal}).n;
  if (vt.rescale_normal) n *= vt.rescale_factor;
  if (!vt.normalize) return n;
  const Real length = glm::length(n);
  if (!(length > Real(0)) || !std::isfinite(length)) {
    undefined = true;
    return RVec3<Real>(Real(0));
  }
  return n / length;
}

template <typename Real>
EyeVertex<Real> transform_vertex(const VertexTransform<Real>& vt, const Vertex& vertex) {
  EyeVertex<Real> out;
  out.eye_position = vt.eye_from_object(Point<Real>{RVec4<Real>(vertex.position)}).h;
  out.clip_position = vt.clip_from_eye * out.eye_position;
  out.eye_normal = eye_normal(vt, RVec3<Real>(vertex.normal), out.undefined);
  out.color = RVec4<Real>(vertex.color);
  return out;
}

#define GLC_INSTANTIATE_VERTEX_STAGE(Real)                                                         \
  template VertexTransform<Real> make_vertex_transform<Real>(const glm::dmat4&, const glm::dmat4&, \
                                                             const Enables&);                      \
  template RVec3<Real> eye_normal<Real>(const VertexTransform<Real>&, const RVec3<Real>&, bool&);  \
  template EyeVertex<Real> transform_vertex<Real>(const VertexTransform<Real>&, const Vertex&);

GLC_INSTANTIATE_VERTEX_STAGE(float)
GLC_INSTANTIATE_VERTEX_STAGE(double)

}  // namespace glc
