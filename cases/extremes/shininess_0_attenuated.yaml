# Isolates Mesa's specular term at shininess 0 under a positional light with distance
# attenuation. The light is at (0, 0, 1), straight above the centre of a quad whose corners
# (+-0.75, +-0.75, 0) all lie at distance sqrt(2.125) = 1.4577 from it, so every vertex gets the
# same colour: n . VP_pli = 1 / 1.4577 = 0.6860, att = 1 / k0 = 0.5 (constant attenuation 2).
# Spec 2.14.1, shininess 0: f_i (n (.) h_i)^0 = 1; with only the scene ambient and the specular
# term on, 0.2 * 0.2 + 0.5 * 1 = 0.54 -> 138. Mesa's fixed function computes
# 0.686^0.686 = 0.7721 in place of 1: 0.04 + 0.5 * 0.7721 = 0.4261 -> 109 (measured).
description: Shininess 0 under an attenuated positional light gives half the specular colour.
size: [32, 32]
lights:
  - index: 0
    position: [0, 0, 1, 1]
    diffuse: [0, 0, 0, 1]
    constant_attenuation: 2
material:
  specular: [1, 1, 1, 1]
  shininess: 0
enable: [lighting]
draws:
  - primitive: quads
    vertices:
      - {position: [-0.75, -0.75, 0], normal: [0, 0, 1]}
      - {position: [0.75, -0.75, 0], normal: [0, 0, 1]}
      - {position: [0.75, 0.75, 0], normal: [0, 0, 1]}
      - {position: [-0.75, 0.75, 0], normal: [0, 0, 1]}
expect:
  known_deviations:
    - backend: osmesa
      reason: &reason >-
        With shininess 0 and an attenuated positional light, Mesa's fixed function computes the
        specular factor as (n . VP)^(n . VP) instead of (n . h)^0 = 1: 0.686^0.686 = 0.7721, the
        quad 109 where the spec gives 138.
      evidence: &evidence >-
        GL 2.1 2.14.1 (f_i (n (.) h_i)^s_rm, s_rm = 0; att_i = 1 / (k0 + k1 d + k2 d^2));
        measured on Mesa 22.3.6 llvmpipe (OSMesa, EGL) and softpipe: 109 over the quad, as
        0.04 + 0.5 * 0.686^0.686 predicts; the mechanism of extremes/shininess_0_spot
        (ffvertex_prog.c, build_lighting, material_shininess_is_zero with att). Found by
        glconform explore (seed 1, scene 94 first, 9 scenes in 4 minutes). The GLSL backends
        give 138.
    - backend: egl
      reason: *reason
      evidence: *evidence
    - backend: osmesa-softpipe
      reason: *reason
      evidence: *evidence
  probes:
    - region: [6, 6, 25, 25]
      rgba: [138, 138, 138, 255]
      why: "every vertex: n.VP = 0.686 > 0, att 0.5: 0.2*0.2 + 0.5*(n.h)^0*1 = 0.54 -> 138"
