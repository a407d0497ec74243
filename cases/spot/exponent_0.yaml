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
