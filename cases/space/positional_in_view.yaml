# Proves a positional light in view space stays put in the world while the object moves (spec
# 2.14.1: the light's position is fixed at glLightfv time, before the draw's own transform): the
# light is at world (0, 0, 3), the sphere is translated to x = 1.5, so it is lit from its left.
description: A light fixed in the world lights a sphere moved to its right from the left.
projection:
  perspective: {fovy: 45, aspect: 1, near: 1, far: 20}
view:
  look_at: {eye: [0, 0, 8], center: [0, 0, 0], up: [0, 1, 0]}
lights:
  - index: 0
    position: [0, 0, 3, 1]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - translate: [1.5, 0, 0]
expect:
  probes:
    - at: [86, 64]
      rgb: [212, 212, 212]
      shading: vertex
      why: "light at eye (0,0,-5); vertices obj (-0.383,0,0.924), (-0.545,0.108,0.832),
        (-0.556,0,0.832) at eye V = n + (1.5,0,-8) have n.VP = 0.9949, 0.9746, 0.9841 (0.8359,
        0.8197, 0.8273); weights (0.5216, 0.2126, 0.2658): 0.8302 -> 212"
    - at: [96, 64]
      rgb: [177, 177, 177]
      shading: vertex
      why: "near the pole (0,0,1), eye V = (1.5,0,-7), VP = (-1.5,0,2)/2.5, n.VP = 0.8 (0.68);
        weight 0.819 on it, 0.1029 and 0.0781 on n.VP 0.881 (0.7448), 0.9015 (0.7612): 0.6930
        -> 177, darker to the right, away from the light"
    - {region: [0, 0, 64, 127], rgba: [0, 0, 0, 0], why: "left of the sphere (x 73..113): clear"}
    - {region: [0, 0, 127, 40], rgba: [0, 0, 0, 0], why: "below the sphere (y 44..84): clear"}
