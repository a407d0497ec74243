#version 120
// Mistake: none in this file; see phong.frag.
// Assignment 3: per-fragment Phong shading. The vertex shader hands the eye-space position and
// normal to the fragment shader, which does the lighting.

varying vec3 position_eye;
varying vec3 normal_eye;

void main() {
  position_eye = vec3(gl_ModelViewMatrix * gl_Vertex);
  normal_eye = gl_NormalMatrix * gl_Normal;
  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
