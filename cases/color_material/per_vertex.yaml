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
