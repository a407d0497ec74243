# Proves a light position is homogeneous (spec 2.14.1: vectors between points with nonzero w are
# taken between their 3D images): (2, 0, 2, 2) is the point (1, 0, 1), so the picture equals
# directional/positional's exactly.
description: Light position (2, 0, 2, 2) lights the quad exactly like (1, 0, 1, 1).
lights:
  - index: 0
    position: [2, 0, 2, 2]
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
