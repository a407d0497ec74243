# Proves a vertex outside the cone gets spot = 0, which removes the light's ambient, diffuse and
# specular alike (spec 2.14.1): the spot is aimed sideways, every vertex is at least 33 degrees
# off its axis, cutoff 20. Only the global ambient remains: 10 everywhere.
description: A spotlight aimed off the quad leaves only the global ambient (10).
size: [64, 64]
lights:
  - index: 0
    ambient: [1, 1, 1, 1]
    position: [0, 0, 1, 1]
    spot_direction: [1, 0, -0.2]
    spot_cutoff: 20
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [10, 10, 10, 255]
      why: "PV.s = (x + 0.2)/(sqrt(x^2+y^2+1)*1.0198) <= 0.832 (at x = 1, y = 0) < cos 20 = 0.940:
        spot = 0 removes the light's ambient too, 0.04 -> 10 everywhere"
