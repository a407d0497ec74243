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
