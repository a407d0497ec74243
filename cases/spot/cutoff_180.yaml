# Proves cutoff 180 switches the spotlight off entirely (spec 2.14.1: spot = 1 when c_rli = 180):
# the spot direction points away from the quad and the exponent is 128, yet the quad is lit as by
# a plain positional light (214 at the centre, 128 at the corners), as in spot/inside.
description: Cutoff 180 ignores spot direction and exponent; the quad is lit as by a point light.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    spot_direction: [0, 0, 1]
    spot_exponent: 128
    spot_cutoff: 180
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
