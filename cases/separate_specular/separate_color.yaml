# Proves SEPARATE_SPECULAR_COLOR keeps the specular term apart until after interpolation (spec
# 2.14.1, 3.9 colour sum): the top vertex faces the light, primary 0.84 and secondary 1, each
# clamped on its own; the bottom vertices (normals edge-on to the light) are 0.04 and 0. Summed
# per fragment, the centroid is 0.307 + 0.333 = 0.64 (163). Compare separate_specular/single_color.
description: Separate specular interpolates primary and specular apart; the centroid is 163.
light_model:
  color_control: separate_specular_color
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
