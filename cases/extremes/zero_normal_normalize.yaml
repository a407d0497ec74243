# Probes a zero-length normal with NORMALIZE (spec 2.11.3): normalizing divides by a zero length,
# which the spec leaves undefined, so the left quad's colour is whatever the implementation makes
# of 0/0. The right quad, drawn in the same glBegin with unit normals, must still be exact:
# 0.04 + 0.1 + 0.8 + 1 saturates to 255. Compare extremes/zero_normal, defined without NORMALIZE.
description: Zero normals with NORMALIZE are undefined; unit normals next to them stay exact (255).
size: [64, 64]
lights:
  - index: 0
    ambient: [0.5, 0.5, 0.5, 1]
material:
  specular: [1, 1, 1, 1]
enable: [lighting, normalize]
draws:
  - primitive: quads
    vertices:
      - {position: [-0.9, -0.4, 0], normal: [0, 0, 0]}
      - {position: [-0.1, -0.4, 0]}
      - {position: [-0.1, 0.4, 0]}
      - {position: [-0.9, 0.4, 0]}
      - {position: [0.1, -0.4, 0], normal: [0, 0, 1]}
      - {position: [0.9, -0.4, 0]}
      - {position: [0.9, 0.4, 0]}
      - {position: [0.1, 0.4, 0]}
expect:
  probes:
    - region: [36, 20, 59, 43]
      rgba: [255, 255, 255, 255]
      why: "right quad, n = (0,0,1) = VP = h: 0.04 + 0.2*0.5 + 0.8*1 + 1^0*1*1 = 1.94 -> 255"
    - region: [30, 20, 33, 43]
      rgba: [0, 0, 0, 0]
      why: "between the quads (x in -0.1..0.1): the clear colour (0,0,0,0)"
    - region: [0, 0, 63, 15]
      rgba: [0, 0, 0, 0]
      why: "below the quads (y < -0.4): the clear colour (0,0,0,0)"
    - region: [0, 48, 63, 63]
      rgba: [0, 0, 0, 0]
      why: "above the quads (y > 0.4): the clear colour (0,0,0,0)"
