# Proves Gouraud shading is per-vertex lighting interpolated (spec 2.14.1, 3.5.1): on a coarse
# 12x6 sphere (vertices every 30 degrees) the diffuse shading shows Mach bands along the edges.
# The light is placed so that h points at the middle of a cell, 21 degrees from its four corners:
# (n . h)^32 is 0.11 at the nearest vertices, so Gouraud shows a tenth of the highlight. Compare
# shading/coarse_phong.
description: A coarse lit sphere, Gouraud shaded, with Mach bands and a missed highlight.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [0.4665, 0.483, 0.741, 0]
material:
  diffuse: [0.2, 0.3, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 32
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 12, stacks: 6}}
    transform:
      - rotate: {angle: -90, axis: [1, 0, 0]}
