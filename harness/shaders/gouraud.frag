#version 120
// The colour sum of spec 3.9: primary plus the secondary's RGB, clamped.

void main() {
  gl_FragColor = clamp(gl_Color + vec4(gl_SecondaryColor.rgb, 0.0), 0.0, 1.0);
}
