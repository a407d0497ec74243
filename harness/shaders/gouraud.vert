#version 120
// Per-vertex lighting: the fixed-function pipeline written out (spec 2.11.3, 2.14.1). Front and
// back colours are both computed; GL_VERTEX_PROGRAM_TWO_SIDE, enabled by the replay exactly
// when the light model is two-sided, makes GL pick the back ones for back-facing polygons.

void main() {
  gl_Position = ftransform();  // the same transform fixed function does, so coverage agrees
  if (!glc_lighting) {
    gl_FrontColor = gl_Color;
    gl_BackColor = gl_Color;
    gl_FrontSecondaryColor = vec4(0.0);
    gl_BackSecondaryColor = vec4(0.0);
    return;
  }
  vec4 V = gl_ModelViewMatrix * gl_Vertex;
  vec3 n = glc_eye_normal(gl_Normal);
  vec4 primary;
  vec4 secondary;
  glc_light(V, n, glc_material(false, gl_Color), primary, secondary);
  gl_FrontColor = primary;
  gl_FrontSecondaryColor = secondary;
  glc_light(V, -n, glc_material(true, gl_Color), primary, secondary);  // spec 2.14.1: n -> -n
  gl_BackColor = primary;
  gl_BackSecondaryColor = secondary;
}
