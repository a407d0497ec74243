# Proves smooth QUADS with per-vertex colours under lighting on every submit path. Spec 3.5.1
# lets a polygon of more than three vertices take any convex combination of its vertices'
# colours, so the diagonal is the driver's: softpipe splits along v1-v3 on every path; llvmpipe
# along v0-v2 from glBegin/glEnd and glDrawArrays, but along v1-v3 from glDrawElements and
# display lists (osmesa@vbo, osmesa@display_list, egl@vbo, egl@display_list: 553 of 6,144
# pixels over 1 LSB, 68 LSB at most, against a reference split along v0-v2). The reference that
# models a backend splits as its driver does on its path (harness/backends/catalog.h
# modelled_quad_diagonals: reference[quads v1-v3] for those four), so every path is compared
# here; harness/backends/gl_submit_test.cpp "smooth quads" checks the drivers' split
# (docs/mesa-notes.md "Submit paths").
description: Smooth lit QUADS with per-vertex colours on every submit path.
size: [96, 64]
lights:
  - index: 0
    position: [1, 1, 2, 0]
material:
  specular: [0.5, 0.5, 0.5, 1]
  shininess: 16
enable: [lighting, normalize, color_material]
draws:
  - primitive: quads
    vertices:
      - {position: [-0.93, 0.1, 0], normal: [-0.6, -0.4, 1], color: [0.2, 0.9, 0.3, 1]}
      - {position: [-0.65, 0.1, 0], normal: [0, -0.4, 1], color: [0.3, 0.812, 0.675, 1]}
      - {position: [-0.65, 0.9, 0], normal: [0, 0.4, 1], color: [0.4, 0.725, 0.425, 1]}
      - {position: [-0.93, 0.9, 0], normal: [-0.6, 0.4, 1], color: [0.5, 0.638, 0.8, 1]}
      - {position: [-0.622, 0.1, 0], normal: [0.06, -0.4, 1], color: [0.6, 0.55, 0.55, 1]}
      - {position: [-0.37, 0.26, 0], normal: [0.6, -0.24, 1], color: [0.7, 0.463, 0.3, 1]}
      - {position: [-0.37, 0.74, 0], normal: [0.6, 0.24, 1], color: [0.8, 0.375, 0.675, 1]}
      - {position: [-0.622, 0.9, 0], normal: [0.06, 0.4, 1], color: [0.9, 0.288, 0.425, 1]}
expect:
  compare:
    - {expected: reference, actual: osmesa@arrays}
    - {expected: reference, actual: egl@arrays}
    - {expected: reference, actual: osmesa@vbo}
    - {expected: reference, actual: osmesa@display_list}
    - {expected: reference, actual: egl@vbo}
    - {expected: reference, actual: egl@display_list}
    - {expected: osmesa, actual: osmesa@arrays, threshold: 0, edge: 0}
    - {expected: reference, actual: osmesa-softpipe@arrays}
    - {expected: reference, actual: osmesa-softpipe@vbo}
    - {expected: reference, actual: osmesa-softpipe@display_list}
    - {expected: osmesa-softpipe, actual: osmesa-softpipe@arrays, threshold: 0, edge: 0}
    - {expected: osmesa-softpipe, actual: osmesa-softpipe@vbo, threshold: 0, edge: 0}
    - {expected: osmesa-softpipe, actual: osmesa-softpipe@display_list, threshold: 0, edge: 0}
  probes:
    - region: [40, 0, 95, 63]
      rgba: [0, 0, 0, 0]
      why: "right of the quads (x > -0.17; the second quad ends at x = -0.37): clear"
    - region: [0, 0, 95, 30]
      rgba: [0, 0, 0, 0]
      why: "below the quads (y < -0.03; they begin at y = 0.1): clear"
