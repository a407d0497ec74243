# Probes shininess 128 at both ends of n . h (spec 2.14.1): light 0 along +z, so h_0 = (0, 0, 1)
# and n . h = n_z. A quad strip whose vertex pairs have n_z = 1, 1 - 1e-7 (1 - 1.2e-7 once
# rounded to float, as glNormal3f receives it), 0.9946 (where (n . h)^128 = 0.5), 0.5 (2.9e-39:
# below float's smallest normal number) and 1e-3 (1e-384: below double's too). The powers must
# fall smoothly to 0, with no NaN, no denormal garbage and no difference between the precisions
# beyond rounding.
description: Shininess 128 with n.h from 1 down to 1e-3 across a quad strip.
size: [80, 32]
lights:
  - index: 0
    diffuse: [0.2, 0.2, 0.2, 1]
material:
  specular: [1, 1, 1, 1]
  shininess: 128
enable: [lighting]
draws:
  - primitive: quad_strip
    vertices:
      - {position: [-0.95, -0.6, 0], normal: [0.0, 0, 1.0]}
      - {position: [-0.95, 0.6, 0]}
      - {position: [-0.5, -0.6, 0], normal: [0.0004472135842108574, 0, 0.9999999]}
      - {position: [-0.5, 0.6, 0]}
      - {position: [0, -0.6, 0], normal: [0.10378818240062082, 0, 0.9945994234836332]}
      - {position: [0, 0.6, 0]}
      - {position: [0.5, -0.6, 0], normal: [0.8660254037844386, 0, 0.5]}
      - {position: [0.5, 0.6, 0]}
      - {position: [0.95, -0.6, 0], normal: [0.999999499999875, 0, 0.001]}
      - {position: [0.95, 0.6, 0]}
expect:
  known_deviations:
    - backend: glsl-phong-builtins
      reason: >-
        The built-in-uniform Phong shader loses the specular term where n . h = 1 exactly (the left column, n = h = (0, 0, 1)): 51, the diffuse 0.2 alone, where (n . h)^128 = 1 gives 255. glsl-phong, which computes h itself, agrees with the reference.
      evidence: >-
        spec 2.14.1; measured with Mesa 22.3.6 llvmpipe at window (2, 6): 51 against 255; glsl-phong 255.
