# Proves spot exponent 0 gives a hard-edged cone: (PV . s)^0 = 1 inside the cutoff (spec 2.14.1),
# so inside the 50 degree cone only n . VP shapes the light. Compare spot/exponent_128.
description: A 50 degree spotlight with exponent 0 is uniformly strong inside its cone.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    spot_cutoff: 50
enable: [lighting]
draws:
  - mesh: {grid: {n: 32, size: 2}}
expect:
  probes:
    - region: [63, 63, 64, 64]
      rgb: [214, 214, 214]
      why: "spot = 1 inside, vertex colour 0.04 + 0.8/d: centre 0.84, (1/16,1/16) 0.8369, (1/16,0)
        0.8384; on a diagonal 0.84*7/8 + 0.8369/8, off it 0.84*3/4 + 0.8384/4: 0.8396 -> 214;
        per fragment 0.04 + 0.8/sqrt(1 + 2/16384) = 0.8400 -> 214"
    - region: [0, 0, 7, 7]
      rgba: [10, 10, 10, 255]
      why: "vertices here are at r >= 1.237 > tan 50 = 1.192: outside the cone, 0.04 -> 10"
    - {region: [120, 120, 127, 127], rgba: [10, 10, 10, 255], why: "the opposite corner: 10"}
