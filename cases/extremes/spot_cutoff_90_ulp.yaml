# Probes a cutoff-90 cone one ulp inside and one ulp outside (spec 2.14.1: inside when P_pli V .
# s_dli >= cos 90 = 0). The light is at x = 0.5 in the quads' plane, pointing along +x, exponent
# 0: inside the cone spot_i = (P_pli V . s_dli)^0 = 1, outside 0. Positions reach GL as floats
# (glVertex4f), so the ulps are float's: the right quad's inner edge is at x = 0.5000000596046448
# (0.5 + 2^-24), one ulp inside; the left quad's at x = 0.4999999701976776 (0.5 - 2^-25), one ulp
# outside. V - P_pli is exact in float too, so both precisions light the right edge (spot 1) and
# leave the left one dark; a strict cone test (PV . s > cos c) gives the same here, since neither
# edge is on the cone.
description: A cutoff-90 spot with exponent 0 decides a vertex one ulp either side of its plane.
size: [64, 64]
lights:
  - index: 0
    space: eye
    position: [0.5, 0, 0.3, 1]
    spot_direction: [1, 0, 0]
    spot_cutoff: 90
    spot_exponent: 0
enable: [lighting]
draws:
  - primitive: quads
    vertices:
      - {position: [-0.9, -0.4, 0]}
      - {position: [0.4999999701976776, -0.4, 0]}
      - {position: [0.4999999701976776, 0.4, 0]}
      - {position: [-0.9, 0.4, 0]}
      - {position: [0.5000000596046448, -0.4, 0]}
      - {position: [0.95, -0.4, 0]}
      - {position: [0.95, 0.4, 0]}
      - {position: [0.5000000596046448, 0.4, 0]}
