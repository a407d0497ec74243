# Proves normals follow the inverse transpose under non-uniform scale (spec 2.11.3): an ellipsoid
# (sphere scaled 1.8, 0.9, 1) with NORMALIZE. Its normals tilt towards y, so the shading follows the
# ellipsoid's true surface; transforming normals by the modelview itself would tilt them towards x.
description: An ellipsoid from a non-uniformly scaled sphere, lit with inverse-transpose normals.
projection:
  ortho: {left: -2, right: 2, bottom: -2, top: 2, near: -2, far: 2}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test, normalize]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [1.8, 0.9, 1]
expect:
  probes:
    - region: [0, 0, 9, 9]
      rgba: [0, 0, 0, 0]
      why: "outside the ellipsoid (x <= 1.8, y <= 0.9): the clear colour (0,0,0,0)"
    - region: [118, 118, 127, 127]
      rgba: [0, 0, 0, 0]
      why: "outside the ellipsoid: the clear colour (0,0,0,0)"
    - region: [49, 37, 55, 43]
      rgba: [10, 10, 10, 255]
      why: "n.VP <= 0 at every vertex: a_cm*a_cs = 0.2*0.2 = 0.04 -> 10"
    - at: [64, 63]
      rgb: [126, 126, 126]
      why: "n = normalize(nx/1.8, ny/0.9, nz); Gouraud 0.900 of the pole n.VP = 0.5774, 0.064 of
        (0.075,-0.180,0.981) 0.4737, 0.036 of (0.108,-0.162,0.981) 0.4974: 0.04 + 0.8*0.5679 =
        0.4943 -> 126"
    - at: [92, 79]
      rgb: [203, 203, 203]
      why: "(0.5,0.5,0.707) gets n = (0.278,0.556,0.707)/0.941, n.VP = 0.9450; Gouraud 0.566 of
        it, 0.212 of (0.588,0.588,0.556) 0.9660, 0.222 of (0.393,0.588,0.707) 0.9233: 0.04 +
        0.8*0.9447 = 0.7957 -> 203 (normals by M itself: 208)"
