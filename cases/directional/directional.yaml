# Proves a directional light (w = 0) has the same direction at every vertex (spec 2.14.1: VP is
# the direction of P_pli): light from (1, 0, 1), n . VP = 0.7071 everywhere, so the tessellated quad
# is one flat colour, 0.04 + 0.8 * 0.7071 = 0.6057 (154). Compare directional/positional.
description: A directional light at 45 degrees lights a quad uniformly (154).
size: [64, 64]
lights:
  - index: 0
    position: [1, 0, 1, 0]
enable: [lighting]
draws:
  - mesh: {grid: {n: 8, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [154, 154, 154, 255]
      why: "VP = (1,0,1)/sqrt2 at every vertex: 0.2*0.2 + 0.8*1*0.7071 = 0.6057 -> 154; alpha d_cm
        = 1 -> 255"
