# Proves that with lighting disabled a vertex takes the current colour unchanged (spec 2.14:
# "if lighting is disabled, the current color is used"). Expect (255, 153, 51) everywhere.
description: Lighting off; a full-screen quad shows its glColor (1, 0.6, 0.2) exactly.
size: [64, 64]
draws:
  - mesh: {grid: {n: 1, size: 2}}
    color: [1, 0.6, 0.2, 1]
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [255, 153, 51, 255]
      why: >-
        lighting off: the current colour (1, 0.6, 0.2, 1) -> (255, 153, 51, 255)
