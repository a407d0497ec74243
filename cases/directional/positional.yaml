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
expect:
  probes:
    - at: [64, 64]
      rgba: [155, 155, 155, 255]
      why: "P = (1,0,1). Gouraud 15/16 of (0,0) n.VP = 1/sqrt2 = 0.7071, 1/16 of (0.125,0.125)
        1/sqrt(1.78125) = 0.7493: 0.04 + 0.8*0.7097 = 0.6078 -> 155"
    - at: [127, 63]
      rgb: [214, 214, 214]
      why: "P = (1,0,1). Gouraud 15/16 of (1,0) n.VP = 1, 1/16 of (0.875,-0.125) 1/sqrt(1.03125) =
        0.9847: 0.04 + 0.8*0.9990 = 0.8392 -> 214 (the vertex (1,0) itself: 0.84 -> 214)"
    - at: [0, 63]
      rgb: [102, 102, 102]
      why: "P = (1,0,1). Gouraud 7/8 of (-1,0) n.VP = 1/sqrt5 = 0.4472, 1/16 each of (-1,-0.125)
        0.4465 and (-0.875,0) 0.4706: 0.04 + 0.8*0.4486 = 0.3989 -> 102 (the vertex (-1,0) itself:
        0.3978 -> 101)"
    - at: [0, 0]
      rgb: [94, 94, 94]
      why: "P = (1,0,1). Gouraud 15/16 of (-1,-1) n.VP = 1/sqrt6 = 0.4082, 1/16 of (-0.875,-0.875)
        1/sqrt(5.28125) = 0.4351: 0.04 + 0.8*0.4099 = 0.3679 -> 94"
