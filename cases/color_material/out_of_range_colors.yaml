# Proves how a current colour outside [0, 1] reaches colour material on each path. Fixed function
# takes the current colour as it was specified (spec 2.7: floating-point colours are not clamped
# when specified; 2.14.3: colour material copies it into the material), so d_cm = 2 lights red
# twice over before the lit colour is clamped (2.14.6). A per-fragment shader carries the
# current colour in gl_FrontColor, and every colour a vertex shader writes is clamped to [0, 1]
# (2.14.6 as 2.15.3 applies it to the colour varyings), so per fragment the same draw reads
# d_cm = 1. One quad, colour material on ambient and diffuse, a directional light at 60 degrees
# to the normal (n . VP = 0.5): fixed function red = 0.2 * 2 + 0.5 * 2 = 1.4 -> 1, per fragment
# 0.2 + 0.5 = 0.7; green is 0.5 on both (0.35); blue is -0.5 per vertex (-0.35 -> 0) and 0 per
# fragment.
description: Colour material with current colours outside [0, 1], per vertex and per fragment.
size: [32, 32]
lights:
  - index: 0
    position: [0, 0.8660254, 0.5, 0]
enable: [lighting, color_material]
draws:
  - primitive: quads
    vertices:
      - {position: [-0.8, -0.8, 0], normal: [0, 0, 1], color: [2, 0.5, -0.5, 1]}
      - {position: [0.8, -0.8, 0], normal: [0, 0, 1], color: [2, 0.5, -0.5, 1]}
      - {position: [0.8, 0.8, 0], normal: [0, 0, 1], color: [2, 0.5, -0.5, 1]}
      - {position: [-0.8, 0.8, 0], normal: [0, 0, 1], color: [2, 0.5, -0.5, 1]}
expect:
  compare:
    - {expected: reference, actual: osmesa}
    - {expected: reference, actual: osmesa-softpipe}
    - {expected: reference, actual: glsl-gouraud}
    - {expected: reference-phong, actual: glsl-phong}
    - {expected: reference-phong, actual: glsl-phong-builtins}
  probes:
    - region: [8, 8, 24, 24]
      rgb: [255, 89, 0]
      shading: vertex
      why: >-
        per vertex, d_cm = a_cm = (2, 0.5, -0.5) unclamped (2.7, 2.14.3), n . VP = 0.5: 0.2 d_cm +
        0.5 d_cm = 0.7 (2, 0.5, -0.5) = (1.4, 0.35, -0.35), clamped (2.14.6) -> (255, 89.25, 0)
    - region: [8, 8, 24, 24]
      rgb: [178, 89, 0]
      shading: fragment
      why: >-
        per fragment, the carried colour is clamped to (1, 0.5, 0) (2.14.6, 2.15.3): 0.7 (1, 0.5,
        0) = (0.7, 0.35, 0) -> (178.5, 89.25, 0)
