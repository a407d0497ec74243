# Proves eight lights with distinct colours and directions each land where their direction says
# (spec 2.14.1): six around the rim, one from the front, one (light 7, positional) close in front.
description: Eight coloured lights from eight directions on one sphere.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - {index: 0, diffuse: [0.6, 0, 0, 1], position: [1, 0, 0.3, 0]}
  - {index: 1, diffuse: [0, 0.6, 0, 1], position: [0.5, 0.87, 0.3, 0]}
  - {index: 2, diffuse: [0, 0, 0.6, 1], position: [-0.5, 0.87, 0.3, 0]}
  - {index: 3, diffuse: [0.6, 0.6, 0, 1], position: [-1, 0, 0.3, 0]}
  - {index: 4, diffuse: [0.6, 0, 0.6, 1], position: [-0.5, -0.87, 0.3, 0]}
  - {index: 5, diffuse: [0, 0.6, 0.6, 1], position: [0.5, -0.87, 0.3, 0]}
  - {index: 6, diffuse: [0.2, 0.2, 0.2, 1], position: [0, 0, 1, 0]}
  - {index: 7, diffuse: [0.4, 0.4, 0.4, 1], position: [0, 0, 1.5, 1]}
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - region: [0, 0, 9, 9]
      rgba: [0, 0, 0, 0]
      why: "outside the sphere: the clear colour (0,0,0,0)"
    - at: [38, 89]
      rgb: [131, 174, 152]
      why: "Gouraud 0.982 of (-0.5,0.5,0.707), 0.018 of (-0.393,0.393,0.831); at the first, n.VP
        of lights 1..7: 0.379, 0.857, 0.682, 0.026, 0, 0.707, 0.057 (light 7: d = 1.062), light 0:
        0; R = 0.04 + 0.8*(0.6*(0.682+0.026) + 0.2*0.707 + 0.4*0.057) = 0.511, G 0.681, B 0.595;
        the other vertex (0.607, 0.740, 0.673) -> (131, 174, 152)"
