#version 120
// Mistake (all_lights_enabled): all 8 lights are lit, whether they are enabled or not.
// Assignment 4: per-fragment lighting with OpenGL 2.1's whole lighting equation. The vertex
// shader only transforms: it hands the eye-space position and normal to the fragment shader,
// which does all of the lighting.

uniform bool glc_normalize;       // GL_NORMALIZE is on (set by the harness)
uniform bool glc_rescale_normal;  // GL_RESCALE_NORMAL is on

varying vec4 position_eye;
varying vec3 normal_eye;

void main() {
  position_eye = gl_ModelViewMatrix * gl_Vertex;

  // Normals go to eye space with the normal matrix (the inverse transpose of the modelview),
  // not the modelview itself, so they stay perpendicular under a non-uniform scale. Then the
  // GL's own rescale and normalize steps, done per vertex as the GL does them.
  vec3 n = gl_NormalMatrix * gl_Normal;
  if (glc_rescale_normal) n = gl_NormalScale * n;
  if (glc_normalize) n = normalize(n);
  normal_eye = n;

  gl_FrontColor = gl_Color;  // the colour used when lighting is off
  gl_BackColor = gl_Color;
  gl_Position = ftransform();  // the same transform as fixed function
}
