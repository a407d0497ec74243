# Proves colour sums far above 1 clamp to 1 without overflow (spec 2.14.6): light colours of 1e6
# and a light-model ambient of 1e6 make every term 1e5 to 1e6, and the sum saturates to white
# wherever any term is positive; float holds 1e6 exactly, so float and double agree. Only the
# blue channel, whose material components are 0, stays 0.
description: Light colours of 1e6 saturate every lit pixel to (255, 255, 0).
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
light_model:
  ambient: [1.0e+6, 1.0e+6, 1.0e+6, 1]
lights:
  - index: 0
    ambient: [1.0e+6, 1.0e+6, 1.0e+6, 1]
    diffuse: [1.0e+6, 1.0e+6, 1.0e+6, 1]
    specular: [1.0e+6, 1.0e+6, 1.0e+6, 1]
    position: [0.3, 0.4, 0.87, 0]
material:
  ambient: [0.2, 0.1, 0, 1]
  diffuse: [0.8, 0.4, 0, 1]
  specular: [1, 1, 0, 1]
  shininess: 10
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
