# Proves that lights 1..7 default to black diffuse and specular, unlike light 0 (spec table 6.10):
# light 1 enabled with no parameters adds nothing, leaving the global ambient 0.2*0.2 = 0.04 (10).
description: Light 1 enabled with its defaults is black; the quad shows only ambient 10.
size: [64, 64]
lights:
  - index: 1
enable: [lighting]
draws:
  - mesh: {grid: {n: 1, size: 2}}
