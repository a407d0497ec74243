# Proves Gouraud shading is per-vertex lighting interpolated (spec 2.14.1, 3.5.1): on a coarse
# 12x6 sphere the diffuse shading shows Mach bands along the edges and the highlight, which falls
# between vertices, is smeared or missed. Compare shading/coarse_phong.
description: A coarse lit sphere, Gouraud shaded, with Mach bands and a missed highlight.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [0.3, 0.4, 1, 0]
material:
  diffuse: [0.2, 0.3, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 32
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 12, stacks: 6}}
