# Proves cutoff 90 is a half-space light (spec 2.14.1: PV . s >= cos(90) = 0): the light is 0.5
# above the centre, aimed at 45 degrees towards +x and down, so the lit half-space meets the quad
# along x = -0.5. The 15x15 grid has no vertex on that line (cos(90) is not exactly 0 in floating
# point, so a vertex there would be a coin toss).
description: A 90 degree spotlight lights the half of the quad in front of its plane.
lights:
  - index: 0
    position: [0, 0, 0.5, 1]
    spot_direction: [1, 0, -1]
    spot_cutoff: 90
enable: [lighting]
draws:
  - mesh: {grid: {n: 15, size: 2}}
expect:
  probes:
    - region: [60, 60, 67, 67]
      rgba: [211, 211, 211, 255]
      shading: vertex
      why: "the centre cell's 4 vertices (+-1/15, +-1/15) are lit (x > -0.5), all at d =
        sqrt(2/225 + 0.25): 0.04 + 0.8*(0.5/d = 0.9827) = 0.8261 -> 211 over the cell"
    - region: [0, 0, 23, 127]
      rgba: [10, 10, 10, 255]
      why: "vertex columns x = -1 .. -0.6 have PV.s = (x + 0.5)/.. < 0 = cos 90: spot = 0,
        0.04 -> 10 (window x < 25.6)"
    - region: [63, 63, 64, 64]
      rgba: [214, 214, 214, 255]
      shading: fragment
      why: "per fragment at (+-1/128, +-1/128), inside the half-space: 0.04 + 0.8*0.5/sqrt(0.25 +
        2/16384) = 0.8398 -> 214"
