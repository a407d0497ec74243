# Assignment 3: per-fragment Phong shading of light 0 with OpenGL's lighting equation
# (spec 2.14.1: ambient, diffuse n . L, specular (n . h)^shininess with the half vector h).
# Every case is compared with the CPU reference's per-fragment (Phong) rendering.
title: "Assignment 3: per-fragment Phong shading"
shaders: {vertex: phong.vert, fragment: phong.frag}
timeout: 10          # seconds per render of a student's shaders; an endless loop is a timeout
expected: reference-phong
cases_root: ../../cases   # the repository's cases, found from wherever glconform runs
visibility: visible       # Gradescope's setting of every item that names none
items:
  - case: basics/ambient_diffuse     # diffuse only, a directional light
    points: 2
  - case: directional/positional     # diffuse only, a positional light
    points: 2
  - case: basics/specular_32         # the highlight
    points: 3
  - case: shading/coarse_phong       # per-fragment lighting on a coarse mesh
    points: 3
