# Proves spot exponent 128 at grazing angles (spec 2.14.1): a spotlight 0.25 above the quad, cutoff
# 90, so every vertex is inside the cone; (PV . s)^128 is 0.02 one vertex (1/16) from the centre
# and falls below 1e-38 (a single-precision denormal) beyond about 0.43, where it must give 0,
# never NaN or garbage. Only the centre vertex is visibly lit.
description: Spot exponent 128 from a low spotlight lights only the vertex below it.
lights:
  - index: 0
    position: [0, 0, 0.25, 1]
    spot_exponent: 128
    spot_cutoff: 90
enable: [lighting]
draws:
  - mesh: {grid: {n: 32, size: 2}}
expect:
  probes:
    - region: [0, 0, 127, 55]
      rgba: [10, 10, 10, 255]
      why: "vertices >= 0.125 from the axis: (PV.s)^128 <= (0.25/0.2795)^128 = 6e-7: 0.04 -> 10"
    - region: [0, 72, 127, 127]
      rgba: [10, 10, 10, 255]
      why: "as below the centre: (PV.s)^128 <= 6e-7 at every vertex: 0.04 -> 10"
    - at: [63, 63]
      rgb: [189, 189, 189]
      why: "Gouraud 7/8 of the centre vertex (spot 1, n.VP 1: 0.84), 1/8 of (-0.0625,-0.0625)
        (0.9428^128 = 5.3e-4: 0.0404): 0.7400 -> 189"
    - at: [63, 64]
      rgb: [164, 164, 164]
      shading: vertex  # Gouraud interpolation decides the value; Phong shading differs
      why: "Gouraud 3/4 of the centre vertex (0.84), 1/8 each of (-0.0625,0) and (0,0.0625): spot
        0.9701^128 = 0.0207, n.VP 0.9701: 0.04 + 0.8*0.0200 = 0.0560: 0.6440 -> 164"
