# Proves spot exponent 128 concentrates the light on the axis: (PV . s)^128 (spec 2.14.1) is 0.78
# at the vertices next to the centre (1/16 away) and 0.02 at 0.25 from the centre, although
# the 50 degree cutoff is the same as in spot/exponent_0.
description: The same 50 degree spotlight with exponent 128 is a small bright spot.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    spot_exponent: 128
    spot_cutoff: 50
enable: [lighting]
draws:
  - mesh: {grid: {n: 32, size: 2}}
expect:
  probes:
    - at: [63, 63]
      rgb: [204, 204, 204]
      shading: vertex
      why: "vertex colour 0.04 + (1/d)^128 * 0.8/d; 1/8 along the diagonal from the centre (0.84)
        to (-1/16,-1/16), d^2 = 1.0078: 0.04 + 0.8*0.6054 = 0.5243: 0.735 + 0.0655 = 0.8005 -> 204"
    - {at: [64, 64], rgb: [204, 204, 204], shading: vertex, why: "the same by symmetry: 204"}
    - at: [63, 64]
      rgb: [203, 203, 203]
      shading: vertex
      why: "weights 3/4 centre, 1/8 each on (-1/16, 0), (0, 1/16): 0.04 + 0.8*(1+1/256)^-64.5 =
        0.6621; 0.63 + 0.1655 = 0.7955 -> 203"
    - region: [0, 0, 127, 31]
      rgba: [10, 10, 10, 255]
      why: "vertices at r >= 0.5: 0.8*(1.25)^-64.5 = 4e-7 over the ambient 0.04 -> 10"
    - region: [63, 63, 64, 64]
      rgb: [213, 213, 213]
      shading: fragment
      why: "per fragment at (+-1/128, +-1/128): d^2 = 1 + 2/16384, 0.04 + 0.8 d^-129 = 0.04 +
        0.8*0.99216 = 0.8337 -> 213"
