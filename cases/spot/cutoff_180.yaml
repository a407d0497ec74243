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
expect:
  probes:
    - region: [63, 63, 64, 64]
      rgb: [214, 214, 214]
      why: "spot = 1, vertex colour 0.04 + 0.8/d: centre 0.84, (1/8,1/8) 0.8278, (1/8,0) 0.8338;
        (+-1/128, +-1/128) on a diagonal 0.84*15/16 + 0.8278/16 = 0.8392, off it 0.84*7/8 +
        0.8338/8 = 0.8392 -> 214; per fragment 0.04 + 0.8/sqrt(1 + 2/16384) = 0.8400 -> 214"
    - at: [0, 0]
      rgb: [129, 129, 129]
      why: "corner vertex 0.04 + 0.8/sqrt3 = 0.5019 (128); the centre (0.5, 0.5) is 1/16 along the
        diagonal to (-7/8,-7/8), 0.04 + 0.8/1.591 = 0.5428: 0.5044 -> 129; per fragment at
        (-0.9922, -0.9922), d = 1.7230: 0.5043 -> 129"
    - at: [0, 127]
      rgb: [129, 129, 129]
      why: "weights 7/8 on the corner vertex (0.5019) and 1/16 each on (-1, 7/8) and (-7/8, 1),
        0.04 + 0.8/1.6630 = 0.5211: 0.5043 -> 129; per fragment d = 1.7230: 0.5043"
