# Proves the cutoff test PV . s >= cos(cutoff) vertex by vertex (spec 2.14.1): cutoff 40 from
# height 1 puts the cone's rim at radius tan(40) = 0.839 on the quad. No vertex lies within 2e-4
# (in cosine) of the rim, so every implementation must agree which vertices are in; the rim is
# the per-vertex staircase Gouraud interpolation makes of it.
description: The rim of a 40 degree spot cone crossing a tessellated quad.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    spot_cutoff: 40
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
