# Probes a cutoff-0 cone one ulp outside (spec 2.14.1: spot_i = 0 unless P_pli V . s_dli >=
# cos 0 = 1). The light is 1 above the fan's centre vertex, which sits d = 3 * 2^-27 =
# 2.235e-8 off the axis: ||VP_pli|| = sqrt(1 + d^2) rounds to 1 + 2^-52, one ulp above 1, and
# P_pli V . s_dli = 1 / ||VP_pli|| to 1 - 2^-52, the largest value below 1 this quotient can take,
# so the double reference leaves the vertex dark. In float 1 + d^2 rounds to 1 and the dot is
# exactly 1, so the float reference lights it: the spot test turns on a single rounding. Within
# 1e-5 of the cone's edge spec 2.1.1's accuracy lets a GL take either side, so the reference marks
# what that vertex colours undefined (reference_impl/lighting.h, spot_edge_uncertain) and the
# comparisons leave it out.
# extremes/spot_cutoff_0_on_axis is the vertex exactly on the axis, inside in both.
description: A cutoff-0 spot misses a vertex 2.2e-8 off its axis in double; float lights it.
size: [64, 64]
lights:
  - index: 0
    position: [0, 0, 1, 1]
    spot_cutoff: 0
enable: [lighting]
draws:
  - primitive: triangle_fan
    vertices:
      - {position: [2.2351741790771484e-08, 0, 0]}
      - {position: [-0.6, -0.6, 0]}
      - {position: [0.6, -0.6, 0]}
      - {position: [0.6, 0.6, 0]}
      - {position: [-0.6, 0.6, 0]}
      - {position: [-0.6, -0.6, 0]}
expect:
  known_deviations:
    - backend: glsl-gouraud
      reason: >-
        The shader tests the cone in single precision, where P_pli V . s_dli of the centre vertex rounds to exactly 1 = cos 0, so it lights the vertex the double reference leaves dark (one ulp outside). osmesa agrees with double only because its strict test (ffvertex_prog.c, SLT) rejects PV . s = 1 too.
      evidence: >-
        spec 2.14.1; measured with Mesa 22.3.6 llvmpipe at window (31, 31): 209 against 10.
