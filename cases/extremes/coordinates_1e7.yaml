# Measures coordinates of 1e7 (spec 2.11: positions are transformed in whatever precision the
# implementation has; 2.1.1 asks for about 1 part in 1e5 of the largest magnitude): a unit sphere
# translated to x = 1e7, seen through an orthographic volume around it, and lit by a point light
# 2.5 units away. In double every position keeps ~1e-9 of its size; in float the ulp at 1e7 is
# 1, so every eye-space x snaps to a whole number, the sphere's vertices collapse onto a few
# planes, and VP_pli, att_i and the coverage all follow the snapped positions.
description: A unit sphere at x = 1e7 under a close point light; float snaps it to a grid of 1.
projection:
  ortho: {left: 9999998.75, right: 10000001.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    space: eye
    position: [10000001.5, 1.5, 1.5, 1]
    linear_attenuation: 0.2
material:
  specular: [0.6, 0.6, 0.6, 1]
  shininess: 20
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - translate: [10000000, 0, 0]
expect:
  # Mesa's float pipeline at 1e7 is outside what spec 2.1.1 requires (1 part in 1e5 of the
  # largest magnitude: 100 units here), so it is measured by `glconform stability`, not judged
  # here; the suite holds the float reference to the double one, and records that float breaks.
  compare:
    - {expected: reference, actual: reference-float}
  known_deviations:
    - backend: reference-float
      reason: >-
        The float reference snaps every eye-space x to a whole number (the ulp of float at 1e7
        is 1): the unit sphere's vertices collapse onto a few planes, so coverage, VP_pli and
        att_i follow the snapped positions. Outside the precision spec 2.1.1 asks for.
      evidence: >-
        spec 2.1.1, 2.11; measured by glconform stability: 255 LSB max, 41% of pixels over 1 LSB.
