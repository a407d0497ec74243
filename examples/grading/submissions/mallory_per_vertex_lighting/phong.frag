#version 120
// Mistake: see phong.vert (per_vertex_lighting): the fragment shader only passes the
// interpolated colour on.

varying vec4 color;

void main() { gl_FragColor = color; }
