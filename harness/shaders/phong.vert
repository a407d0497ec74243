#version 120
// Per-fragment lighting: the vertex stage only transforms (spec 2.11.3); phong.frag lights.

varying vec4 glc_eye_position;
varying vec3 glc_eye_normal_v;

void main() {
  gl_Position = ftransform();
  glc_eye_position = gl_ModelViewMatrix * gl_Vertex;
  glc_eye_normal_v = glc_eye_normal(gl_Normal);
  gl_FrontColor = gl_Color;  // carries the current colour for GL_COLOR_MATERIAL
  gl_BackColor = gl_Color;
}
