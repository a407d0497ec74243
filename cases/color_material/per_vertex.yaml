# Proves colour material follows the colour of every vertex (spec 2.14.3: the material changes
# whenever the current colour does): vertices (0.5, 0, 0), (0, 0.5, 0), (0, 0, 0.5) lit head-on
# in the default mode become 1.2 c = 0.6 per vertex colour (153), interpolated between them.
description: Per-vertex colours drive ambient and diffuse through colour material.
lights:
  - index: 0
enable: [lighting, color_material]
draws:
  - primitive: triangles
    vertices:
      - {position: [-0.9, -0.9, 0], color: [0.5, 0, 0, 1]}
      - {position: [0.9, -0.9, 0], color: [0, 0.5, 0, 1]}
      - {position: [0, 0.9, 0], color: [0, 0, 0.5, 1]}
expect:
  probes:
    - at: [40, 30]
      rgba: [92, 29, 32, 255]
      why: >-
        X = -0.367, Y = -0.523: barycentrics (0.599, 0.191, 0.209) of 1.2c = 0.6 -> (91.7, 29.3,
        32.0)
    - at: [63, 90]
      rgba: [21, 20, 112, 255]
      why: >-
        X = -0.008, Y = 0.414: barycentrics (0.139, 0.131, 0.730) times 0.6 -> (21.3, 20.0, 111.7)
    - at: [70, 60]
      rgba: [32, 49, 72, 255]
      why: >-
        X = 0.102, Y = -0.055: barycentrics (0.209, 0.322, 0.470) times 0.6 -> (31.9, 49.2, 71.9)
