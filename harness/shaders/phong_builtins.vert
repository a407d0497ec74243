#version 120
// Per-fragment lighting through GLSL 1.20's built-in uniforms, as course code and the classic
// Blinn-Phong tutorials write it: the vertex stage only transforms (spec 2.11.3) and
// phong_builtins.frag lights. Standalone: ff_lighting.glsl is not inserted.

uniform bool glc_normalize;       // GL_NORMALIZE
uniform bool glc_rescale_normal;  // GL_RESCALE_NORMAL

varying vec4 glc_eye_position;
varying vec3 glc_eye_normal_v;

void main() {
  gl_Position = ftransform();  // the same transform fixed function does, so coverage agrees
  glc_eye_position = gl_ModelViewMatrix * gl_Vertex;
  // Spec 2.11.3: n' = (normal matrix) n, then scaled by f under GL_RESCALE_NORMAL (GLSL 1.20
  // 7.5: gl_NormalScale is that f) and/or normalized.
  vec3 n = gl_NormalMatrix * gl_Normal;
  if (glc_rescale_normal) n = gl_NormalScale * n;
  if (glc_normalize) n = normalize(n);
  glc_eye_normal_v = n;
  gl_FrontColor = gl_Color;  // carries the current colour for GL_COLOR_MATERIAL
  gl_BackColor = gl_Color;
}
