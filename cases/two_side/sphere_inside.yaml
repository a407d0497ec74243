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
