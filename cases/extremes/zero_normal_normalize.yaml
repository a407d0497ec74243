# Probes a zero-length normal with NORMALIZE (spec 2.11.3): normalizing divides by a zero length,
# which the spec leaves undefined; the case checks the result is a finite, uniform colour, the
# same on every vertex. Compare extremes/zero_normal, where the same quad is well defined (36).
description: A zero normal with NORMALIZE enabled; the spec leaves the result undefined.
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
      - {position: [-1, -1, 0], normal: [0, 0, 0]}
      - {position: [1, -1, 0]}
      - {position: [1, 1, 0]}
      - {position: [-1, 1, 0]}
