# Proves culling works on a closed lit mesh (spec 3.5.1): culling front faces of a sphere removes
# its near half and shows the inside of the far half, lit one-sided with its outward normals,
# which all point away from the light at +z: a uniform ambient disc (10).
description: A sphere with its front faces culled shows its dark inside.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
enable: [lighting, depth_test, cull_face]
cull_face: front
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere: the clear colour"}
    - region: [30, 30, 97, 97]
      rgba: [10, 10, 10, 255]
      why: >-
        far half, outward normals have n_z <= 0, n.VP <= 0: 0.2*0.2 = 0.04 -> 10 (10.2)
