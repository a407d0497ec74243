# Proves that lights 1..7 default to black diffuse and specular, unlike light 0 (spec table 6.10):
# light 1 enabled with no parameters adds nothing, leaving the global ambient 0.2*0.2 = 0.04 (10).
description: Light 1 enabled with its defaults is black; the quad shows only ambient 10.
size: [64, 64]
lights:
  - index: 1
enable: [lighting]
draws:
  - mesh: {grid: {n: 1, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [10, 10, 10, 255]
      why: "light 1's defaults a_cl = d_cl = s_cl = 0: only a_cm*a_cs = 0.2*0.2 = 0.04 -> 10"
