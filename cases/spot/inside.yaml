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
