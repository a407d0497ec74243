# Proves a light specified with space: eye is taken as eye coordinates (identity modelview at
# glLightfv, spec 2.14.1): the same (1, 0, 0) as space/light_in_view now means the eye's +x, the
# right of the image, however the camera is placed, so the sphere is lit from the right.
description: A light given in eye space stays fixed to the camera; lit from the image's right.
projection:
  perspective: {fovy: 30, aspect: 1, near: 1, far: 10}
view:
  look_at: {eye: [5, 0, 0], center: [0, 0, 0], up: [0, 1, 0]}
lights:
  - index: 0
    position: [1, 0, 0, 0]
    space: eye
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
