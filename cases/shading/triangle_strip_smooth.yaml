# Proves smooth shading of TRIANGLE_STRIP interpolates across the four triangles the six vertices
# make (spec 2.6.1, 2.14.7), each triangle from its own three vertices.
description: Smooth TRIANGLE_STRIP, six vertex colours interpolated over four triangles.
size: [64, 64]
shade_model: smooth
draws:
  - primitive: triangle_strip
    vertices:
      - {position: [-0.9, 0.8, 0], color: [1, 0, 0, 1]}
      - {position: [-0.9, -0.8, 0], color: [0, 1, 0, 1]}
      - {position: [0, 0.8, 0], color: [0, 0, 1, 1]}
      - {position: [0, -0.8, 0], color: [1, 1, 0, 1]}
      - {position: [0.9, 0.8, 0], color: [0, 1, 1, 1]}
      - {position: [0.9, -0.8, 0], color: [1, 0, 1, 1]}
expect:
  probes:
    - at: [12, 36]
      rgba: [68, 105, 82, 255]
      why: "(-0.609, 0.141) in v0 v1 v2, weights (0.2650, 0.4121, 0.3229): red 0.2650 -> 68,
        green 0.4121 -> 105, blue 0.3229 -> 82"
    - at: [22, 23]
      rgba: [86, 170, 85, 255]
      why: "(-0.297, -0.266) in v2 v1 v3, weights (0.3340, 0.3299, 0.3362): red 0.3362 -> 86,
        green 0.3299 + 0.3362 = 0.6660 -> 170, blue 0.3340 -> 85"
    - at: [41, 36]
      rgba: [105, 189, 150, 255]
      why: "(0.297, 0.141) in v2 v3 v4, weights (0.2580, 0.4121, 0.3299): red 0.4121 -> 105,
        green 0.7420 -> 189, blue 0.2580 + 0.3299 = 0.5879 -> 150"
    - at: [51, 23]
      rgba: [170, 168, 173, 255]
      why: "(0.609, -0.266) in v4 v3 v5, weights (0.3340, 0.3229, 0.3431): red 0.6660 -> 170,
        green 0.6569 -> 168, blue 0.6771 -> 173"
    - {region: [0, 58, 63, 63], rgba: [0, 0, 0, 0], why: "above y = 0.8 (window 57.6): clear"}
    - {region: [0, 0, 63, 5], rgba: [0, 0, 0, 0], why: "below y = -0.8 (window 6.4): clear"}
