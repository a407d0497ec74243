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
expect:
  probes:
    - region: [63, 63, 64, 64]
      rgb: [214, 214, 214]
      why: "well inside the cone (PV.s >= 0.99 > cos 40): 0.84*15/16 + 0.8278/16 = 0.8392 -> 214,
        as in spot/inside (per fragment 0.8400 -> 214)"
    - region: [0, 0, 15, 15]
      rgba: [10, 10, 10, 255]
      why: "every vertex of these cells is at r >= 1.06 > tan 40 = 0.839 from the axis: spot = 0,
        0.04 -> 10"
    - {region: [112, 0, 127, 15], rgba: [10, 10, 10, 255], why: "the same at the other corners: 10"}
    - {region: [0, 112, 15, 127], rgba: [10, 10, 10, 255], why: "the same at the other corners: 10"}
    - region: [112, 112, 127, 127]
      rgba: [10, 10, 10, 255]
      why: "the same at the other corners: 10"
