# Measures depth precision with near 1e-6 and far 1e6 (spec 2.11.1: z_w = z_ndc (f - n)/2 +
# (n + f)/2, then 24 bits, 4.1.6): two unlit quads at eye z = -10 and -10.01, the nearer drawn
# second. z_ndc = (f + n)/(f - n) + 2 f n / ((f - n) z_e) is 1 - 2e-7 and 1 - 1.998e-7 there,
# 2e-10 apart, far below the 24-bit step (6e-8): both land on the same depth value, GL_LESS
# rejects the nearer one, and the farther (red) quad shows where the green one should. Exactly
# what the spec's depth buffer gives; float and double agree on it.
description: Near 1e-6 and far 1e6 make quads 0.01 apart at z = -10 fight, the farther wins.
size: [64, 64]
projection:
  perspective: {fovy: 40, near: 1.0e-6, far: 1.0e+6}
enable: [depth_test]
draws:
  - primitive: quads
    color: [1, 0, 0, 1]
    vertices:
      - {position: [-3, -3, -10.01]}
      - {position: [3, -3, -10.01]}
      - {position: [3, 3, -10.01]}
      - {position: [-3, 3, -10.01]}
  - primitive: quads
    color: [0, 1, 0, 1]
    vertices:
      - {position: [-1.5, -1.5, -10]}
      - {position: [1.5, -1.5, -10]}
      - {position: [1.5, 1.5, -10]}
      - {position: [-1.5, 1.5, -10]}
