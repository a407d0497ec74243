# Shows which draws Mesa's shininess-0 LIT deviation (extremes/shininess_0_spot) reaches. Two
# quads side by side under the light of shininess_0_spot: n . VP_pli = 0.8, spot 1, specular only,
# so spec 2.14.1 gives 255 on both. Through glBegin/glEnd, with glMaterial sent before each draw,
# Mesa's fixed function gives the first quad 213 (0.8^0.8) and the second 255: the glMaterial
# before the second draw arrives while the first draw's vertices are still buffered, which makes
# the material a per-vertex input of the state key, and that takes the ordinary path. Through
# client arrays, buffer objects and display lists both quads are 213 (measured).
description: Two quads at shininess 0 under a spotlight are both 255.
size: [32, 16]
lights:
  - index: 0
    position: [0.6, 0, 0.8, 0]
    diffuse: [0, 0, 0, 1]
    spot_direction: [-0.6, 0, -0.8]
    spot_cutoff: 90
light_model:
  ambient: [0, 0, 0, 1]
material:
  specular: [1, 1, 1, 1]
  shininess: 0
enable: [lighting]
draws:
  - primitive: quads
    vertices:
      - {position: [-0.9, -0.8, 0], normal: [0, 0, 1]}
      - {position: [-0.1, -0.8, 0], normal: [0, 0, 1]}
      - {position: [-0.1, 0.8, 0], normal: [0, 0, 1]}
      - {position: [-0.9, 0.8, 0], normal: [0, 0, 1]}
  - primitive: quads
    vertices:
      - {position: [0.1, -0.8, 0], normal: [0, 0, 1]}
      - {position: [0.9, -0.8, 0], normal: [0, 0, 1]}
      - {position: [0.9, 0.8, 0], normal: [0, 0, 1]}
      - {position: [0.1, 0.8, 0], normal: [0, 0, 1]}
expect:
  known_deviations:
    - backend: osmesa
      reason: &reason >-
        The first of the two draws gets Mesa's shininess-0 specular factor (n . VP)^(n . VP) =
        0.8^0.8, 213 where the spec gives 255; the second draw is right.
      evidence: &evidence >-
        GL 2.1 2.14.1; measured on Mesa 22.3.6 llvmpipe (OSMesa, EGL) and softpipe through
        glBegin/glEnd: left quad 213, right quad 255; through osmesa@arrays and
        osmesa@display_list both 213. Mesa src/mesa/main/ffvertex_prog.c: the state key's
        material_shininess_is_zero is 0 when the shininess is a per-vertex input
        (check_active_shininess), which glMaterial between primitives makes it in immediate
        mode. Found by glconform explore (seed 1, scene 412, where the model of the deviation on
        every draw disagreed with the second).
    - backend: egl
      reason: *reason
      evidence: *evidence
    - backend: osmesa-softpipe
      reason: *reason
      evidence: *evidence
  probes:
    - region: [3, 3, 12, 12]
      rgba: [255, 255, 255, 255]
      why: "left quad: n.VP = 0.8 > 0, spot 1: f*(n.h)^0*s_cm*s_cli = 1 -> 255"
    - region: [19, 3, 28, 12]
      rgba: [255, 255, 255, 255]
      why: "right quad: the same light and normal, 255"
