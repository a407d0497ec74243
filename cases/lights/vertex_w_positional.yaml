# Isolates how a vertex with w != 1 meets a positional light. Spec 2.14.1: VP_pli is the vector
# from the vertex to the light "P1P2" of two homogeneous points, which 2.14.1 defines through
# their dehomogenized positions, so V = (2x, 2y, 0, 2) lies at (x, y, 0). Every vertex of the
# quad has w = 2; dehomogenized it is the square +-0.8 at z = 0, facing a positional light at
# (0, 0, 1, 1) with n = (0, 0, 1). At each corner VP = (-+0.8, -+0.8, 1) / 1.5100, n . VP =
# 0.6623: 0.2 * 0.2 + 0.8 * 0.6623 = 0.5698 -> 145 at every vertex, so the whole quad is 145.
# Mesa's fixed function subtracts the vertex's eye coordinates without dividing by w (measured;
# Mesa src/mesa/main/ffvertex_prog.c, VP from get_eye_position(), a vec4 never divided by w):
# from (-+1.6, -+1.6, 0) n . VP = 1 / 2.4739 = 0.4042, 0.04 + 0.8 * 0.4042 = 0.3634 -> 93.
description: Vertices with w = 2 under a positional light; VP from the dehomogenized vertex.
size: [64, 64]
lights:
  - index: 0
    position: [0, 0, 1, 1]
enable: [lighting]
draws:
  - primitive: quads
    vertices:
      - {position: [-1.6, -1.6, 0, 2], normal: [0, 0, 1]}
      - {position: [1.6, -1.6, 0, 2], normal: [0, 0, 1]}
      - {position: [1.6, 1.6, 0, 2], normal: [0, 0, 1]}
      - {position: [-1.6, 1.6, 0, 2], normal: [0, 0, 1]}
expect:
  known_deviations:
    - backend: osmesa
      reason: >-
        Mesa's fixed function takes VP from the vertex's eye coordinates without dividing by w:
        the quad is 93 where the spec's dehomogenized vertex gives 145.
      evidence: >-
        GL 2.1 2.14.1 (VP_pli between the dehomogenized points); measured on Mesa 22.3.6 llvmpipe
        (OSMesa and EGL) and softpipe: 93 over the whole quad, the value the undivided (+-1.6,
        +-1.6, 0) predicts; found by glconform explore (seed 1, scenes 136, 726, 879 and 1032 in
        their smallest form); Mesa src/mesa/main/ffvertex_prog.c subtracts get_eye_position(),
        the modelview times the vertex, never divided by w. The GLSL backends divide (0 LSB).
    - backend: egl
      reason: >-
        Mesa's fixed function takes VP from the vertex's eye coordinates without dividing by w:
        the quad is 93 where the spec's dehomogenized vertex gives 145.
      evidence: >-
        GL 2.1 2.14.1 (VP_pli between the dehomogenized points); measured on Mesa 22.3.6 llvmpipe
        (OSMesa and EGL) and softpipe: 93 over the whole quad, the value the undivided (+-1.6,
        +-1.6, 0) predicts; found by glconform explore (seed 1, scenes 136, 726, 879 and 1032 in
        their smallest form); Mesa src/mesa/main/ffvertex_prog.c subtracts get_eye_position(),
        the modelview times the vertex, never divided by w. The GLSL backends divide (0 LSB).
    - backend: osmesa-softpipe
      reason: >-
        Mesa's fixed function takes VP from the vertex's eye coordinates without dividing by w:
        the quad is 93 where the spec's dehomogenized vertex gives 145.
      evidence: >-
        GL 2.1 2.14.1 (VP_pli between the dehomogenized points); measured on Mesa 22.3.6 llvmpipe
        (OSMesa and EGL) and softpipe: 93 over the whole quad, the value the undivided (+-1.6,
        +-1.6, 0) predicts; found by glconform explore (seed 1, scenes 136, 726, 879 and 1032 in
        their smallest form); Mesa src/mesa/main/ffvertex_prog.c subtracts get_eye_position(),
        the modelview times the vertex, never divided by w. The GLSL backends divide (0 LSB).
  probes:
    - region: [16, 16, 47, 47]
      rgb: [145, 145, 145]
      shading: vertex
      why: >-
        each corner (+-0.8, +-0.8, 0) dehomogenized: n . VP = 1 / sqrt(0.64 + 0.64 + 1) = 0.6623;
        0.2 * 0.2 + 0.8 * 0.6623 = 0.5698 -> 145.3, the same at every vertex
