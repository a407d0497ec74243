# Proves the vertex pipeline keeps its precision under a modelview scale of 1e6 (spec 2.11.3): the
# sphere's positions are scaled by 1e6, its normals by the inverse, and NORMALIZE restores them, so
# the picture equals basics/ambient_diffuse's, framed by an ortho volume scaled the same way.
description: A sphere scaled by 1e6 with NORMALIZE looks like the unscaled sphere.
projection:
  ortho: {left: -1.25e+6, right: 1.25e+6, bottom: -1.25e+6, top: 1.25e+6,
          near: -2.0e+6, far: 2.0e+6}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test, normalize]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [1.0e+6, 1.0e+6, 1.0e+6]
