#version 120
// Per-fragment lighting with the whole fixed-function equation of spec 2.14.1: the interpolated
// normal is renormalized, the back face (two-sided light model) is told by gl_FrontFacing.

varying vec4 glc_eye_position;
varying vec3 glc_eye_normal_v;

void main() {
  if (!glc_lighting) {
    gl_FragColor = gl_Color;
    return;
  }
  vec3 n = normalize(glc_eye_normal_v);
  bool back = glc_two_side && !gl_FrontFacing;
  vec4 primary;
  vec4 secondary;
  glc_light(glc_eye_position, back ? -n : n, glc_material(back, gl_Color), primary, secondary);
  gl_FragColor = clamp(primary + vec4(secondary.rgb, 0.0), 0.0, 1.0);  // colour sum, spec 3.9
}
