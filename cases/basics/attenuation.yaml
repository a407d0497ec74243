# Proves distance attenuation 1 / (k0 + k1 d + k2 d^2) of a positional light (spec 2.14.1): light
# at height 1 over the centre of a 2x2 quad, k0 = 1, k2 = 1. Centre vertex: d = 1, att = 1/2,
# c = 0.04 + 0.5*0.8 = 0.44 (112); corners: d = sqrt(3), att = 1/4, n . VP = 1/sqrt(3),
# c = 0.155 (40).
description: A positional light with quadratic attenuation fades towards the quad's corners.
lights:
  - index: 0
    position: [0, 0, 1, 1]
    quadratic_attenuation: 1
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
expect:
  probes:
    - region: [63, 63, 64, 64]
      rgb: [112, 112, 112]
      why: >-
        centre d = 1, att = 1/(1 + 1) = 0.5: 0.04 + 0.5*0.8 = 0.44 -> 112 (112.0..112.2)
    - at: [0, 0]
      rgb: [40, 40, 40]
      why: >-
        corner d = sqrt(3): att = 1/4, n.VP = 0.577: 0.04 + 0.8*0.144 = 0.155 -> 40 (39.6; 40.1)
