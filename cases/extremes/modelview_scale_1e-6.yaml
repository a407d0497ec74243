# Proves the vertex pipeline keeps its precision under a modelview scale of 1e-6 (spec 2.11.3): the
# sphere's positions are scaled by 1e-6, its normals by the inverse, and NORMALIZE restores them, so
# the picture equals basics/ambient_diffuse's, framed by an ortho volume scaled the same way.
description: A sphere scaled by 1e-6 with NORMALIZE looks like the unscaled sphere.
projection:
  ortho: {left: -1.25e-6, right: 1.25e-6, bottom: -1.25e-6, top: 1.25e-6,
          near: -2.0e-6, far: 2.0e-6}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test, normalize]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [1.0e-6, 1.0e-6, 1.0e-6]
expect:
  probes:
    - region: [0, 0, 9, 9]
      rgba: [0, 0, 0, 0]
      why: "outside the sphere: the clear colour (0,0,0,0)"
    - region: [49, 16, 60, 27]
      rgba: [10, 10, 10, 255]
      why: "n.VP <= 0 at every vertex: a_cm*a_cs = 0.2*0.2 = 0.04 -> 10"
    - at: [64, 64]
      rgb: [130, 130, 130]
      why: "NORMALIZE makes (M^-1)^T n (length 1/1e-6) unit again. Gouraud 0.929 of the pole, n.VP
        = 0.5774, and 0.071 of (0.138,0.138,0.981), 0.7255: 0.04 + 0.8*0.5878 = 0.5103 -> 130"
    - at: [93, 94]
      rgb: [214, 214, 214]
      why: "NORMALIZE makes (M^-1)^T n (length 1/1e-6) unit again. Gouraud 0.913 of
        (0.588,0.588,0.556) n.VP = 0.9997, 0.075 of (0.462,0.691,0.556) 0.9866, 0.012 of
        (0.393,0.588,0.707) 0.9745: 0.04 + 0.8*0.9984 = 0.8387 -> 214"
