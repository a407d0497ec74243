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
expect:
  probes:
    - at: [64, 64]
      rgba: [155, 155, 155, 255]
      why: "P = (2,0,2,2), the point (1,0,1). Gouraud 15/16 of (0,0) n.VP = 1/sqrt2 = 0.7071, 1/16
        of (0.125,0.125) 1/sqrt(1.78125) = 0.7493: 0.04 + 0.8*0.7097 = 0.6078 -> 155"
    - at: [127, 63]
      rgb: [214, 214, 214]
      why: "P = (2,0,2,2), the point (1,0,1). Gouraud 15/16 of (1,0) n.VP = 1, 1/16 of
        (0.875,-0.125) 1/sqrt(1.03125) = 0.9847: 0.04 + 0.8*0.9990 = 0.8392 -> 214 (the vertex
        (1,0) itself: 0.84 -> 214)"
    - at: [0, 63]
      rgb: [102, 102, 102]
      why: "P = (2,0,2,2), the point (1,0,1). Gouraud 7/8 of (-1,0) n.VP = 1/sqrt5 = 0.4472, 1/16
        each of (-1,-0.125) 0.4465 and (-0.875,0) 0.4706: 0.04 + 0.8*0.4486 = 0.3989 -> 102 (the
        vertex (-1,0) itself: 0.3978 -> 101)"
    - at: [0, 0]
      rgb: [94, 94, 94]
      why: "P = (2,0,2,2), the point (1,0,1). Gouraud 15/16 of (-1,-1) n.VP = 1/sqrt6 = 0.4082,
        1/16 of (-0.875,-0.875) 1/sqrt(5.28125) = 0.4351: 0.04 + 0.8*0.4099 = 0.3679 -> 94"
