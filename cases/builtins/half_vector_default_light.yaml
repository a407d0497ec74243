# Isolates Mesa's zero gl_LightSource[0].halfVector for a light that keeps its initial position
# (docs/mesa-notes.md "Built-in uniforms"). Light 0 with every parameter at its default is
# directional along (0, 0, 1); the quad faces +z, so n = VP = (0, 0, 1) and h = VP + (0, 0, 1),
# unit (0, 0, 1), at every pixel: n.h = 1. c = a_cm a_cs + d_cm d_cli (n.VP) + s_cm s_cli (n.h)^32
# = 0.2 * 0.2 + 0.4 + 0.5 = 0.94 -> 240. A shader that reads the half vector from the built-in
# gets (0, 0, 0) on Mesa, n.h = 0 and 0.44 -> 112.
description: The default light's half vector, as GLSL's built-in gl_LightSource[0].halfVector gives it.
lights:
  - index: 0
material:
  diffuse: [0.4, 0.4, 0.4, 1]
  specular: [0.5, 0.5, 0.5, 1]
  shininess: 32
enable: [lighting]
draws:
  - mesh: {grid: {n: 2, size: 1}}
expect:
  known_deviations:
    - backend: glsl-phong-builtins
      reason: >-
        Mesa's gl_LightSource[0].halfVector is (0, 0, 0, 0) while light 0 keeps its initial
        position (0, 0, 1, 0), even though the replay sends that position with glLightfv: the
        highlight is lost, 112 instead of the spec's 240 over the quad.
      evidence: >-
        GL 2.1 2.14.1 (h_i = VP_pli + (0, 0, 1)) and GLSL 1.20 7.5; the built-in state probe
        reads (0, 0, 0, 0) on Mesa 22.3.6 llvmpipe; with position (0, 0, 2, 0), the same
        direction, it reads the unit (0, 0, 1) and the quad is 240; Mesa src/mesa/main/light.c
        do_light() sets _HalfVector only when GL_POSITION changes the eye position.
  probes:
    - {region: [0, 0, 127, 25], rgba: [0, 0, 0, 0], why: "below the quad (y < 32): the clear colour"}
    - region: [36, 36, 91, 91]
      rgba: [240, 240, 240, 255]
      why: >-
        n = VP = h = (0, 0, 1): 0.2 * 0.2 + 0.4 * 1 + 0.5 * 1^32 = 0.94 -> 240; alpha d_cm's 1
