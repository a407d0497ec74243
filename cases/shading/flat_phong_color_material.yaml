# Proves that flat shading applies to the colour varyings of a per-fragment shader too (spec
# 2.14.7: "flat shading ... the colors gl_FrontColor, gl_BackColor, gl_FrontSecondaryColor and
# gl_BackSecondaryColor" of a vertex shader come from the provoking vertex). phong.vert carries
# the current colour, which colour material reads, in gl_FrontColor, so under shade_model flat
# each triangle is lit per fragment with its provoking vertex's colour while its normal and eye
# position stay interpolated. A triangle strip (provoking vertex i + 2) and a polygon (provoking
# vertex 0, table 2.12), each vertex its own colour, colour material on the ambient and diffuse
# terms, one directional light straight on: n . VP = 1 everywhere, so each triangle is the flat
# 0.2c + c = 1.2c of its provoking colour c. Interpolating the colour smoothly instead (the
# reference's per-fragment shading did) differs by up to 255 LSB inside the triangles.
description: Flat shading under per-fragment lighting takes the provoking vertex's colour.
size: [64, 32]
lights:
  - index: 0
    position: [0, 0, 1, 0]
enable: [lighting, color_material]
shade_model: flat
draws:
  - primitive: triangle_strip
    vertices:
      - {position: [-0.9, -0.8, 0], normal: [0, 0, 1], color: [0.5, 0.2, 0.1, 1]}
      - {position: [-0.9, 0.8, 0], normal: [0, 0, 1], color: [0.1, 0.5, 0.2, 1]}
      - {position: [-0.1, -0.8, 0], normal: [0, 0, 1], color: [0.2, 0.1, 0.5, 1]}
      - {position: [-0.1, 0.8, 0], normal: [0, 0, 1], color: [0.4, 0.4, 0.1, 1]}
  - primitive: polygon
    vertices:
      - {position: [0.1, -0.8, 0], normal: [0, 0, 1], color: [0.1, 0.3, 0.6, 1]}
      - {position: [0.9, -0.8, 0], normal: [0, 0, 1], color: [0.8, 0.1, 0.1, 1]}
      - {position: [0.9, 0.8, 0], normal: [0, 0, 1], color: [0.1, 0.8, 0.1, 1]}
      - {position: [0.1, 0.8, 0], normal: [0, 0, 1], color: [0.7, 0.7, 0.7, 1]}
expect:
  compare:
    - {expected: reference-phong, actual: glsl-phong}
    - {expected: reference-phong, actual: glsl-phong-builtins}
    - {expected: reference, actual: osmesa}
    - {expected: reference, actual: glsl-gouraud}
  probes:
    - at: [6, 8]
      rgb: [61, 31, 153]
      why: >-
        (-0.797, -0.469), in the strip's first triangle (v0 v1 v2), provoking vertex v2: c = (0.2,
        0.1, 0.5); a_cm = d_cm = c, n . VP = 1: 0.2c + c = 1.2c = (0.24, 0.12, 0.6) -> (61.2,
        30.6, 153)
    - at: [25, 24]
      rgb: [122, 122, 31]
      why: >-
        (-0.203, 0.531), in the strip's second triangle (v1 v2 v3), provoking vertex v3: c = (0.4,
        0.4, 0.1): 1.2c = (0.48, 0.48, 0.12) -> (122.4, 122.4, 30.6)
    - region: [40, 10, 54, 22]
      rgb: [31, 92, 184]
      why: >-
        inside the polygon, whose provoking vertex is v0 (table 2.12) for every triangle of its
        fan: c = (0.1, 0.3, 0.6): 1.2c = (0.12, 0.36, 0.72) -> (30.6, 91.8, 183.6)
