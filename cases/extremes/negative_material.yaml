# Proves negative material components are legal and subtract (spec 2.14.1: material colours
# have no range restriction, only the lit colour is clamped, 2.14.6): diffuse (-0.6, 0.8, 0.8)
# and ambient (-1, 0.2, 0.2) make red negative everywhere, so red clamps to 0 on the whole sphere
# while green and blue shade as usual; emission (0.3, 0, 0) does not lift red above 0 where the
# negative diffuse outweighs it.
description: Negative material diffuse and ambient clamp red to 0 on a lit sphere.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [0.3, 0.4, 0.87, 0]
material:
  ambient: [-1, 0.2, 0.2, 1]
  diffuse: [-0.6, 0.8, 0.8, 1]
  emission: [0.3, 0, 0, 1]
  specular: [0.5, 0.5, 0.5, 1]
  shininess: 30
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
