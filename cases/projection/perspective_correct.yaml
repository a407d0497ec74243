# Proves colours are interpolated perspective-correctly (spec 3.5.1): a quad
# receding from z = -2 (bottom, red) to z = -6 (top, blue). Its eye-space midpoint (z = -4, the
# even purple) projects to window y = 64, above the quad's screen midpoint (y = 45.5) where
# screen-linear interpolation would put it: the near half covers more of the screen.
description: A receding quad whose colour midpoint sits above its screen midpoint.
projection:
  perspective: {fovy: 60, aspect: 1, near: 1, far: 10}
draws:
  - primitive: quads
    vertices:
      - {position: [-1, -1, -2], color: [1, 0, 0, 1]}
      - {position: [1, -1, -2]}
      - {position: [1, 1, -6], color: [0, 0, 1, 1]}
      - {position: [-1, 1, -6]}
expect:
  probes:
    - region: [50, 64, 78, 64]
      rgba: [125, 0, 130, 255]
      why: "y_ndc = 64.5/64 - 1 = 0.0078; eye point t = (2y + f)/(2f - 4y) = 0.5091 (f = cot 30 =
        1.732): red 1 - t = 0.4909 -> 125, blue 0.5091 -> 130"
    - region: [50, 63, 78, 63]
      rgba: [130, 0, 125, 255]
      why: "y_ndc = -0.0078: t = 0.4911, red 0.5089 -> 130, blue 0.4911 -> 125 (the purple
        midpoint z = -4 is at window y 64)"
    - region: [40, 45, 88, 45]
      rgba: [191, 0, 64, 255]
      why: "the screen midpoint row (y_ndc = -0.289): t = 0.2498, red 0.7502 -> 191, blue 0.2498
        -> 64, not the even purple screen-linear interpolation would give"
    - region: [0, 84, 127, 127]
      rgba: [0, 0, 0, 0]
      why: "above the far edge (window y 82.5): clear"
    - region: [0, 0, 127, 7]
      rgba: [0, 0, 0, 0]
      why: "below the near edge (window y 8.57): clear"
