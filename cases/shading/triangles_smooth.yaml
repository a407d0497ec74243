# Proves smooth shading of TRIANGLES interpolates the three vertex colours over each triangle
# (spec 2.14.7, 3.5.1): red, green, blue corners on the left, yellow, cyan, magenta on the right.
description: Smooth TRIANGLES, vertex colours interpolated over two triangles.
size: [64, 64]
shade_model: smooth
draws:
  - primitive: triangles
    vertices:
      - {position: [-0.9, -0.8, 0], color: [1, 0, 0, 1]}
      - {position: [-0.1, -0.8, 0], color: [0, 1, 0, 1]}
      - {position: [-0.5, 0.8, 0], color: [0, 0, 1, 1]}
      - {position: [0.1, -0.8, 0], color: [1, 1, 0, 1]}
      - {position: [0.9, -0.8, 0], color: [0, 1, 1, 1]}
      - {position: [0.5, 0.8, 0], color: [1, 0, 1, 1]}
