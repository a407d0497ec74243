# Isolates the alpha of Mesa's gl_FrontLightProduct[0] (docs/mesa-notes.md "Built-in
# uniforms"). GLSL 1.20 7.5 defines gl_FrontLightProduct[0].ambient as a_cm * a_cli, component
# by component: with light 0's ambient alpha 0 and the material's 1 the product's alpha is 0,
# where Mesa stores the material's 1. The picture does not show it: the lit alpha is d_cm's alone
# (2.14.1), so every backend draws the same quad. Light 0 is directional along (0, 0, 2): n = VP
# = h = (0, 0, 1); c = a_cm a_cs + a_cm a_cli + d_cm d_cli = 0.2 * 0.2 + 0.2 * 0.5 + 0.8 * 0.6
# = 0.62 -> 158.
description: The alpha of the built-in light products, which Mesa takes from the material.
lights:
  - index: 0
    position: [0, 0, 2, 0]
    ambient: [0.5, 0.5, 0.5, 0]
    diffuse: [0.6, 0.6, 0.6, 1]
    specular: [0, 0, 0, 1]
enable: [lighting]
draws:
  - mesh: {grid: {n: 2, size: 1}}
expect:
  probes:
    - region: [36, 36, 91, 91]
      rgba: [158, 158, 158, 255]
      why: >-
        n = VP = (0, 0, 1): a_cm a_cs + a_cm a_cli + d_cm d_cli (n.VP) = 0.04 + 0.1 + 0.48 = 0.62 ->
        158.1; alpha d_cm's 1 (2.14.1)
