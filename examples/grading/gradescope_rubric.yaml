# The Phong assignment of phong_rubric.yaml as a course grades it on Gradescope
# (README.md "Gradescope" and "Visibility"): the diffuse items show at once, the highlight
# after the due date, and the coarse-mesh item stays hidden: students see its name (the
# rubric's `name`, not the case's) and nothing else of it, while it counts in the score.
title: "Assignment 3: per-fragment Phong shading"
shaders: {vertex: phong.vert, fragment: phong.frag}
timeout: 10
expected: reference-phong
cases_root: ../../cases
visibility: visible
show_hidden_names: true
items:
  - case: basics/ambient_diffuse
    points: 2
  - case: directional/positional
    points: 2
  - case: basics/specular_32
    points: 3
    visibility: after_due_date
  - case: shading/coarse_phong
    name: "Per-fragment lighting on a coarse mesh"
    points: 3
    visibility: hidden
