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
