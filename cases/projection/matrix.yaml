# Proves an explicit projection matrix is taken column-major, as glLoadMatrix takes it (spec
# 2.11.2): these 16 numbers are glOrtho(-2, 2, -2, 2, -10, 10), so the picture equals
# projection/ortho's exactly.
description: An explicit column-major matrix equal to projection/ortho's glOrtho.
projection:
  matrix: [0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, -0.1, 0, 0, 0, 0, 1]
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
    - region: [60, 35, 98, 73]
      rgb: [154, 154, 154]
      why: "+z face, n = Rx(20)Ry(30)(0,0,1) = (0.5,-0.296,0.814), VP = (0.3,0.5,1)/1.158:
        0.04 + 0.8*(n.VP = 0.7047) = 0.6037 -> 154 over the whole face"
    - region: [25, 43, 45, 63]
      rgb: [32, 32, 32]
      why: "-x face, n = (-0.866,-0.171,0.470): 0.04 + 0.8*(n.VP = 0.1076) = 0.1261 -> 32"
    - region: [51, 86, 63, 98]
      rgb: [153, 153, 153]
      why: "+y face, n = (0, 0.940, 0.342): 0.04 + 0.8*(n.VP = 0.7013) = 0.6011 -> 153"
    - region: [0, 0, 127, 15]
      rgba: [0, 0, 0, 0]
      why: "the same glOrtho: vertices at window y 19.0..109.0, rows 0..15 clear"
    - region: [0, 113, 127, 127]
      rgba: [0, 0, 0, 0]
      why: "above the top vertex (window y 109.0): clear (0,0,0,0)"
