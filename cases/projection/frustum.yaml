# Proves glFrustum's off-centre volume (spec 2.11.2): left -0.2, right 0.6 at near 1 puts the
# view axis a quarter of the way in from the left, so the cube of projection/perspective appears
# centred a quarter of the way across the image.
description: An off-centre frustum shifts the cube to the left of the image.
projection:
  frustum: {left: -0.2, right: 0.6, bottom: -0.4, top: 0.4, near: 1, far: 10}
view:
  look_at: {eye: [0, 0, 5], center: [0, 0, 0], up: [0, 1, 0]}
lights:
  - index: 0
    position: [0.3, 0.5, 1, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {cube: {size: 2}}
    transform:
      - rotate: {angle: 20, axis: [1, 0, 0]}
      - rotate: {angle: 30, axis: [0, 1, 0]}
