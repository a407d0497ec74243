# Proves NORMALIZE undoes a modelview scale of 10 (spec 2.11.3): the normal matrix (inverse
# transpose) shrinks normals to length 0.1; normalizing restores unit length, so the picture
# equals basics/ambient_diffuse's. Compare normalize/scale_10_off.
description: A sphere scaled by 10 with NORMALIZE looks like the unscaled sphere.
projection:
  ortho: {left: -12.5, right: 12.5, bottom: -12.5, top: 12.5, near: -20, far: 20}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test, normalize]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [10, 10, 10]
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
      why: "NORMALIZE makes (M^-1)^T n (length 0.1) unit again. Gouraud 0.929 of the pole, n.VP =
        0.5774, and 0.071 of (0.138,0.138,0.981), 0.7255: 0.04 + 0.8*0.5878 = 0.5103 -> 130"
    - at: [93, 94]
      rgb: [214, 214, 214]
      why: "NORMALIZE makes (M^-1)^T n (length 0.1) unit again. Gouraud 0.913 of
        (0.588,0.588,0.556) n.VP = 0.9997, 0.075 of (0.462,0.691,0.556) 0.9866, 0.012 of
        (0.393,0.588,0.707) 0.9745: 0.04 + 0.8*0.9984 = 0.8387 -> 214"
