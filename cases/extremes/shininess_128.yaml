# Proves shininess 128, the largest legal value (spec 2.14.1, table 2.8): (n . h)^128 falls to
# half 6 degrees from h, so on a 32x16 sphere the highlight covers a vertex or two; per-vertex
# lighting shows it as a small blurred spot, or misses it where no vertex is near h.
description: Shininess 128 leaves a tiny highlight on a sphere.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [0.5, 0.45, 1, 0]
material:
  diffuse: [0.2, 0.2, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 128
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
