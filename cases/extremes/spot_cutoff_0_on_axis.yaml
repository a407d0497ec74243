# Probes the exact edge of a cutoff-0 cone (spec 2.14.1: spot is nonzero when PV . s >= cos(0)
# = 1): the centre vertex is straight below the light, PV . s = 1 in exact arithmetic, so the
# spec lights it and Gouraud spreads it into a diamond (214 at the vertex, 10 at its neighbours).
# An implementation within GL's precision allowance (spec 2.1.1) may compute PV . s a hair
# below 1 and leave it dark; spot/cutoff_0 is the robust form of this case.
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
        llvmpipe computes PV . s for the on-axis vertex slightly below 1, so the vertex fails
        PV . s >= cos(0) and stays at ambient (10) where exact arithmetic gives 201 at the
        nearest pixel; a rounding difference the spec's precision rule (2.1.1) permits.
      evidence: spec 2.14.1, 2.1.1; measured with Mesa 22.3.6 llvmpipe at window (63, 63).
    - backend: egl
      reason: The same llvmpipe path as osmesa leaves the on-axis vertex unlit (10, not 201).
      evidence: spec 2.14.1, 2.1.1; measured with Mesa 22.3.6 llvmpipe through EGL at (63, 63).
    - backend: osmesa-softpipe
      reason: softpipe also leaves the on-axis vertex unlit (10, not 201).
      evidence: spec 2.14.1, 2.1.1; measured with Mesa 22.3.6 softpipe at window (63, 63).
