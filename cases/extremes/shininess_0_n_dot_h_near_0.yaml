# Probes shininess 0 where n . h is near 0 (spec 2.14.1: (n (.) h_i)^s_rm, f_i = 1 because
# n . VP_pli > 0): light 0 from +x, h_0 = (1, 0, 1)/sqrt 2, and normals tilted away from the
# viewer towards the light. The left quad's normals give n . h = 5e-5 > 0: (5e-5)^0 = 1, the full
# specular colour, well defined. The right quad's give n . h = 0 exactly (n = (1, 0, -1)/sqrt 2):
# 0^0, which the spec leaves undefined (the reference takes 1, as C's pow, and flags it).
description: Shininess 0 with n.h of 5e-5 (defined, full specular) and of exactly 0 (undefined).
size: [64, 64]
lights:
  - index: 0
    position: [1, 0, 0, 0]
    diffuse: [0.3, 0.3, 0.3, 1]
material:
  specular: [0.5, 0.5, 0.5, 1]
  shininess: 0
enable: [lighting]
draws:
  - primitive: quads
    vertices:
      - {position: [-0.9, -0.4, 0], normal: [0.70714213, 0, -0.70707142]}
      - {position: [-0.1, -0.4, 0]}
      - {position: [-0.1, 0.4, 0]}
      - {position: [-0.9, 0.4, 0]}
      - {position: [0.1, -0.4, 0], normal: [0.7071067811865476, 0, -0.7071067811865476]}
      - {position: [0.9, -0.4, 0]}
      - {position: [0.9, 0.4, 0]}
      - {position: [0.1, 0.4, 0]}
