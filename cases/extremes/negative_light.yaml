# Proves negative light colours are legal and subtract (spec 2.14.1: colour parameters have no
# range restriction): light 1 with diffuse -1 from the left darkens the left of a sphere lit by
# light 0 from the front; beyond about 45 degrees left the sum is negative and the clamp (spec
# 2.14.6) makes it black. The right half, which light 1 does not reach, is unchanged.
description: A light with negative diffuse darkens the left of a sphere to black.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
  - index: 1
    diffuse: [-1, -1, -1, 1]
    position: [-1, 0, 0, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
