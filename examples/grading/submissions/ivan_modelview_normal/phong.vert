#version 120
// Mistake: modelview_normal (docs/mistakes.md): the normal is transformed by the modelview's upper
// 3x3 instead of gl_NormalMatrix, which is wrong under a non-uniform scale.
// Assignment 3: per-fragment Phong shading. The vertex shader hands the eye-space position and
// normal to the fragment shader, which does the lighting.

varying vec3 position_eye;
varying vec3 normal_eye;

void main() {
  position_eye = vec3(gl_ModelViewMatrix * gl_Vertex);
  normal_eye = mat3(gl_ModelViewMatrix) * gl_Normal;
  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
