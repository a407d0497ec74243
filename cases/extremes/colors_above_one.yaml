# Proves colours far above 1 are clamped per channel after lighting, per vertex (spec 2.14.6): a
# light of diffuse (4, 2, 1) and specular 3 on the default material. Red saturates wherever
# n . VP > 0.3, green where n . VP > 0.6, blue never from diffuse alone; the highlight is white.
# Clamping is per channel, so hues shift instead of the colour being scaled down.
description: A light of intensity (4, 2, 1) saturates each channel separately.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    diffuse: [4, 2, 1, 1]
    specular: [3, 3, 3, 1]
    position: [1, 0.9, 1.1, 0]
material:
  specular: [1, 1, 1, 1]
  shininess: 16
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
