# Proves a tiny attenuation factor is applied exactly (spec 2.14.1): k0 = 1e-6 makes att = 1e6,
# and a light of diffuse 1e-6 cancels it, so the quad is lit as by a plain positional light of
# diffuse 1 (214 at the centre, 128 at the corners), as in spot/inside.
description: Attenuation 1e-6 times a 1e-6 light equals a plain light (214 at the centre).
lights:
  - index: 0
    diffuse: [1.0e-6, 1.0e-6, 1.0e-6, 1]
    position: [0, 0, 1, 1]
    constant_attenuation: 1.0e-6
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
