# Isolates Mesa's gl_FrontMaterial at the second of two draws through glBegin/glEnd. Light 0 at
# its default (0, 0, 1, 0), n = (0, 0, 1): n . VP = n . h = 1. The left quad has the default
# material: 0.2 * 0.2 + 0.8 * 1 = 0.84 -> 214. The right quad, drawn second, overrides the
# specular material with (1, 1, 0, 1): spec 2.14.1 adds (n . h)^0 * s_cm * s_cli = (1, 1, 0), so
# (1.84, 1.84, 0.84) -> (255, 255, 214). Mesa's fixed function gives that; a GLSL program reading
# gl_FrontMaterial (GLSL 1.20 7.5) sees the first draw's specular (0, 0, 0) there and gives 214
# (measured): the glMaterial before the second draw arrives while the first draw's vertices are
# still buffered, and Mesa takes it as a per-vertex material, which the built-in does not reflect
# (the mechanism of extremes/shininess_0_spot_two_draws).
description: A per-draw specular material on the second of two quads reaches a GLSL program.
size: [32, 16]
enable: [lighting]
lights:
  - index: 0
draws:
  - primitive: quads
    vertices:
      - {position: [-0.9, -0.8, 0]}
      - {position: [-0.1, -0.8, 0]}
      - {position: [-0.1, 0.8, 0]}
      - {position: [-0.9, 0.8, 0]}
  - primitive: quads
    vertices:
      - {position: [0.1, -0.8, 0]}
      - {position: [0.9, -0.8, 0]}
      - {position: [0.9, 0.8, 0]}
      - {position: [0.1, 0.8, 0]}
    material:
      specular: [1, 1, 0, 1]
expect:
  known_deviations:
    - backend: glsl-gouraud
      reason: &reason >-
        gl_FrontMaterial.specular at the second draw is the first draw's (0, 0, 0, 1), not the
        glMaterial value (1, 1, 0, 1) sent before it: the right quad is 214 where the spec gives
        (255, 255, 214).
      evidence: &evidence >-
        GL 2.1 2.14.1 and GLSL 1.20 7.5 (gl_FrontMaterial holds the current material); measured
        on Mesa 22.3.6 llvmpipe: glsl-gouraud, glsl-phong and glsl-phong-builtins give 214 over
        the right quad, the fixed function (255, 255, 214); with the first draw removed the GLSL
        programs give (255, 255, 214). Found by glconform explore (seed 2026, scene with a
        degenerate first draw; then reproduced with any first draw).
    - backend: glsl-phong
      reason: *reason
      evidence: *evidence
    - backend: glsl-phong-builtins
      reason: *reason
      evidence: *evidence
  probes:
    - region: [3, 3, 12, 12]
      rgba: [214, 214, 214, 255]
      why: "left quad, default material: 0.2*0.2 + 0.8*1 = 0.84 -> 214"
    - region: [19, 3, 28, 12]
      rgba: [255, 255, 214, 255]
      why: "right quad: 0.84 + (n.h)^0*(1,1,0)*1 = (1.84, 1.84, 0.84) -> (255, 255, 214)"
