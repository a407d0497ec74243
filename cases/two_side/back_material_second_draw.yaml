# Isolates how Mesa applies a back material sent between two glBegin/glEnd draws. Two quads wound
# clockwise, so both show their back faces; two-sided lighting lights a back face with the back
# material and the normal -n = (0, 0, 1), facing light 0 at its default (0, 0, 1, 0): n . VP = 1.
# The left quad has the default back material: 0.2 * 0.2 + 0.8 * 1 = 0.84 -> 214. The right quad,
# drawn second, overrides the back diffuse with (0, 0, 1, 1): spec 2.14.1 gives (0.04, 0.04, 1.04)
# -> (10, 10, 255). Measured: Mesa's fixed function gives (10, 214, 214), the new red and the old
# green and blue, the pattern of color_material/back_modes; through client arrays, buffer
# objects and display lists it is right. The GLSL programs, reading gl_BackMaterial, give the old
# material, 214 (the mechanism of builtins/material_second_draw).
description: A back material sent before the second of two quads lights its back face.
size: [32, 16]
light_model: {two_side: true}
lights:
  - index: 0
enable: [lighting]
draws:
  - primitive: quads
    vertices:
      - {position: [-0.9, -0.8, 0], normal: [0, 0, -1]}
      - {position: [-0.9, 0.8, 0], normal: [0, 0, -1]}
      - {position: [-0.1, 0.8, 0], normal: [0, 0, -1]}
      - {position: [-0.1, -0.8, 0], normal: [0, 0, -1]}
  - primitive: quads
    vertices:
      - {position: [0.1, -0.8, 0], normal: [0, 0, -1]}
      - {position: [0.1, 0.8, 0], normal: [0, 0, -1]}
      - {position: [0.9, 0.8, 0], normal: [0, 0, -1]}
      - {position: [0.9, -0.8, 0], normal: [0, 0, -1]}
    material:
      back: {diffuse: [0, 0, 1, 1]}
expect:
  known_deviations:
    - backend: osmesa
      reason: &ff >-
        The back diffuse (0, 0, 1, 1) sent before the second draw arrives while the first draw's
        vertices are buffered and becomes a per-vertex material, of which only the red reaches
        the back face: (10, 214, 214) where the spec gives (10, 10, 255).
      evidence: &ffe >-
        GL 2.1 2.14.1 (two-sided lighting, the back material); measured on Mesa 22.3.6 llvmpipe
        (OSMesa, EGL) and softpipe through glBegin/glEnd: right quad (10, 214, 214); through
        osmesa@arrays, @vbo, @display_list and osmesa-softpipe@arrays (10, 10, 255); with the
        first draw removed, right. Red right and green and blue wrong is the pattern of
        color_material/back_modes, where the back material also arrives per vertex. Found by
        glconform explore (seed 2026, a triangle then a sphere of 2 stacks).
    - backend: egl
      reason: *ff
      evidence: *ffe
    - backend: osmesa-softpipe
      reason: *ff
      evidence: *ffe
    - backend: glsl-gouraud
      reason: &gl >-
        gl_BackMaterial at the second draw is the first draw's: the right quad is 214 where the
        spec gives (10, 10, 255) (builtins/material_second_draw).
      evidence: &gle >-
        GL 2.1 2.14.1, GLSL 1.20 7.5; measured on Mesa 22.3.6 llvmpipe: glsl-gouraud, glsl-phong
        and glsl-phong-builtins give 214 over the right quad.
    - backend: glsl-phong
      reason: *gl
      evidence: *gle
    - backend: glsl-phong-builtins
      reason: *gl
      evidence: *gle
  probes:
    - region: [3, 3, 12, 12]
      rgba: [214, 214, 214, 255]
      why: "left quad, back face, default back material: 0.2*0.2 + 0.8*1 = 0.84 -> 214"
    - region: [19, 3, 28, 12]
      rgba: [10, 10, 255, 255]
      why: "right quad, back face, back diffuse (0,0,1): (0.04, 0.04, 0.04 + 1) -> (10, 10, 255)"
