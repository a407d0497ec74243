# Proves a light specified with space: view is transformed by the view (the modelview current at
# glLightfv, spec 2.14.1): the camera stands at +x looking at the origin, and the light's
# direction (1, 0, 0) is world +x, the camera's own direction, so the sphere is lit head-on.
# Compare space/light_in_eye.
description: A light given in view space comes from the camera's world position; lit head-on.
projection:
  perspective: {fovy: 30, aspect: 1, near: 1, far: 10}
view:
  look_at: {eye: [5, 0, 0], center: [0, 0, 0], up: [0, 1, 0]}
lights:
  - index: 0
    position: [1, 0, 0, 0]
    space: view
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
