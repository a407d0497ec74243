# Proves two-sided lighting on a closed mesh seen from inside (spec 2.14.1, 3.5.1): the near half
# of a sphere is clipped away by the near plane, so the inside of the far half shows its back
# faces, lit green by the back material with the negated (inward) normals; without two-sided
# lighting they would be dark.
description: The inside of a sphere cut open by the near plane, lit by the back material.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: 0, far: 2}
light_model:
  two_side: true
lights:
  - index: 0
material:
  front: {diffuse: [0.8, 0, 0, 1]}
  back: {diffuse: [0, 0.8, 0, 1]}
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - region: [63, 63, 64, 64]
      rgba: [10, 214, 10, 255]
      why: "back faces of the far half: back material, inward normal -p; at the pole (0,0,-1)
        n.VP = 1: (0.04, 0.04 + 0.8*1, 0.04); the ring 11.25 deg away gives 0.8246 green; weights
        0.9292, 0.0708: green 0.8389 -> 214 (per fragment n_z = 0.9999: 0.8399 -> 214), red
        and blue 0.2*0.2 = 0.04 -> 10"
    - at: [64, 90]
      rgba: [10, 184, 10, 255]
      shading: vertex
      why: "weights 0.7858 on the vertex (0, 0.556, -0.832) (green 0.04 + 0.8*0.8315 = 0.7052) and
        0.2142 on two at z = -0.924 (0.7791): green 0.7210 -> 184, red and blue 0.04 -> 10"
    - region: [0, 0, 12, 12]
      rgba: [0, 0, 0, 0]
      why: "outside the sphere (radius 51.2 px): clear"
    - {region: [115, 115, 127, 127], rgba: [0, 0, 0, 0], why: "outside the sphere: clear"}
