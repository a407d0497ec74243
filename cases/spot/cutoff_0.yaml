# Proves cutoff 0 is legal and leaves only the exact axis inside the cone (spec 2.14.1: spot is
# nonzero only where PV . s >= cos(0) = 1): the spotlight points straight down at (0.03, 0.02),
# between vertices, so no vertex is lit and only the global ambient remains, 10 everywhere. An
# implementation that treated cutoff 0 like 180, or compared angles loosely, lights the quad.
# extremes/spot_cutoff_0_on_axis puts a vertex exactly on the axis.
description: A spotlight with cutoff 0 whose axis misses every vertex lights nothing (10).
size: [64, 64]
lights:
  - index: 0
    position: [0.03, 0.02, 1, 1]
    spot_cutoff: 0
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [10, 10, 10, 255]
      why: "no vertex is on the axis through (0.03, 0.02), so PV.s < cos 0 = 1 and spot = 0 at
        every vertex: e + a_cm*a_cs = 0.2*0.2 = 0.04 -> 10 everywhere"
