# Probes the exact edge of a cutoff-0 cone (spec 2.14.1: spot is nonzero when PV . s >= cos(0)
# = 1): the centre vertex is straight below the light, PV . s = 1 exactly (in float too), so
# the spec lights it and Gouraud spreads it into a diamond (214 at the vertex, 10 at its
# neighbours). Mesa tests the cone strictly (PV . s > cos c), so it isolates that deviation;
# spot/cutoff_0 is the robust form of this case.
description: A cutoff-0 spotlight with a vertex exactly on its axis; exact arithmetic lights it.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    spot_cutoff: 0
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
expect:
  known_deviations:
    - backend: osmesa
      reason: >-
        Mesa tests the spot cone strictly: a vertex with PV . s exactly equal to cos(cutoff)
        gets spot 0, where spec 2.14.1 says spot is (PV . s)^e when PV . s >= cos(cutoff). The
        on-axis vertex stays at ambient (10) where the spec gives 201 at the nearest pixel.
      evidence: >-
        spec 2.14.1 (spot_i, ">="); Mesa 22.3 src/mesa/main/ffvertex_prog.c,
        calculate_light_attenuation: SLT(cos_cutoff, PV . s), i.e. cos_cutoff < PV . s;
        measured with Mesa 22.3.6 llvmpipe at window (63, 63): 10 against 201.
    - backend: egl
      reason: The same strict cone test as osmesa (llvmpipe through EGL), 10 and not 201.
      evidence: spec 2.14.1; ffvertex_prog.c SLT; measured with Mesa 22.3.6 llvmpipe via EGL at (63, 63).
    - backend: osmesa-softpipe
      reason: The same strict cone test (ffvertex_prog.c is shared by every gallium driver).
      evidence: spec 2.14.1; ffvertex_prog.c SLT; measured with Mesa 22.3.6 softpipe at (63, 63).
  probes:
    - region: [0, 0, 127, 55]
      rgba: [10, 10, 10, 255]
      why: "every vertex off the axis: PV.s < 1 = cos 0, spot 0: a_cm*a_cs = 0.04 -> 10"
    - region: [0, 72, 127, 127]
      rgba: [10, 10, 10, 255]
      why: "every vertex off the axis: spot 0: 0.04 -> 10"
    - at: [63, 63]
      rgb: [201, 201, 201]
      shading: vertex  # Gouraud interpolation decides the value; Phong shading differs
      why: "centre vertex: PV.s = (0,0,-1).(0,0,-1) = 1 >= cos 0, spot 1, n.VP 1: 0.84; neighbours
        0.04; Gouraud 15/16, 1/16: 0.84*0.9375 + 0.04*0.0625 = 0.79 -> 201"
    - at: [63, 64]
      rgb: [189, 189, 189]
      shading: vertex  # Gouraud interpolation decides the value; Phong shading differs
      why: "Gouraud 7/8 of the centre vertex (0.84), 1/16 each of (-0.125,0) and (0,0.125) (0.04):
        0.74 -> 189"
