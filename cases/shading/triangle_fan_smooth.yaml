# Proves smooth shading of TRIANGLE_FAN interpolates from the shared first vertex (red, bottom)
# to each pair of rim vertices (spec 2.6.1, 2.14.7).
description: Smooth TRIANGLE_FAN, colours interpolated from the red centre to the rim.
size: [64, 64]
shade_model: smooth
draws:
  - primitive: triangle_fan
    vertices:
      - {position: [0, -0.9, 0], color: [1, 0, 0, 1]}
      - {position: [0.9, 0, 0], color: [0, 1, 0, 1]}
      - {position: [0.45, 0.8, 0], color: [0, 0, 1, 1]}
      - {position: [-0.45, 0.8, 0], color: [1, 1, 0, 1]}
      - {position: [-0.9, 0, 0], color: [0, 1, 1, 1]}
expect:
  probes:
    - at: [46, 30]
      rgba: [86, 88, 82, 255]
      why: "(0.453, -0.047) in v0 v1 v2, weights (0.3365, 0.3435, 0.32): red 0.3365 -> 86,
        green 0.3435 -> 88, blue 0.32 -> 82"
    - at: [32, 40]
      rgba: [163, 83, 92, 255]
      why: "(0.016, 0.266) in v0 v2 v3, weights (0.3143, 0.3602, 0.3255): red 0.3143 + 0.3255
        = 0.6398 -> 163, green 0.3255 -> 83, blue 0.3602 -> 92"
    - at: [17, 30]
      rgba: [167, 169, 88, 255]
      why: "(-0.453, -0.047) in v0 v3 v4, weights (0.3365, 0.32, 0.3435): red 0.6565 -> 167,
        green 0.6635 -> 169, blue 0.3435 -> 88"
    - region: [0, 58, 63, 63]
      rgba: [0, 0, 0, 0]
      why: "above the top edge y = 0.8 (window 57.6): clear"
    - region: [0, 0, 10, 10]
      rgba: [0, 0, 0, 0]
      why: "below the edge x + y = -0.9 (v0 v4): clear"
