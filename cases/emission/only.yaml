# Proves emission is added unlit and unscaled (spec 2.14.1: c = e_cm + ...): no light enabled,
# global ambient 0, emission (0.2, 0.4, 0.6): expect (51, 102, 153) everywhere.
description: With no light and no ambient a quad shows exactly its emission (51, 102, 153).
size: [64, 64]
light_model:
  ambient: [0, 0, 0, 1]
material:
  emission: [0.2, 0.4, 0.6, 1]
enable: [lighting]
draws:
  - mesh: {grid: {n: 1, size: 2}}
expect:
  probes:
    - region: [0, 0, 63, 63]
      rgba: [51, 102, 153, 255]
      why: "no light, a_cs = 0: c = e_cm + a_cm*0 = (0.2, 0.4, 0.6) -> (51, 102, 153); alpha d_cm
        = 1 -> 255"
