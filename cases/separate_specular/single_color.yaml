# Proves SINGLE_COLOR sums and clamps the specular term per vertex (spec 2.14.1, 2.14.6): the
# top vertex's 0.84 + 1 clamps to 1 before interpolation, the bottom vertices are 0.04, so the
# centroid is (1 + 0.08) / 3 = 0.36 (92), darker than separate_specular/separate_color's 163.
description: Single colour clamps diffuse plus specular per vertex; the centroid is 92.
light_model:
  color_control: single_color
lights:
  - index: 0
material:
  specular: [1, 1, 1, 1]
  shininess: 1
enable: [lighting]
draws:
  - primitive: triangles
    vertices:
      - {position: [0.9, -0.9, 0], normal: [1, 0, 0]}
      - {position: [0, 0.9, 0], normal: [0, 0, 1]}
      - {position: [-0.9, -0.9, 0], normal: [-1, 0, 0]}
