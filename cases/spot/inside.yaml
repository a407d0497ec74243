# Proves a spotlight whose cone contains the whole surface changes nothing (spec 2.14.1): cutoff 60
# over a 2x2 quad seen from height 1 (the corners are 54.7 degrees off axis), exponent 0, so
# spot = 1 at every vertex and the picture equals the plain positional light's: 214 at the centre,
# 128 at the corners (0.04 + 0.8 / sqrt(3)).
description: A 60 degree spotlight that covers the whole quad lights it like a plain point light.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    spot_cutoff: 60
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
