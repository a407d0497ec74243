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
expect:
  probes:
    - region: [23, 35, 67, 79]
      rgb: [154, 154, 154]
      why: "+z face, n = Rx(20)Ry(30)(0,0,1) = (0.5,-0.296,0.814), VP = (0.3,0.5,1)/1.158:
        0.04 + 0.8*(n.VP = 0.7047) = 0.6037 -> 154 over the whole face"
    - region: [3, 35, 11, 43]
      rgb: [32, 32, 32]
      why: "-x face, n = (-0.866,-0.171,0.470): 0.04 + 0.8*(n.VP = 0.1076) = 0.1261 -> 32"
    - region: [11, 92, 15, 96]
      rgb: [153, 153, 153]
      why: "+y face, n = (0, 0.940, 0.342): 0.04 + 0.8*(n.VP = 0.7013) = 0.6011 -> 153"
    - region: [86, 0, 127, 127]
      rgba: [0, 0, 0, 0]
      why: "the 8 vertices project to window x <= 82.7 (axis at x = 32): x >= 86 clear"
    - region: [0, 0, 127, 6]
      rgba: [0, 0, 0, 0]
      why: "below the lowest vertex (window y 8.5): clear (0,0,0,0)"
