# Proves a positional light (w = 1) has its own direction at each vertex (spec 2.14.1: VP points
# from the vertex to P_pli): the same (1, 0, 1) as directional/directional, now a point right of
# the quad's edge, brightest below it (x = 1: n . VP = 1, 214) and dimmer to the left
# (x = -1, y = 0: n . VP = 1/sqrt(5), 101).
description: A positional light at (1, 0, 1) lights a quad brightest at its right edge.
lights:
  - index: 0
    position: [1, 0, 1, 1]
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
