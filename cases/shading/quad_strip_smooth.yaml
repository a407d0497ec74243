# Proves smooth shading of QUAD_STRIP (spec 2.6.1, 3.5.1) with colours affine in position (red
# and blue across, green up), so the result does not depend on how the quads are split.
description: Smooth QUAD_STRIP, affine colours interpolated over two quads.
size: [64, 64]
shade_model: smooth
draws:
  - primitive: quad_strip
    vertices:
      - {position: [-0.9, 0.8, 0], color: [0.2, 1, 1, 1]}
      - {position: [-0.9, -0.8, 0], color: [0.2, 0.2, 1, 1]}
      - {position: [0, 0.8, 0], color: [0.6, 1, 0.6, 1]}
      - {position: [0, -0.8, 0], color: [0.6, 0.2, 0.6, 1]}
      - {position: [0.9, 0.8, 0], color: [1, 1, 0.2, 1]}
      - {position: [0.9, -0.8, 0], color: [1, 0.2, 0.2, 1]}
expect:
  probes:
    - at: [16, 20]
      rgba: [98, 107, 208, 255]
      why: "(-0.484, -0.359): red 0.6 + 0.4x/0.9 = 0.3847 -> 98, green 0.6 + 0.5y = 0.4203 ->
        107, blue 0.6 - 0.4x/0.9 = 0.8153 -> 208"
    - at: [48, 44]
      rgba: [211, 203, 95, 255]
      why: "(0.516, 0.391): red 0.6 + 0.4x/0.9 = 0.8292 -> 211, green 0.6 + 0.5y = 0.7953 ->
        203, blue 0.6 - 0.4x/0.9 = 0.3708 -> 95"
    - {region: [0, 0, 63, 5], rgba: [0, 0, 0, 0], why: "below y = -0.8 (window 6.4): clear"}
    - {region: [0, 58, 63, 63], rgba: [0, 0, 0, 0], why: "above y = 0.8 (window 57.6): clear"}
