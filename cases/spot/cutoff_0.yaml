# Proves cutoff 0 is legal and lights only what lies exactly on the axis (spec 2.14.1: spot is
# nonzero when PV . s >= cos(0) = 1). The centre vertex is straight below the light, PV . s = 1
# exactly; every other vertex is dark, so the lit region is the diamond Gouraud interpolation
# spreads from the centre vertex (214 at its middle) to its neighbours (10).
description: A spotlight with cutoff 0 lights only the vertex on its axis.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    spot_cutoff: 0
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
