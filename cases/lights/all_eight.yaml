# Proves all eight lights are evaluated together (sum over i = 0..7, spec 2.14.1): each light gives
# diffuse 0.125 head-on, so together they equal one white light: 0.04 + 0.8 = 0.84 (214). Any one
# light missing leaves 0.74 (189).
description: Eight lights of diffuse 0.125 together light a quad like one white light (214).
size: [64, 64]
lights:
  - {index: 0, diffuse: [0.125, 0.125, 0.125, 1]}
  - {index: 1, diffuse: [0.125, 0.125, 0.125, 1]}
  - {index: 2, diffuse: [0.125, 0.125, 0.125, 1]}
  - {index: 3, diffuse: [0.125, 0.125, 0.125, 1]}
  - {index: 4, diffuse: [0.125, 0.125, 0.125, 1]}
  - {index: 5, diffuse: [0.125, 0.125, 0.125, 1]}
  - {index: 6, diffuse: [0.125, 0.125, 0.125, 1]}
  - {index: 7, diffuse: [0.125, 0.125, 0.125, 1]}
enable: [lighting]
draws:
  - mesh: {grid: {n: 1, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [214, 214, 214, 255]
      why: "eight lights from (0,0,1), n.VP = 1: 0.04 + 8*0.8*0.125 = 0.84 -> 214 (one missing:
        0.74 -> 189)"
