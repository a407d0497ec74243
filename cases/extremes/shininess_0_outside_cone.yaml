# Isolates Mesa's specular term at shininess 0 outside a spotlight's cone, with long normals
# (GL_NORMALIZE off, normal (0, 1000, 0)). Spec 2.14.1: the vertices lie outside the 49 degree
# cone of the directional light at (0, 1, -1) (P_pli V . s = -0.7071 < cos 49 = 0.6561), so
# spot_i = 0 removes the light and only the scene ambient remains: 0.2 * 0.2 = 0.04 -> 10. Mesa
# raises n . VP = 707.1 to the power 128 (its LIT clamps the exponent), which overflows to
# infinity, and infinity times the spot factor 0 is NaN: the quad comes out white, 255, on
# llvmpipe and black, 0, on softpipe (measured; each clamps a NaN its own way). The specular material is the default black: Mesa multiplies by it all the same.
description: Outside a spotlight's cone with long normals only the scene ambient remains (10).
size: [32, 32]
lights:
  - index: 0
    position: [0, 1, -1, 0]
    spot_cutoff: 49
enable: [lighting]
draws:
  - primitive: quads
    vertices:
      - {position: [-0.8, -0.8, 0], normal: [0, 1000, 0]}
      - {position: [0.8, -0.8, 0], normal: [0, 1000, 0]}
      - {position: [0.8, 0.8, 0], normal: [0, 1000, 0]}
      - {position: [-0.8, 0.8, 0], normal: [0, 1000, 0]}
expect:
  known_deviations:
    - backend: osmesa
      reason: &reason >-
        Mesa's shininess-0 specular factor (n . VP)^(n . VP), with n . VP = 707 and the exponent
        clamped to 128, is infinite, and infinity times spot 0 is NaN: 255 where the spec gives
        10.
      evidence: &evidence >-
        GL 2.1 2.14.1 (spot_i = 0 outside the cone); measured on Mesa 22.3.6 llvmpipe (OSMesa,
        EGL) and softpipe; ffvertex_prog.c, build_lighting (material_shininess_is_zero, LIT
        times att); the mechanism of extremes/shininess_0_spot. Found by glconform explore
        (seed 1, scenes 82 and 569, a rotated draw scaled by 0.001). With GL_NORMALIZE on, the
        drivers give 10.
    - backend: egl
      reason: *reason
      evidence: *evidence
    - backend: osmesa-softpipe
      reason: >-
        The same NaN as osmesa (ffvertex_prog.c is shared by every gallium driver), which
        softpipe clamps to 0: the quad is 0 where the spec gives 10.
      evidence: *evidence
  probes:
    - region: [6, 6, 25, 25]
      rgba: [10, 10, 10, 255]
      why: "P_pli V . s = (0,-0.707,0.707).(0,0,-1) = -0.707 < cos 49: spot 0; 0.2*0.2 = 0.04 -> 10"
