# Proves a huge attenuation factor is applied exactly (spec 2.14.1): k0 = 1e6 makes att = 1e-6,
# and a light of diffuse 1e6 cancels it, so the quad is lit as by a plain positional light of
# diffuse 1 (214 at the centre, 128 at the corners), as in spot/inside.
description: Attenuation 1e6 times a 1e6 light equals a plain light (214 at the centre).
lights:
  - index: 0
    diffuse: [1.0e+6, 1.0e+6, 1.0e+6, 1]
    position: [0, 0, 1, 1]
    constant_attenuation: 1.0e+6
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
expect:
  probes:
    - at: [64, 64]
      rgba: [214, 214, 214, 255]
      why: "att*d_cl = 1/1e6 = 1e-6 times d_cl 1e6 = 1; Gouraud 15/16 of (0,0) n.VP = 1, 1/16 of
        (0.125,0.125) 1/sqrt(1.03125) = 0.9847: 0.04 + 0.8*0.9990 = 0.8392 -> 214"
    - at: [0, 0]
      rgb: [129, 129, 129]
      why: "att*d_cl = 1; Gouraud 15/16 of (-1,-1) n.VP = 1/sqrt3 = 0.5774, 1/16 of
        (-0.875,-0.875) 1/sqrt(2.53125) = 0.6285: 0.04 + 0.8*0.5806 = 0.5044 -> 129 (the corner
        vertex: 128)"
    - at: [127, 127]
      rgb: [129, 129, 129]
      why: "as at (0, 0) by symmetry: 15/16 of (1,1), 1/16 of (0.875,0.875): 0.5044 -> 129"
