# Isolates Mesa's specular term at shininess 0 under a spotlight. Spec 2.14.1: with s_rm = 0 the
# specular factor is f_i (n (.) h_i)^0 = 1 wherever n . VP_pli > 0. A directional light at
# (0.6, 0, 0.8) with its spot axis pointing back along it: P_pli V . s = 1 >= cos 90, spot 1;
# n = (0, 0, 1), so n . VP_pli = 0.8 at every vertex. Only the specular term is on (no ambient,
# no diffuse): s_cm * s_cli * 1 = 1 -> 255 over the whole quad. Mesa's fixed function, with
# shininess 0 and a light that has att_i spot_i, writes n . VP_pli into every component of its
# LIT operand, so it computes 0.8^0.8 = 0.8365 -> 213 (measured).
description: Shininess 0 under a spotlight gives the full specular colour, 255.
size: [32, 32]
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
      - {position: [-0.8, -0.8, 0], normal: [0, 0, 1]}
      - {position: [0.8, -0.8, 0], normal: [0, 0, 1]}
      - {position: [0.8, 0.8, 0], normal: [0, 0, 1]}
      - {position: [-0.8, 0.8, 0], normal: [0, 0, 1]}
expect:
  known_deviations:
    - backend: osmesa
      reason: &reason >-
        With shininess 0 and a light that has att_i spot_i, Mesa's fixed function computes the
        specular factor as (n . VP)^(n . VP) instead of (n . h)^0 = 1: 0.8^0.8 = 0.8365 -> 213
        where the spec gives 255.
      evidence: &evidence >-
        GL 2.1 2.14.1 (f_i (n (.) h_i)^s_rm, s_rm = 0); measured on Mesa 22.3.6 llvmpipe (OSMesa,
        EGL, every submit path) and softpipe: 213 over the whole quad, the value 0.8^0.8
        predicts; Mesa src/mesa/main/ffvertex_prog.c, build_lighting: when
        material_shininess_is_zero, DP3 writes n . VP into every component of `dots`, and the
        attenuated branch (att from a spot or distance attenuation) runs LIT on it, whose z is
        dots.y^dots.w. Found by glconform explore (seed 1, scenes 85 and 94 first). The GLSL
        backends give 255.
    - backend: egl
      reason: *reason
      evidence: *evidence
    - backend: osmesa-softpipe
      reason: *reason
      evidence: *evidence
  probes:
    - region: [4, 4, 27, 27]
      rgba: [255, 255, 255, 255]
      why: "n.VP = 0.8 > 0, spot 1 (PV.s = 1 >= cos 90): f*(n.h)^0*s_cm*s_cli = 1 -> 255"
