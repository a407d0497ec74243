# Proves a zero-length normal without NORMALIZE is legal and well defined (spec 2.14.1): n . VP = 0,
# so f = 0 and neither diffuse nor specular contribute; the light's ambient remains:
# 0.04 + 0.2 * 0.5 = 0.14 (36) everywhere.
description: A zero normal without NORMALIZE leaves only the ambient terms (36).
size: [64, 64]
lights:
  - index: 0
    ambient: [0.5, 0.5, 0.5, 1]
material:
  specular: [1, 1, 1, 1]
enable: [lighting]
draws:
  - primitive: quads
    vertices:
      - {position: [-1, -1, 0], normal: [0, 0, 0]}
      - {position: [1, -1, 0]}
      - {position: [1, 1, 0]}
      - {position: [-1, 1, 0]}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [36, 36, 36, 255]
      why: "n = 0: n.VP = 0, f = 0: a_cm*a_cs + a_cm*a_cl = 0.04 + 0.2*0.5 = 0.14 -> 36"
