# Proves that the contributions of several lights add (the sum over i in spec 2.14.1): red from
# the left, green from above, blue from the right; where two lights reach, the colours mix.
description: Three coloured directional lights on one sphere add up channel by channel.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    diffuse: [1, 0, 0, 1]
    position: [-1, 0, 0.5, 0]
  - index: 1
    diffuse: [0, 1, 0, 1]
    position: [0, 1, 0.5, 0]
  - index: 2
    diffuse: [0, 0, 1, 1]
    position: [1, 0, 0.5, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
